add_executable(pdsim main.cpp cli.cpp commands_plugins.cpp)
target_link_libraries(pdsim PRIVATE pdsim_framework Boost::program_options)
set_target_properties(pdsim PROPERTIES BUILD_RPATH "$ORIGIN/../lib")
# Building the program builds every plugin it loads.
get_property(plugin_targets GLOBAL PROPERTY PDSIM_PLUGIN_TARGETS)
if(plugin_targets)
  add_dependencies(pdsim ${plugin_targets})
endif()
