# libFuzzer target for scene parsing and validation (PDSIM_FUZZ=ON; clang
# only).  scripts/fuzz.sh configures a separate build directory with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DPDSIM_FUZZ=ON -DPDSIM_SANITIZE=ON
# so that everything in it carries address + undefined-behaviour checks, and
# this file adds the coverage instrumentation libFuzzer needs to the code the
# input reaches: the framework libraries and the plugins (their schemas and
# scene checks run during validation).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PDSIM_FUZZ=ON needs clang: configure a separate build directory with CC=clang CXX=clang++ "
                      "(scripts/fuzz.sh does)")
endif()
if(NOT PDSIM_SANITIZE)
  message(WARNING "PDSIM_FUZZ=ON without PDSIM_SANITIZE=ON: the framework is fuzzed without address and "
                  "undefined-behaviour checks")
endif()

# -Wno-pass-failed: with sanitizer instrumentation clang cannot vectorise
# the kernels' `omp simd` loops and says so for each; speed is not the point
# of this build.
set(pdsim_fuzz_coverage -fsanitize=fuzzer-no-link -Wno-pass-failed)
foreach(library pdsim_core pdsim_run pdsim_study)
  target_compile_options(${library} PRIVATE ${pdsim_fuzz_coverage})
endforeach()
get_property(pdsim_fuzz_plugins GLOBAL PROPERTY PDSIM_PLUGIN_TARGETS)
foreach(plugin ${pdsim_fuzz_plugins})
  target_compile_options(${plugin} PRIVATE ${pdsim_fuzz_coverage})
endforeach()

add_executable(pdsim_scene_fuzzer scene_fuzzer.cpp)
target_compile_options(pdsim_scene_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(pdsim_scene_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(pdsim_scene_fuzzer PRIVATE pdsim_core_internal)
# The fuzzer validates against the real plugins of this build.
target_compile_definitions(pdsim_scene_fuzzer PRIVATE PDSIM_FUZZ_PLUGIN_DIR="${PDSIM_PLUGIN_OUTPUT_DIR}")
set_target_properties(pdsim_scene_fuzzer PROPERTIES BUILD_RPATH "${PROJECT_BINARY_DIR}/lib")
if(pdsim_fuzz_plugins)
  add_dependencies(pdsim_scene_fuzzer ${pdsim_fuzz_plugins})
endif()
