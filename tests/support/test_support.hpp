#pragma once
// Helpers shared by the tests: the registry with the real plugins, scenes
// from text, scratch directories, and running the pdsim program.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "pdsim/compare/compare_run.hpp"
#include "pdsim/model/model.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/run/simulation.hpp"
#include "pdsim/scene/scene.hpp"

namespace pdsim::test {

// Registry with every plugin of build/lib/pdsim/plugins (loaded once).
const Registry& plugins();
// Scene from TOML text, validated against `plugins()`.
Scene scene_from_text(const std::string& toml, const std::vector<std::string>& overrides = {});
// Model of a scene (dynamics: velocities allocated).
std::unique_ptr<Model> model_from_text(const std::string& toml, bool dynamics = false,
                                       const std::vector<std::string>& overrides = {});
// A scene run to its end in this process, writing no outputs: the scene
// (which the simulation refers to), the finished simulation with its model
// and summary, and its exit code.
struct InProcessRun {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Simulation> sim;
  int code = -1;
  const Model& model() const { return sim->model(); }
  const RunSummary& summary() const { return sim->summary(); }
  const CrackSummary& crack() const { return sim->summary().crack; }
};
// threads 0: OpenMP's default.
InProcessRun run_in_process(const std::string& toml, const std::vector<std::string>& overrides = {}, int threads = 0);
// A shipped static scene (path under the repository) solved in this process
// on one thread without outputs; it must finish (exit 0) and converge.
struct StaticRun {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Simulation> sim;
};
StaticRun run_static(const std::string& scene, const std::vector<std::string>& overrides);
// `pdsim compare` of a shipped scene (path under the repository) in this
// process, on one thread, against its reference (the built-in FEM unless
// the scene names another); scratch outputs are removed afterwards.
CompareOutcome compare_in_process(const std::string& scene, const std::vector<std::string>& overrides,
                                  const std::string& scratch_name);
// A fresh empty directory under the build tree, removed at exit of the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name);
  ~ScratchDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& s) const { return path_ / s; }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};
// Runs build/bin/pdsim with the arguments (shell-quoted here).
CommandResult run_pdsim(const std::vector<std::string>& args, const std::string& env = "");
std::string read_text(const std::filesystem::path& p);
void write_text(const std::filesystem::path& p, const std::string& text);
// Under the repository (or under $PDSIM_SOURCE_DIR when set).
std::string source_path(const std::string& relative);

}  // namespace pdsim::test
