#include "pdsim/plugin/registry.hpp"

#include <elf.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>

#include <boost/dll/shared_library.hpp>

#include "pdsim/core/errors.hpp"
#include "pdsim/plugin/plugin_abi.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

PluginObject::~PluginObject() = default;
Registrar::~Registrar() = default;

namespace {

struct KindName {
  PluginKind kind;
  const char* name;
};
constexpr KindName kKindNames[] = {
    {PluginKind::Material, "material"},
    {PluginKind::Damage, "damage"},
    {PluginKind::SurfaceCorrection, "surface_correction"},
    {PluginKind::VolumeCorrection, "volume_correction"},
    {PluginKind::Integrator, "integrator"},
    {PluginKind::Microstructure, "microstructure"},
    {PluginKind::Reference, "reference"},
};

// Why `path` cannot be a loadable shared library, or "" when its ELF headers
// are whole.  dlopen maps the segments the program headers describe, so a
// truncated library (an interrupted copy or build) would be mapped past its
// end and crash the program with SIGBUS on first touch instead of failing.
std::string elf_problem(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open the file";
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  Elf64_Ehdr eh{};
  if (size < sizeof(eh) || !in.read(reinterpret_cast<char*>(&eh), sizeof(eh)) ||
      std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) {
    return "not an ELF shared library";
  }
  if (eh.e_ident[EI_CLASS] != ELFCLASS64) return "not a 64-bit ELF library";
  if (eh.e_phentsize != sizeof(Elf64_Phdr) || eh.e_phoff > size ||
      std::uint64_t{eh.e_phnum} * sizeof(Elf64_Phdr) > size - eh.e_phoff) {
    return "truncated or corrupt (program headers past the end of the file)";
  }
  if (eh.e_shoff > size || std::uint64_t{eh.e_shnum} * eh.e_shentsize > size - eh.e_shoff) {
    return "truncated or corrupt (section headers past the end of the file)";
  }
  in.seekg(static_cast<std::streamoff>(eh.e_phoff));
  for (int i = 0; i < eh.e_phnum; ++i) {
    Elf64_Phdr ph{};
    if (!in.read(reinterpret_cast<char*>(&ph), sizeof(ph))) return "truncated or corrupt (unreadable program header)";
    if (ph.p_type == PT_LOAD && (ph.p_offset > size || ph.p_filesz > size - ph.p_offset)) {
      return "truncated or corrupt (a segment ends past the end of the file, " + std::to_string(size) + " bytes)";
    }
  }
  return "";
}

// Collects what one library registers, so a library that throws half-way
// leaves nothing behind in the registry.
class CollectingRegistrar final : public Registrar {
 public:
  void add(PluginDescriptor descriptor) override { collected.push_back(std::move(descriptor)); }
  std::vector<PluginDescriptor> collected;
};

}  // namespace

const char* kind_name(PluginKind kind) {
  for (const auto& k : kKindNames) {
    if (k.kind == kind) return k.name;
  }
  return "?";
}

bool kind_from_name(const std::string& name, PluginKind& kind) {
  for (const auto& k : kKindNames) {
    if (name == k.name) {
      kind = k.kind;
      return true;
    }
  }
  return false;
}

const std::vector<PluginKind>& all_plugin_kinds() {
  static const std::vector<PluginKind> kinds = [] {
    std::vector<PluginKind> v;
    for (const auto& k : kKindNames) v.push_back(k.kind);
    return v;
  }();
  return kinds;
}

Registry::Registry() = default;

Registry::~Registry() {
  // Descriptors hold std::function objects whose code lives in the
  // libraries: drop them before the libraries (member order does the rest).
  plugins_.clear();
}

void Registry::load_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return;
  std::vector<std::filesystem::path> libs;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const auto name = entry.path().filename().string();
    if (entry.is_regular_file(ec) && name.rfind("lib", 0) == 0 && entry.path().extension() == ".so") {
      libs.push_back(entry.path());
    }
  }
  std::sort(libs.begin(), libs.end());  // deterministic order, stable messages
  for (const auto& lib : libs) load_library(lib);
}

void Registry::load_library(const std::filesystem::path& path) {
  std::error_code ec;
  const auto canonical = std::filesystem::weakly_canonical(path, ec);
  const auto& key = ec ? path : canonical;
  if (std::find(loaded_.begin(), loaded_.end(), key) != loaded_.end()) return;  // same file twice

  if (const std::string why = elf_problem(key); !why.empty()) {
    throw PluginError("plugin library " + path.string() + " could not be loaded: " + why);
  }
  auto library = std::make_shared<boost::dll::shared_library>();
  try {
    library->load(boost::dll::fs::path(key.string()), boost::dll::load_mode::rtld_now);
  } catch (const std::exception& e) {
    throw PluginError("plugin library " + path.string() + " could not be loaded: " + e.what());
  }
  if (!library->has(kPluginEntrySymbol)) {
    throw PluginError("plugin library " + path.string() + " has no entry point '" + std::string(kPluginEntrySymbol) +
                      "' (was it built with PDSIM_PLUGIN?)");
  }
  PluginEntryFn* entry = nullptr;
  try {
    entry = &library->get_alias<PluginEntryFn>(kPluginEntrySymbol);
  } catch (const std::exception& e) {
    throw PluginError("plugin library " + path.string() + ": bad entry point: " + e.what());
  }
  // First ask for the library's version without letting it register.
  const int plugin_abi = entry(kPluginAbiVersion, nullptr);
  if (plugin_abi != kPluginAbiVersion) {
    throw PluginError("plugin library " + path.string() + " was built for plugin ABI version " +
                      std::to_string(plugin_abi) + ", but this pdsim has ABI version " +
                      std::to_string(kPluginAbiVersion) +
                      " (a hash of the core headers, compiler and flags); rebuild the plugin against this "
                      "pdsim's headers, e.g. with find_package(pdsim) on its installed SDK");
  }
  CollectingRegistrar registrar;
  try {
    entry(kPluginAbiVersion, &registrar);
  } catch (const std::exception& e) {
    throw PluginError("plugin library " + path.string() + " failed while registering: " + e.what());
  } catch (...) {
    throw PluginError("plugin library " + path.string() + " failed while registering (unknown exception)");
  }
  // All or nothing: a descriptor refused half-way (a duplicate name) takes
  // the ones of this library added before it out again.
  const std::size_t before = plugins_.size();
  try {
    for (auto& d : registrar.collected) add(RegisteredPlugin{library, key, std::move(d)});
  } catch (...) {
    plugins_.erase(plugins_.begin() + static_cast<std::ptrdiff_t>(before), plugins_.end());
    throw;
  }
  loaded_.push_back(key);
}

void Registry::add_builtin(PluginDescriptor descriptor) {
  add(RegisteredPlugin{nullptr, {}, std::move(descriptor)});
}

void Registry::add(RegisteredPlugin plugin) {
  const auto& d = plugin.descriptor;
  if (d.name.empty()) throw PluginError(describe_library(plugin) + " registers a plugin without a name");
  if (!d.create) {
    throw PluginError(describe_library(plugin) + " registers " + kind_name(d.kind) + " '" + d.name +
                      "' without a factory");
  }
  if (const RegisteredPlugin* existing = find(d.kind, d.name)) {
    throw PluginError(std::string(kind_name(d.kind)) + " plugin '" + d.name + "' is registered twice: by " +
                      describe_library(*existing) + " and by " + describe_library(plugin));
  }
  plugins_.push_back(std::move(plugin));
}

std::string Registry::describe_library(const RegisteredPlugin& plugin) const {
  return plugin.library ? plugin.library_path.string() : std::string("<built-in>");
}

const RegisteredPlugin* Registry::find(PluginKind kind, const std::string& name) const {
  for (const auto& p : plugins_) {
    if (p.descriptor.kind == kind && p.descriptor.name == name) return &p;
  }
  return nullptr;
}

std::vector<const RegisteredPlugin*> Registry::find_any(const std::string& name) const {
  std::vector<const RegisteredPlugin*> out;
  for (const auto& p : plugins_) {
    if (p.descriptor.name == name) out.push_back(&p);
  }
  return out;
}

std::vector<std::string> Registry::names(PluginKind kind) const {
  std::vector<std::string> out;
  for (const auto& p : plugins_) {
    if (p.descriptor.kind == kind) out.push_back(p.descriptor.name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<const RegisteredPlugin*> Registry::all() const {
  std::vector<const RegisteredPlugin*> out;
  for (const auto& p : plugins_) out.push_back(&p);
  std::sort(out.begin(), out.end(), [](const RegisteredPlugin* a, const RegisteredPlugin* b) {
    if (a->descriptor.kind != b->descriptor.kind) return a->descriptor.kind < b->descriptor.kind;
    return a->descriptor.name < b->descriptor.name;
  });
  return out;
}

const RegisteredPlugin& Registry::require(PluginKind kind, const std::string& name) const {
  if (const RegisteredPlugin* p = find(kind, name)) return *p;
  const auto known = names(kind);
  std::string msg = std::string("no ") + kind_name(kind) + " plugin named '" + name + "'";
  const std::string near = closest_match(name, known);
  if (!near.empty()) msg += " (did you mean '" + near + "'?)";
  msg += known.empty() ? std::string("; no ") + kind_name(kind) + " plugins are loaded"
                       : "; registered: " + join(known, ", ");
  throw PluginError(msg);
}

std::unique_ptr<PluginObject> Registry::create_object(const RegisteredPlugin& plugin, const PluginArgs& args) const {
  const auto& d = plugin.descriptor;
  try {
    auto object = d.create(args);
    if (!object) {
      throw PluginError(std::string(kind_name(d.kind)) + " plugin '" + d.name + "' (" + describe_library(plugin) +
                        ") returned no object");
    }
    return object;
  } catch (const InputError&) {
    throw;  // already a located scene message
  } catch (const std::exception& e) {
    throw PluginError(std::string(kind_name(d.kind)) + " plugin '" + d.name + "' (" + describe_library(plugin) +
                      ") failed during set-up: " + e.what());
  } catch (...) {
    throw PluginError(std::string(kind_name(d.kind)) + " plugin '" + d.name + "' (" + describe_library(plugin) +
                      ") failed during set-up with an unknown exception");
  }
}

void Registry::throw_wrong_interface(const RegisteredPlugin& plugin) const {
  throw PluginError(std::string(kind_name(plugin.descriptor.kind)) + " plugin '" + plugin.descriptor.name + "' (" +
                    describe_library(plugin) + ") created an object of the wrong interface");
}

std::vector<std::filesystem::path> plugin_search_path(const std::filesystem::path& executable,
                                                      const std::vector<std::string>& extra_dirs) {
  return plugin_search_path_from(
      executable.empty() ? std::filesystem::path() : executable.parent_path() / ".." / "lib" / "pdsim" / "plugins",
      extra_dirs);
}

void load_plugin_search_path(Registry& registry, const std::vector<std::filesystem::path>& path) {
  for (const auto& dir : path) {
    if (std::filesystem::is_regular_file(dir)) {
      registry.load_library(dir);
    } else {
      registry.load_directory(dir);
    }
  }
}

std::vector<std::filesystem::path> plugin_search_path_from(const std::filesystem::path& bundled_dir,
                                                           const std::vector<std::string>& extra_dirs) {
  std::vector<std::filesystem::path> dirs;
  if (!bundled_dir.empty()) dirs.push_back(bundled_dir);
  if (const char* env = std::getenv("PDSIM_PLUGIN_PATH")) {
    std::string s(env);
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t end = s.find(':', start);
      const std::string part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
      if (!part.empty()) dirs.emplace_back(part);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  for (const auto& d : extra_dirs) dirs.emplace_back(d);
  return dirs;
}

}  // namespace pdsim
