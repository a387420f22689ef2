# pdsim_add_plugin(<target> SOURCES <files...> [LIBS <targets...>] [TEST_ONLY])
#
# Builds one plugin shared library.  Every plugin links the framework and
# exports exactly one entry point (PDSIM_PLUGIN in pdsim/plugin/plugin_api.hpp).
# Regular plugins land in build/lib/pdsim/plugins/, where pdsim finds them next
# to itself; TEST_ONLY ones land in build/lib/pdsim/test-plugins/, which only
# tests put on the search path.
function(pdsim_add_plugin target)
  cmake_parse_arguments(P "TEST_ONLY" "" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  add_library(${target} MODULE ${P_SOURCES})
  target_link_libraries(${target} PRIVATE pdsim_framework ${P_LIBS})
  if(P_DEFINITIONS)
    target_compile_definitions(${target} PRIVATE ${P_DEFINITIONS})
  endif()
  if(P_TEST_ONLY)
    set(out ${PDSIM_TEST_PLUGIN_OUTPUT_DIR})
  else()
    set(out ${PDSIM_PLUGIN_OUTPUT_DIR})
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${out}
    # The framework library sits in build/lib, two levels up.
    BUILD_RPATH "$ORIGIN/../.."
    CXX_VISIBILITY_PRESET hidden)
  if(P_TEST_ONLY)
    set_property(GLOBAL APPEND PROPERTY PDSIM_TEST_PLUGIN_TARGETS ${target})
  else()
    set_property(GLOBAL APPEND PROPERTY PDSIM_PLUGIN_TARGETS ${target})
  endif()
endfunction()
