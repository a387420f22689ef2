// The pdsim program as users and scripts meet it (docs/scenes.md "Program" and
// "Output directory"): every exit code, the messages that matter, and the
// files of a run.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "framework/test_helpers.hpp"
#include "pdsim/plugin/plugin_abi.hpp"
#include "pdsim/plugin/plugin_api.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

// Writes `text` as <dir>/<name> and returns the path.
std::string scene_file(const ScratchDir& dir, const std::string& text, const std::string& name = "tiny.toml") {
  const fs::path p = dir / name;
  write_text(p, text);
  return p.string();
}

// The tiny scene with damage on (bb_isotropic takes K_Ic from the material).
std::string damage_scene() {
  std::string text = tiny_scene();
  text.append("\n[damage]\ntype = \"critical_stretch\"\n");
  return text;
}

// A number of summary.json.
double json_number(const fs::path& summary, const std::string& key) {
  return nlohmann::json::parse(read_text(summary)).at(key).get<double>();
}

TEST(Cli, HelpIsSuccess) {
  const CommandResult r = run_pdsim({"--help"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "pdsim run SCENE.toml");
  EXPECT_CONTAINS(r.output, "--set");
}

TEST(Cli, NoCommandIsInvalidInput) {
  const CommandResult r = run_pdsim({});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "Usage");
}

TEST(Cli, UnknownCommandIsInvalidInput) {
  const CommandResult r = run_pdsim({"simulate", "x.toml"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "unknown command 'simulate'");
}

TEST(Cli, BadOptionIsInvalidInput) {
  const CommandResult r = run_pdsim({"check", "x.toml", "--no-such-option"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "no-such-option");
  const CommandResult t = run_pdsim({"run", "x.toml", "--threads", "zero"});
  EXPECT_EQ(t.exit_code, 2) << t.output;
}

TEST(Cli, CheckValidScenePrintsTheResolvedScene) {
  ScratchDir dir("cli-check");
  const CommandResult r = run_pdsim({"check", scene_file(dir, tiny_scene())});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "is valid");
  // The resolved scene, defaults included, as TOML.
  EXPECT_CONTAINS(r.output, "[corrections]");
  EXPECT_CONTAINS(r.output, "partial_volume");
  EXPECT_CONTAINS(r.output, "youngs_modulus");
  // ... on stdout alone: it parses back as a valid scene.
  const std::string cmd = std::string(PDSIM_BINARY) + " check '" + (dir / "tiny.toml").string() + "' 2>/dev/null";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), pipe)) > 0) out.append(buf, n);
  ASSERT_EQ(::pclose(pipe), 0);
  const Scene again = scene_from_text(out);
  EXPECT_EQ(again.section("material").real("youngs_modulus"), 200.0e9);
  EXPECT_EQ(again.section("corrections").string("volume"), "partial_volume");
}

TEST(Cli, CheckAppliesOverrides) {
  ScratchDir dir("cli-check-set");
  const CommandResult r = run_pdsim({"check", scene_file(dir, tiny_scene()), "--set", "material.youngs_modulus=123e9"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "123");
  const CommandResult bad = run_pdsim({"check", scene_file(dir, tiny_scene()), "--set", "boundary.nosuch.side=left"});
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_CONTAINS(bad.output, "--set 'boundary.nosuch.side=left'");
}

TEST(Cli, CheckMisspeltKeyNamesItsPathLineAndTheSuggestion) {
  ScratchDir dir("cli-misspelt");
  const std::string text = edited(tiny_scene(), "youngs_modulus = 200.0e9", "youngs_modulos = 200.0e9");
  const std::string path = scene_file(dir, text);
  const CommandResult r = run_pdsim({"check", path});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "'material.youngs_modulos'");
  EXPECT_CONTAINS(r.output, "did you mean 'youngs_modulus'");
  // Located at the misspelt key: path:line:column.
  const std::string where = position_of(text, "youngs_modulos", path);
  EXPECT_CONTAINS(r.output, where);
}

TEST(Cli, MissingSceneFileIsInvalidInput) {
  ScratchDir dir("cli-missing");
  const std::string path = (dir / "nosuch.toml").string();
  const CommandResult r = run_pdsim({"check", path});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, path);
  EXPECT_EQ(run_pdsim({"run", path}).exit_code, 2);
  EXPECT_EQ(run_pdsim({"check"}).exit_code, 2);  // no scene argument at all
}

TEST(Cli, TomlSyntaxErrorIsInvalidInputWithItsLine) {
  ScratchDir dir("cli-syntax");
  const std::string text = edited(tiny_scene(), "spacing = 1.0e-3", "spacing = [1.0e-3");
  const std::string path = scene_file(dir, text);
  const CommandResult r = run_pdsim({"check", path});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "TOML syntax error");
  // The line of the bad value or the next one (where the parser notices).
  const int line = text_position(text, "spacing = [").line;
  const bool on_line = r.output.find(path + ":" + std::to_string(line) + ":") != std::string::npos ||
                       r.output.find(path + ":" + std::to_string(line + 1) + ":") != std::string::npos;
  EXPECT_TRUE(on_line) << r.output;
}

TEST(Cli, PluginsListsKindNameAndLibrary) {
  const CommandResult r = run_pdsim({"plugins"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "bb_isotropic");
  EXPECT_CONTAINS(r.output, "libpdsim_bb_isotropic.so");
  EXPECT_CONTAINS(r.output, "velocity_verlet");
  EXPECT_CONTAINS(r.output, "libpdsim_velocity_verlet.so");
  EXPECT_CONTAINS(r.output, "material");
  EXPECT_CONTAINS(r.output, "integrator");
  // Never the test-only libraries.
  EXPECT_NOT_CONTAINS(r.output, "pdsim_test_");
}

TEST(Cli, PluginsNamePrintsTheParameters) {
  const CommandResult r = run_pdsim({"plugins", "velocity_verlet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "integrator plugin 'velocity_verlet'");
  for (const char* s : {"steps", "integer", "end_time", "dt", "real", "s ", "safety_factor", "0.8", "allow_unstable"}) {
    EXPECT_CONTAINS(r.output, s);
  }
  const CommandResult m = run_pdsim({"plugins", "bb_isotropic"});
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_CONTAINS(m.output, "youngs_modulus");
  EXPECT_CONTAINS(m.output, "Pa");
  EXPECT_CONTAINS(m.output, "required");  // density
}

// `pdsim keys` documents the framework's own sections from the schema the
// validator uses: the keys, their units and defaults.
TEST(Cli, KeysPrintsTheFrameworkSchema) {
  const CommandResult r = run_pdsim({"keys"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* s : {"lattice", "horizon_factor", "default 3.0", "thickness", "required", "checkpoint_every",
                        "energy_every", "grain_boundary_coefficient", "no_fail"}) {
    EXPECT_CONTAINS(r.output, s);
  }
  // The keys of the built-in variants too: body shapes, cut-outs, boundary types.
  for (const char* s : {"shape = \"rectangle\":", "shape = \"semicircle\":", "opening", "center",
                        "type = \"traction\":", "type = \"velocity\":", "type = \"fixed\":", "components", "ramp_time",
                        "m/s", "Pa", "allowed: one of: fixed, traction, velocity", "a registered material plugin"}) {
    EXPECT_CONTAINS(r.output, s);
  }
}

// A framework concept asked for as a plugin is pointed at `pdsim keys`.
TEST(Cli, PluginsFrameworkNamePointsToTheKeys) {
  const CommandResult r = run_pdsim({"plugins", "traction"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* s : {"not a plugin", "boundary.type = \"traction\"", "boundary.traction", "pdsim keys"}) {
    EXPECT_CONTAINS(r.output, s);
  }
  EXPECT_NOT_CONTAINS(r.output, "no plugin named");
  const CommandResult shape = run_pdsim({"plugins", "semicircle"});
  ASSERT_EQ(shape.exit_code, 0) << shape.output;
  EXPECT_CONTAINS(shape.output, "body.cutout.shape = \"semicircle\"");
}

TEST(Cli, PluginsUnknownNameIsInvalidInput) {
  const CommandResult r = run_pdsim({"plugins", "nosuch"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "'nosuch'");
  const CommandResult near = run_pdsim({"plugins", "bb_isotropc"});
  EXPECT_EQ(near.exit_code, 2);
  EXPECT_CONTAINS(near.output, "did you mean 'bb_isotropic'");
}

TEST(Cli, PluginPathToAMissingDirectoryIsInvalidInput) {
  ScratchDir dir("cli-plugin-missing");
  const std::string missing = (dir / "nosuch").string();
  const CommandResult r = run_pdsim({"plugins", "--plugin-path", missing});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, missing);
}

TEST(Cli, PluginPathWithAForeignAbiLibraryIsInvalidInputNamingBothVersions) {
  ScratchDir dir("cli-plugin-abi");
  fs::copy_file(test_plugin_library("abi_mismatch"), dir / "libforeign.so");
  const CommandResult r = run_pdsim({"plugins", "--plugin-path", dir.path().string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "libforeign.so");
  EXPECT_CONTAINS(r.output, "version 999");
  std::string host = "version ";
  host.append(std::to_string(kPluginAbiVersion));  // the program is built with the same headers
  EXPECT_CONTAINS(r.output, host);
  const CommandResult v = run_pdsim({"--version"});
  EXPECT_EQ(v.exit_code, 0);
  std::string abi = "plugin ABI ";
  abi.append(std::to_string(kPluginAbiVersion));
  EXPECT_CONTAINS(v.output, abi);
}

TEST(Cli, PluginPathLoadsAnExtraLibrary) {
  const CommandResult r = run_pdsim({"plugins", "--plugin-path", test_plugin_library("good").string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "test_never_breaks");
  EXPECT_CONTAINS(r.output, "libpdsim_test_good.so");
  EXPECT_CONTAINS(r.output, "bb_isotropic");  // the standard ones still load
  // The same through PDSIM_PLUGIN_PATH.
  ScratchDir dir("cli-plugin-env");
  fs::copy_file(test_plugin_library("good"), dir / "libextra.so");
  std::string env = "PDSIM_PLUGIN_PATH='";
  env.append(dir.path().string()).append("'");
  const CommandResult e = run_pdsim({"plugins", "test_one_grain"}, env);
  EXPECT_EQ(e.exit_code, 0) << e.output;
  EXPECT_CONTAINS(e.output, "libextra.so");
}

TEST(Cli, DuplicatePluginIsInvalidInputNamingBothLibraries) {
  const CommandResult r = run_pdsim({"plugins", "--plugin-path", test_plugin_library("duplicate").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "libpdsim_bb_isotropic.so");
  EXPECT_CONTAINS(r.output, "libpdsim_test_duplicate.so");
}

TEST(Cli, PluginThatThrowsInSetUpIsInvalidInput) {
  ScratchDir dir("cli-throwing");
  const std::string text = edited(damage_scene(), "type = \"critical_stretch\"", "type = \"test_throws\"");
  const CommandResult r = run_pdsim({"run", scene_file(dir, text), "--out", (dir / "out").string(), "--quiet",
                                     "--threads", "1", "--plugin-path", test_plugin_library("throwing").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "test_throws");
  EXPECT_CONTAINS(r.output, "libpdsim_test_throwing.so");
  EXPECT_CONTAINS(r.output, "deliberate failure in set-up");
}

TEST(Cli, RunWritesEveryOutput) {
  ScratchDir dir("cli-run");
  const fs::path out = dir / "out";
  const CommandResult r =
      run_pdsim({"run", scene_file(dir, damage_scene()), "--out", out.string(), "--quiet", "--threads", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"summary.json", "resolved.toml", "tiny.pvd", "energy.csv", "crack.csv", "damage.png"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  // The frames the .pvd lists exist: steps 0 and 10, and the final one.
  const std::string pvd = read_text(out / "tiny.pvd");
  std::size_t frames = 0;
  for (std::size_t at = pvd.find("file=\""); at != std::string::npos; at = pvd.find("file=\"", at + 1)) {
    const std::size_t begin = at + 6, end = pvd.find('"', begin);
    const std::string file = pvd.substr(begin, end - begin);
    EXPECT_EQ(fs::path(file).extension(), ".vtu");
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
    ++frames;
  }
  EXPECT_GE(frames, 3u);
  // Nothing that looks unfinished.
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
  }

  const nlohmann::json s = nlohmann::json::parse(read_text(out / "summary.json"));
  for (const char* key : {"scene", "points", "bonds", "wall_seconds", "threads", "steps", "dt", "dt_stable",
                          "bond_visits_per_second", "max_damage", "warnings", "crack"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  EXPECT_EQ(s.at("scene"), "tiny");
  EXPECT_EQ(s.at("points"), 200);
  EXPECT_EQ(s.at("steps"), 20);
  EXPECT_EQ(s.at("threads"), 1);
  EXPECT_GT(s.at("bonds").get<double>(), 0.0);
  EXPECT_GT(s.at("dt").get<double>(), 0.0);
  EXPECT_LE(s.at("dt").get<double>(), s.at("dt_stable").get<double>());
  EXPECT_TRUE(s.at("warnings").is_array());
  EXPECT_TRUE(s.at("crack").is_object());
  for (const char* key : {"initiation_time", "length", "average_speed"})
    EXPECT_TRUE(s.at("crack").contains(key)) << key;

  // energy.csv and crack.csv have the documented columns.
  EXPECT_EQ(read_text(out / "energy.csv").rfind("time,kinetic,strain,external_work", 0), 0u);
  EXPECT_EQ(read_text(out / "crack.csv").rfind("time,length,tip_x,tip_y", 0), 0u);
  // resolved.toml is a valid scene holding the defaults.
  const Scene resolved = scene_from_text(read_text(out / "resolved.toml"));
  EXPECT_EQ(resolved.section("corrections").string("surface"), "moment");
  // damage.png is a PNG.
  EXPECT_EQ(read_text(out / "damage.png").substr(1, 3), "PNG");
}

TEST(Cli, NumericalBlowUpExitsWithThree) {
  ScratchDir dir("cli-unstable");
  const std::string path = scene_file(dir, tiny_scene());
  // First the stable step of this lattice, from a run of no steps.
  const CommandResult probe = run_pdsim(
      {"run", path, "--out", (dir / "probe").string(), "--quiet", "--threads", "1", "--set", "solver.steps=0"});
  ASSERT_EQ(probe.exit_code, 0) << probe.output;
  const double dt_stable = json_number(dir / "probe" / "summary.json", "dt_stable");
  ASSERT_GT(dt_stable, 0.0);

  std::string dt = "solver.dt=";
  dt.append(std::to_string(50.0 * dt_stable));
  // Refused without allow_unstable ...
  const CommandResult refused =
      run_pdsim({"run", path, "--out", (dir / "refused").string(), "--quiet", "--threads", "1", "--set", dt});
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  // ... and blows up with it.
  const CommandResult r = run_pdsim({"run", path, "--out", (dir / "out").string(), "--quiet", "--threads", "1", "--set",
                                     dt, "--set", "solver.allow_unstable=true", "--set", "solver.steps=2000"});
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_CONTAINS(r.output, "step");
  EXPECT_CONTAINS(r.output, "point");
  // The summary records the failure.
  const nlohmann::json s = nlohmann::json::parse(read_text(dir / "out" / "summary.json"));
  EXPECT_EQ(s.at("status"), "failed");
}

}  // namespace
}  // namespace pdsim::test
