// The plugin registry (docs/writing-a-plugin.md): loading, refusing foreign
// ABIs, duplicate names, broken libraries and factories that throw, the
// unknown-type message, and objects that keep their library loaded.  Each
// test loads the single test library it needs (tests/plugins/).
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/damage.hpp"
#include "pdsim/interfaces/material.hpp"
#include "pdsim/interfaces/microstructure.hpp"
#include "pdsim/params/toml_params.hpp"
#include "pdsim/plugin/plugin_abi.hpp"
#include "pdsim/plugin/registry.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

// The message of the PluginError that `f` throws ("" and a test failure if
// it throws none).
template <class F>
std::string plugin_error(F&& f) {
  try {
    f();
  } catch (const PluginError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a PluginError";
  return "";
}

// A validated-looking one-table Params for calling factories directly.
struct DirectArgs {
  explicit DirectArgs(toml::table t) : table(std::move(t)) {}
  toml::table table;
  SceneContext scene;
  Params params() const { return params_from_toml(&table, &table, "section", "direct"); }
};

TEST(Registry, LoadsALibraryAndRegistersItsPlugins) {
  Registry r;
  const fs::path lib = test_plugin_library("good");
  r.load_library(lib);
  const RegisteredPlugin* damage = r.find(PluginKind::Damage, "test_never_breaks");
  const RegisteredPlugin* micro = r.find(PluginKind::Microstructure, "test_one_grain");
  ASSERT_NE(damage, nullptr);
  ASSERT_NE(micro, nullptr);
  EXPECT_EQ(damage->library_path.filename(), "libpdsim_test_good.so");
  EXPECT_EQ(r.names(PluginKind::Damage), std::vector<std::string>{"test_never_breaks"});
  EXPECT_TRUE(r.names(PluginKind::Material).empty());
  // The kind is part of the identity: no material of that name.
  EXPECT_EQ(r.find(PluginKind::Material, "test_never_breaks"), nullptr);
  // Loading the same file again is not a duplicate.
  r.load_library(lib);
  EXPECT_EQ(r.loaded_libraries().size(), 1u);
  EXPECT_EQ(r.all().size(), 2u);
}

TEST(Registry, CreatesWorkingObjects) {
  Registry r;
  r.load_library(test_plugin_library("good"));
  DirectArgs a(toml::table{{"orientation_deg", 30.0}});
  const Params p = a.params();
  auto micro = r.create<Microstructure>(PluginKind::Microstructure, "test_one_grain", PluginArgs{p, a.scene});
  ASSERT_TRUE(micro);
  MicrostructureInput in;
  in.points = {{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}};
  const GrainMap map = micro->generate(in);
  EXPECT_EQ(map.grain, (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(map.orientation_deg, std::vector<double>{30.0});
}

TEST(Registry, LoadDirectoryTakesOnlyLibFilesEndingInSo) {
  ScratchDir dir("registry-dir");
  fs::copy_file(test_plugin_library("good"), dir / "libcopy_of_good.so");
  write_text(dir / "libnotes.txt", "not a library");
  write_text(dir / "broken.so", "no lib prefix: never opened");
  Registry r;
  r.load_directory(dir.path());
  EXPECT_EQ(r.loaded_libraries().size(), 1u);
  EXPECT_NE(r.find(PluginKind::Damage, "test_never_breaks"), nullptr);
  // A directory that does not exist holds no plugins.
  Registry empty;
  empty.load_directory(dir / "nosuch");
  EXPECT_TRUE(empty.all().empty());
}

TEST(Registry, RefusesALibraryOfAnotherAbiNamingBothVersions) {
  Registry r;
  const std::string msg = plugin_error([&] { r.load_library(test_plugin_library("abi_mismatch")); });
  EXPECT_CONTAINS(msg, "libpdsim_test_abi_mismatch.so");
  EXPECT_CONTAINS(msg, "version 999");
  std::string host = "version ";
  host.append(std::to_string(kPluginAbiVersion));
  EXPECT_CONTAINS(msg, host);
  EXPECT_NE(kPluginAbiVersion, 999);
  // It registered nothing.
  EXPECT_TRUE(r.all().empty());
  EXPECT_TRUE(r.loaded_libraries().empty());
}

TEST(Registry, DuplicateOfARealPluginNamesBothLibraries) {
  Registry r;
  r.load_directory(PDSIM_PLUGIN_DIR);
  ASSERT_NE(r.find(PluginKind::Material, "bb_isotropic"), nullptr);
  const std::size_t before = r.all().size();
  const std::string msg = plugin_error([&] { r.load_library(test_plugin_library("duplicate")); });
  EXPECT_CONTAINS(msg, "'bb_isotropic'");
  EXPECT_CONTAINS(msg, real_plugin_library("bb_isotropic").filename().string());
  EXPECT_CONTAINS(msg, "libpdsim_test_duplicate.so");
  EXPECT_EQ(r.all().size(), before);
}

TEST(Registry, DuplicateOfAnotherTestPluginLeavesNothingOfTheFailedLibrary) {
  Registry r;
  r.load_library(test_plugin_library("good"));
  const std::string msg = plugin_error([&] { r.load_library(test_plugin_library("duplicate")); });
  EXPECT_CONTAINS(msg, "'test_one_grain'");
  EXPECT_CONTAINS(msg, "libpdsim_test_good.so");
  EXPECT_CONTAINS(msg, "libpdsim_test_duplicate.so");
  // Its first descriptor (a material "bb_isotropic") clashed with nothing
  // here, but the library failed as a whole: none of it stays registered.
  EXPECT_EQ(r.find(PluginKind::Material, "bb_isotropic"), nullptr);
  EXPECT_EQ(r.all().size(), 2u);
  EXPECT_EQ(r.loaded_libraries().size(), 1u);
  // The winner is still the original.
  EXPECT_EQ(r.find(PluginKind::Microstructure, "test_one_grain")->library_path.filename(), "libpdsim_test_good.so");
}

TEST(Registry, FactoryOfTheWrongInterfaceIsAPluginError) {
  Registry r;
  r.load_library(test_plugin_library("duplicate"));  // alone it loads: its objects are bare PluginObjects
  DirectArgs a(toml::table{});
  const Params p = a.params();
  const std::string msg = plugin_error([&] {
    r.create<Material>(PluginKind::Material, "bb_isotropic", PluginArgs{p, a.scene});
  });
  EXPECT_CONTAINS(msg, "wrong interface");
  EXPECT_CONTAINS(msg, "libpdsim_test_duplicate.so");
}

TEST(Registry, FactoryThatThrowsIsAPluginErrorNamingPluginAndLibrary) {
  Registry r;
  r.load_library(test_plugin_library("throwing"));
  DirectArgs a(toml::table{});
  const Params p = a.params();
  const std::string msg = plugin_error([&] {
    r.create<DamageModel>(PluginKind::Damage, "test_throws", PluginArgs{p, a.scene});
  });
  EXPECT_CONTAINS(msg, "'test_throws'");
  EXPECT_CONTAINS(msg, "libpdsim_test_throwing.so");
  EXPECT_CONTAINS(msg, "deliberate failure in set-up");  // the plugin's own reason
}

TEST(Registry, LibraryWithoutEntryPointIsRefused) {
  Registry r;
  const std::string msg = plugin_error([&] { r.load_library(test_plugin_library("no_entry")); });
  EXPECT_CONTAINS(msg, "libpdsim_test_no_entry.so");
  EXPECT_CONTAINS(msg, "no entry point");
  EXPECT_CONTAINS(msg, kPluginEntrySymbol);
  EXPECT_TRUE(r.loaded_libraries().empty());
}

TEST(Registry, CorruptLibraryFileIsRefused) {
  ScratchDir dir("registry-corrupt");
  write_text(dir / "libbroken.so", "this is a text file, not an ELF shared object\n");
  Registry r;
  const std::string msg = plugin_error([&] { r.load_library(dir / "libbroken.so"); });
  EXPECT_CONTAINS(msg, "libbroken.so");
  EXPECT_CONTAINS(msg, "could not be loaded");
  // The same through a directory scan.
  const std::string scan = plugin_error([&] { r.load_directory(dir.path()); });
  EXPECT_CONTAINS(scan, "libbroken.so");
  // And a file that does not exist.
  const std::string missing = plugin_error([&] { r.load_library(dir / "libnosuch.so"); });
  EXPECT_CONTAINS(missing, "libnosuch.so");
}

TEST(Registry, UnknownTypeListsTheRegisteredNamesOfThatKind) {
  const Registry& r = plugins();
  const std::string msg = plugin_error([&] { r.require(PluginKind::Material, "bb_isotropc"); });
  EXPECT_CONTAINS(msg, "'bb_isotropc'");
  EXPECT_CONTAINS(msg, "did you mean 'bb_isotropic'");
  for (const char* name : {"bb_isotropic", "bb_cubic", "osb_isotropic", "osb_cubic"}) {
    EXPECT_CONTAINS(msg, name);
  }
  EXPECT_NOT_CONTAINS(msg, "velocity_verlet");  // another kind
  for (const auto& name : r.names(PluginKind::Material)) EXPECT_CONTAINS(msg, name);
  // A kind with nothing loaded says so.
  Registry empty;
  EXPECT_CONTAINS(plugin_error([&] { empty.require(PluginKind::Damage, "critical_stretch"); }),
                  "no damage plugins are loaded");
}

TEST(Registry, ObjectsKeepTheirLibraryLoaded) {
  const fs::path lib = test_plugin_library("good");
  auto registry = std::make_unique<Registry>();
  registry->load_library(lib);
  DirectArgs a(toml::table{{"orientation_deg", 12.5}});
  const Params p = a.params();
  std::shared_ptr<Microstructure> micro =
      registry->create<Microstructure>(PluginKind::Microstructure, "test_one_grain", PluginArgs{p, a.scene});
  registry.reset();

  // The registry is gone; the library is not.
  void* handle = ::dlopen(lib.c_str(), RTLD_NOW | RTLD_NOLOAD);
  ASSERT_NE(handle, nullptr) << "the library was unloaded while an object of it lives";
  auto* live = reinterpret_cast<int (*)()>(::dlsym(handle, "pdsim_test_live_objects"));
  ASSERT_NE(live, nullptr);
  EXPECT_EQ(live(), 1);

  // Its code still runs.
  MicrostructureInput in;
  in.points = {{0.0, 0.0}, {1.0, 1.0}};
  const GrainMap map = micro->generate(in);
  EXPECT_EQ(map.grain.size(), 2u);
  EXPECT_EQ(map.orientation_deg, std::vector<double>{12.5});

  // Its destructor runs (our own handle keeps the code mapped to ask).
  micro.reset();
  EXPECT_EQ(live(), 0);
  ::dlclose(handle);
  // With the object gone nothing holds the library: it is unloaded, so the
  // check above really saw the object keep it (not a library that can
  // never be unloaded).
  void* after = ::dlopen(lib.c_str(), RTLD_NOW | RTLD_NOLOAD);
  EXPECT_EQ(after, nullptr);
  if (after) ::dlclose(after);
}

TEST(Registry, SearchPathIsProgramDirThenEnvironmentThenOptions) {
  const char* old = std::getenv("PDSIM_PLUGIN_PATH");
  const std::string saved = old ? old : "";
  ::setenv("PDSIM_PLUGIN_PATH", "/env/one::/env/two", 1);
  const auto dirs = plugin_search_path("/opt/pdsim/bin/pdsim", {"/extra"});
  if (old) {
    ::setenv("PDSIM_PLUGIN_PATH", saved.c_str(), 1);
  } else {
    ::unsetenv("PDSIM_PLUGIN_PATH");
  }
  ASSERT_EQ(dirs.size(), 4u);
  EXPECT_EQ(fs::path(dirs[0]).lexically_normal(), fs::path("/opt/pdsim/lib/pdsim/plugins"));
  EXPECT_EQ(dirs[1], fs::path("/env/one"));
  EXPECT_EQ(dirs[2], fs::path("/env/two"));
  EXPECT_EQ(dirs[3], fs::path("/extra"));
}

}  // namespace
}  // namespace pdsim::test
