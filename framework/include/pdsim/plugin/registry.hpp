#pragma once
// The run-time plugin registry.  It loads every plugin library found in the
// search path, refuses ABI mismatches and duplicate names, and creates plugin
// objects that keep their library loaded for as long as they live.  Every
// list of valid names in a message comes from here, never from a
// hand-written list.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pdsim/plugin/plugin_api.hpp"

namespace boost::dll {
class shared_library;
}

namespace pdsim {

struct RegisteredPlugin {
  // Declared first so it is destroyed last: the descriptor's std::function
  // objects hold code that lives in the library.
  std::shared_ptr<boost::dll::shared_library> library;
  std::filesystem::path library_path;
  PluginDescriptor descriptor;
};

class Registry {
 public:
  Registry();
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  // Loads every library matching lib*.so in `dir`.  Throws PluginError.
  void load_directory(const std::filesystem::path& dir);
  // Loads one library.  Throws PluginError naming the library.
  void load_library(const std::filesystem::path& path);
  // Registers a descriptor without a library (tests, built-ins).
  void add_builtin(PluginDescriptor descriptor);

  const RegisteredPlugin* find(PluginKind kind, const std::string& name) const;
  // All plugins named `name`, of any kind (for `pdsim plugins NAME`).
  std::vector<const RegisteredPlugin*> find_any(const std::string& name) const;
  std::vector<std::string> names(PluginKind kind) const;
  std::vector<const RegisteredPlugin*> all() const;
  const std::vector<std::filesystem::path>& loaded_libraries() const { return loaded_; }

  // Creates a plugin object of interface I.  The object holds a reference to
  // its library.  Exceptions from the plugin's factory are rethrown as
  // PluginError naming the plugin and its library.
  template <class I>
  std::shared_ptr<I> create(PluginKind kind, const std::string& name, const PluginArgs& args) const {
    const RegisteredPlugin& plugin = require(kind, name);
    std::unique_ptr<PluginObject> object = create_object(plugin, args);
    I* typed = dynamic_cast<I*>(object.get());
    if (!typed) throw_wrong_interface(plugin);
    object.release();
    auto library = plugin.library;
    return std::shared_ptr<I>(typed, [library](I* p) { delete p; });
  }

  // The plugin or a PluginError listing the registered names of that kind.
  const RegisteredPlugin& require(PluginKind kind, const std::string& name) const;
  std::string describe_library(const RegisteredPlugin& plugin) const;

 private:
  std::unique_ptr<PluginObject> create_object(const RegisteredPlugin& plugin, const PluginArgs& args) const;
  [[noreturn]] void throw_wrong_interface(const RegisteredPlugin& plugin) const;
  void add(RegisteredPlugin plugin);

  std::vector<RegisteredPlugin> plugins_;
  std::vector<std::filesystem::path> loaded_;
};

// The standard search path: next to the program (../lib/pdsim/plugins), then
// PDSIM_PLUGIN_PATH (colon-separated), then the --plugin-path directories.
std::vector<std::filesystem::path> plugin_search_path(const std::filesystem::path& executable,
                                                      const std::vector<std::string>& extra_dirs);
// The same with the bundled plugin directory given, for a host that is not
// the program (the Python module, next to build/lib).
std::vector<std::filesystem::path> plugin_search_path_from(const std::filesystem::path& bundled_dir,
                                                           const std::vector<std::string>& extra_dirs);
// Loads the libraries of every directory on a search path (a file on it is
// loaded as one library); a missing directory is skipped.
void load_plugin_search_path(Registry& registry, const std::vector<std::filesystem::path>& path);

}  // namespace pdsim
