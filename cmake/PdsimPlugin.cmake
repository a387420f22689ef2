# pdsim_add_plugin(<target> SOURCES <files...> [LIBS <targets...>] [DEFINITIONS <defs...>] [TEST_ONLY])
#
# Builds one plugin shared library.  Every plugin links the core library
# (pdsim::core) and nothing else of pdsim, and exports exactly one entry
# point (PDSIM_PLUGIN in pdsim/plugin/plugin_api.hpp).  The same function
# serves the plugins of this tree and, installed with the SDK
# (cmake/PdsimSdk.cmake), plugins built out of tree with find_package(pdsim):
# the flags that decide the numbers and the plugin ABI come with pdsim::core.
#
# In tree, regular plugins land in build/lib/pdsim/plugins/, where pdsim finds
# them next to itself; TEST_ONLY ones land in build/lib/pdsim/test-plugins/,
# which only tests put on the search path.  Out of tree, a plugin lands in
# PDSIM_PLUGIN_OUTPUT_DIR when that is set, else in the current build folder;
# pdsim loads it with --plugin-path <that folder>.
set(PDSIM_PLUGIN_ABI_SOURCE ${CMAKE_CURRENT_LIST_DIR}/PdsimPluginAbi.cpp)
function(pdsim_add_plugin target)
  cmake_parse_arguments(P "TEST_ONLY" "" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  # PdsimPluginAbi.cpp: the ABI version the entry point reports.
  add_library(${target} MODULE ${P_SOURCES} ${PDSIM_PLUGIN_ABI_SOURCE})
  target_link_libraries(${target} PRIVATE pdsim::core ${P_LIBS})
  if(P_DEFINITIONS)
    target_compile_definitions(${target} PRIVATE ${P_DEFINITIONS})
  endif()
  # C++20 without GNU extensions, as pdsim itself (-std=c++20).
  set_target_properties(${target} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden CXX_EXTENSIONS OFF)
  if(NOT TARGET pdsim_core)  # out of tree, against an installed SDK
    if(PDSIM_PLUGIN_OUTPUT_DIR)
      set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PDSIM_PLUGIN_OUTPUT_DIR})
    endif()
    return()
  endif()
  if(P_TEST_ONLY)
    set(out ${PDSIM_TEST_PLUGIN_OUTPUT_DIR})
  else()
    set(out ${PDSIM_PLUGIN_OUTPUT_DIR})
  endif()
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${out}
    # The core library sits in build/lib, two levels up.
    BUILD_RPATH "$ORIGIN/../..")
  if(P_TEST_ONLY)
    set_property(GLOBAL APPEND PROPERTY PDSIM_TEST_PLUGIN_TARGETS ${target})
  else()
    set_property(GLOBAL APPEND PROPERTY PDSIM_PLUGIN_TARGETS ${target})
  endif()
endfunction()
