// Compiled into every plugin by pdsim_add_plugin (cmake/PdsimPlugin.cmake):
// the plugin ABI the plugin is built for, which its entry point reports
// (PDSIM_PLUGIN in pdsim/plugin/plugin_api.hpp).
#include "pdsim/plugin/plugin_abi.hpp"
#include "pdsim/plugin/plugin_api.hpp"

int pdsim::built_plugin_abi() {
  return kPluginAbiVersion;
}
