file(GLOB PDSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pdsim ${PDSIM_APP_SOURCES})
target_link_libraries(pdsim PRIVATE pdsim_study Boost::program_options)
set_target_properties(pdsim PROPERTIES BUILD_RPATH "$ORIGIN/../lib")
# Building the program builds every plugin it loads.
get_property(plugin_targets GLOBAL PROPERTY PDSIM_PLUGIN_TARGETS)
if(plugin_targets)
  add_dependencies(pdsim ${plugin_targets})
endif()
