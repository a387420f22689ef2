# Google Benchmark cases (bond visits per second), see docs/performance.md.
find_package(benchmark REQUIRED)
file(GLOB PDSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(PDSIM_BENCH_SOURCES)
  add_executable(pdsim_bench ${PDSIM_BENCH_SOURCES})
  target_link_libraries(pdsim_bench PRIVATE pdsim_core_internal benchmark::benchmark)
  target_compile_definitions(pdsim_bench PRIVATE PDSIM_PLUGIN_DIR="${PDSIM_PLUGIN_OUTPUT_DIR}"
                                                PDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(pdsim_bench PROPERTIES BUILD_RPATH "${PROJECT_BINARY_DIR}/lib")
  add_dependencies(pdsim_bench pdsim)
endif()
