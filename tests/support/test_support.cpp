#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "pdsim/study/runner.hpp"  // shell_word

namespace pdsim::test {

const Registry& plugins() {
  static const std::unique_ptr<Registry> registry = [] {
    auto r = std::make_unique<Registry>();
    r->load_directory(PDSIM_PLUGIN_DIR);
    return r;
  }();
  return *registry;
}

Scene scene_from_text(const std::string& toml, const std::vector<std::string>& overrides) {
  return load_scene_text(toml, "test.toml", overrides, plugins());
}

std::unique_ptr<Model> model_from_text(const std::string& toml, bool dynamics,
                                       const std::vector<std::string>& overrides) {
  const Scene scene = scene_from_text(toml, overrides);
  return Model::build(scene, plugins(), ModelNeeds{dynamics});
}

InProcessRun run_in_process(const std::string& toml, const std::vector<std::string>& overrides, int threads) {
  InProcessRun r;
  r.scene = std::make_unique<Scene>(scene_from_text(toml, overrides));
  RunOptions o;
  o.quiet = true;
  o.write_outputs = false;
  o.threads = threads;
  r.sim = std::make_unique<Simulation>(*r.scene, plugins(), o);
  r.code = r.sim->run();
  return r;
}

ScratchDir::ScratchDir(const std::string& name) {
  path_ = std::filesystem::temp_directory_path() / ("pdsim-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

CommandResult run_pdsim(const std::vector<std::string>& args, const std::string& env) {
  std::string cmd = env.empty() ? "" : env + " ";
  cmd += shell_word(PDSIM_BINARY);
  for (const auto& a : args) {
    cmd.push_back(' ');
    cmd.append(shell_word(a));
  }
  cmd += " 2>&1";
  CommandResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// The tree the tests read: the checkout the build was configured from, or
// the one named by PDSIM_SOURCE_DIR, which scripts/test.sh points at a bare
// copy of the committed files to show that the repository stands alone.
std::string source_path(const std::string& relative) {
  const char* env = std::getenv("PDSIM_SOURCE_DIR");
  const std::string root = (env != nullptr && *env != '\0') ? env : PDSIM_SOURCE_DIR;
  return root + "/" + relative;
}

StaticRun run_static(const std::string& scene, const std::vector<std::string>& overrides) {
  StaticRun r;
  r.scene = std::make_unique<Scene>(load_scene(source_path(scene), overrides, plugins()));
  RunOptions o;
  o.quiet = true;
  o.write_outputs = false;
  o.threads = 1;
  r.sim = std::make_unique<Simulation>(*r.scene, plugins(), o);
  EXPECT_EQ(r.sim->run(), 0);
  EXPECT_TRUE(r.sim->summary().converged);
  return r;
}

CompareOutcome compare_in_process(const std::string& scene, const std::vector<std::string>& overrides,
                                  const std::string& scratch_name) {
  Scene sc = load_compare_scene(source_path(scene), overrides, plugins());
  ScratchDir dir(scratch_name);
  RunOptions o;
  o.quiet = true;
  o.threads = 1;
  o.out_dir = dir.path().string();
  return run_comparison(sc, plugins(), o);
}

}  // namespace pdsim::test
