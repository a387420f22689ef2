# The framework library: registry and plugin loader, scene schema and
# validation, lattice, bonds and kernels, the run loop and all outputs.
file(GLOB_RECURSE PDSIM_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pdsim_framework SHARED ${PDSIM_FRAMEWORK_SOURCES})
target_include_directories(pdsim_framework PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pdsim_framework
  PUBLIC tomlplusplus::tomlplusplus Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE nlohmann_json::nlohmann_json ${VTK_LIBRARIES} ${CMAKE_DL_LIBS})
# Boost.DLL on std::filesystem, so no Boost.Filesystem library is needed.
target_compile_definitions(pdsim_framework PUBLIC BOOST_DLL_USE_STD_FS)
target_include_directories(pdsim_framework SYSTEM PUBLIC ${Boost_INCLUDE_DIRS})
set_target_properties(pdsim_framework PROPERTIES OUTPUT_NAME pdsim LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
vtk_module_autoinit(TARGETS pdsim_framework MODULES ${VTK_LIBRARIES})
