// Interruption (issue "Robustness", item 4): SIGINT or SIGTERM to a running
// pdsim finishes the current step, then writes a final frame, a checkpoint
// and a summary marked "interrupted", and exits with 130 or 143.  A resumed
// run then ends bitwise identical to an uninterrupted one.  Static solvers
// stop cleanly too.  Real signals to a child process.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <cstdlib>

#include "framework/test_helpers.hpp"
#include "pdsim/run/interrupt.hpp"
#include "robustness_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> run_args(const fs::path& scene, const fs::path& out) {
  return {"run", scene.string(), "--out", out.string(), "--quiet", "--threads", "1"};
}

bool has_frame(const fs::path& out, const std::string& stem, long step) {
  char name[64];
  std::snprintf(name, sizeof(name), "_%06ld.vtu", step);
  return fs::is_regular_file(out / (stem + name));
}

// A dynamic run signalled once its frame at `first_frame` exists.
struct Interrupted {
  int code = -1;
  std::string output;
  nlohmann::json summary;
};
Interrupted interrupt_dynamic(const fs::path& scene, const fs::path& out, int sig, long first_frame,
                              const fs::path& log) {
  Interrupted r;
  Child child(run_args(scene, out), log);
  const bool started = wait_until(
      child, [&] { return has_frame(out, "plate", first_frame); }, 120.0);
  EXPECT_TRUE(started) << child.output();
  EXPECT_TRUE(child.running()) << "the run ended before the signal; make it longer\n" << child.output();
  child.signal(sig);
  r.code = child.wait(120.0);
  r.output = child.output();
  if (fs::is_regular_file(out / "summary.json")) r.summary = nlohmann::json::parse(read_text(out / "summary.json"));
  return r;
}

void expect_interrupted_outputs(const Interrupted& r, const fs::path& out, long steps) {
  ASSERT_TRUE(r.summary.is_object()) << r.output;
  EXPECT_EQ(r.summary.at("status"), "interrupted");
  const long done = r.summary.at("steps_completed").get<long>();
  EXPECT_GT(done, 0);
  EXPECT_LT(done, steps);
  EXPECT_EQ(r.summary.at("steps").get<long>(), steps);
  // The final frame is the step it finished, listed last in the .pvd.
  EXPECT_TRUE(has_frame(out, "plate", done)) << done;
  const auto frames = pvd_files(out / "plate.pvd");
  ASSERT_FALSE(frames.empty());
  char last[64];
  std::snprintf(last, sizeof(last), "plate_%06ld.vtu", done);
  EXPECT_EQ(frames.back(), last);
  EXPECT_EQ(std::count(frames.begin(), frames.end(), frames.back()), 1) << "the final frame is listed once";
  // A checkpoint of that step.
  char chk[64];
  std::snprintf(chk, sizeof(chk), "step_%09ld.chk", done);
  EXPECT_TRUE(fs::is_regular_file(out / "checkpoints" / chk)) << chk;
  EXPECT_TRUE(fs::is_regular_file(out / "energy.csv"));
  EXPECT_EQ(partial_files(out), std::vector<std::string>{});
  EXPECT_CONTAINS(r.output, "interrupted");
}

TEST(Interrupt, SigtermStopsAfterTheStepAndTheResumedRunIsBitwiseIdentical) {
  ScratchDir dir("interrupt-term");
  const long steps = kSanitized ? 1500 : 4000;
  const fs::path scene = dir / "plate.toml";
  // No periodic checkpoints: the interrupted run's own is the only one.
  write_text(scene, breaking_plate(kSanitized ? 50 : 80, kSanitized ? 25 : 40, steps));
  const fs::path ref = dir / "ref", out = dir / "out";
  const CommandResult full = run_pdsim(run_args(scene, ref));
  ASSERT_EQ(full.exit_code, 0) << full.output;

  const Interrupted r = interrupt_dynamic(scene, out, SIGTERM, steps / 6, dir / "term.log");
  EXPECT_EQ(r.code, 143) << r.output;
  expect_interrupted_outputs(r, out, steps);

  auto args = run_args(scene, out);
  args.push_back("--resume");
  const CommandResult resumed = run_pdsim(args);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_CONTAINS(resumed.output, "resuming from");
  // Same frames (the interrupted run's extra final frame is no longer listed),
  // bit for bit, and the same histories.
  const auto frames = pvd_files(ref / "plate.pvd");
  EXPECT_EQ(pvd_files(out / "plate.pvd"), frames);
  for (const auto& f : frames) {
    SCOPED_TRACE(f);
    expect_frames_bitwise_equal(ref / f, out / f);
  }
  EXPECT_EQ(read_text(out / "energy.csv"), read_text(ref / "energy.csv"));
  EXPECT_EQ(read_text(out / "crack.csv"), read_text(ref / "crack.csv"));
}

TEST(Interrupt, SigintExitsWith130) {
  ScratchDir dir("interrupt-int");
  const long steps = kSanitized ? 1500 : 4000;
  const fs::path scene = dir / "plate.toml";
  write_text(scene, breaking_plate(kSanitized ? 50 : 80, kSanitized ? 25 : 40, steps, "checkpoint_every = 250\n"));
  const fs::path out = dir / "out";
  const Interrupted r = interrupt_dynamic(scene, out, SIGINT, steps / 6, dir / "int.log");
  EXPECT_EQ(r.code, 130) << r.output;
  expect_interrupted_outputs(r, out, steps);
}

// `timeout` signals the child and then its whole process group, so pdsim
// gets SIGTERM twice within microseconds (issue 18, item 1).  That is one
// request: the run still stops cleanly with its summary and checkpoint.
TEST(Interrupt, ADuplicateSignalAtOnceIsOneRequest) {
  ScratchDir dir("interrupt-twice");
  const long steps = kSanitized ? 1500 : 4000;
  const fs::path scene = dir / "plate.toml", out = dir / "out";
  write_text(scene, breaking_plate(kSanitized ? 50 : 80, kSanitized ? 25 : 40, steps));
  Child child(run_args(scene, out), dir / "twice.log");
  ASSERT_TRUE(wait_until(
      child, [&] { return has_frame(out, "plate", steps / 6); }, 120.0))
      << child.output();
  ASSERT_TRUE(child.running()) << child.output();
  child.signal(SIGTERM);
  // Apart enough that the kernel does not merge them into one pending signal.
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  child.signal(SIGTERM);
  Interrupted r;
  r.code = child.wait(120.0);
  r.output = child.output();
  EXPECT_FALSE(child.killed_by_signal()) << "the second copy of the signal killed the run\n" << r.output;
  EXPECT_EQ(r.code, 143) << r.output;
  ASSERT_TRUE(fs::is_regular_file(out / "summary.json")) << r.output;
  r.summary = nlohmann::json::parse(read_text(out / "summary.json"));
  expect_interrupted_outputs(r, out, steps);
}

// The same through the real `timeout` program, which signals the group.
TEST(Interrupt, UnderTimeoutTheFinalStateIsWritten) {
  if (std::system("command -v timeout >/dev/null 2>&1") != 0) GTEST_SKIP() << "no timeout program";
  ScratchDir dir("interrupt-timeout");
  const fs::path scene = dir / "plate.toml", out = dir / "out";
  // Long enough that the 2 s limit always falls inside the run.
  write_text(scene, breaking_plate(80, 40, 2000000));
  const std::string cmd = "timeout --preserve-status 2 " + std::string(PDSIM_BINARY) + " run " + scene.string() +
                          " --out " + out.string() + " --quiet --threads 1 >" + (dir / "timeout.log").string() +
                          " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << read_text(dir / "timeout.log");
  EXPECT_EQ(WEXITSTATUS(status), 143) << read_text(dir / "timeout.log");
  ASSERT_TRUE(fs::is_regular_file(out / "summary.json")) << read_text(dir / "timeout.log");
  const auto s = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(s.at("status"), "interrupted");
  EXPECT_FALSE(fs::is_empty(out / "checkpoints"));
  EXPECT_EQ(partial_files(out), std::vector<std::string>{});
}

// A resumed run's wall_seconds covers the run before the interruption too
// (issue 18, item 11: a resumed study case reported only its last part).
TEST(Interrupt, AResumedRunsWallTimeIncludesTheEarlierPart) {
  ScratchDir dir("interrupt-wall");
  const long steps = kSanitized ? 1500 : 4000;
  const fs::path scene = dir / "plate.toml", out = dir / "out";
  write_text(scene, breaking_plate(kSanitized ? 50 : 80, kSanitized ? 25 : 40, steps));
  const long every = steps / 6;
  const Interrupted r = interrupt_dynamic(scene, out, SIGINT, 5 * every, dir / "late.log");
  ASSERT_EQ(r.code, 130) << r.output;
  ASSERT_TRUE(r.summary.is_object()) << r.output;
  const double before = r.summary.at("wall_seconds").get<double>();
  auto args = run_args(scene, out);
  args.push_back("--resume");
  const CommandResult resumed = run_pdsim(args);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const auto s = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_GE(s.at("wall_seconds").get<double>(), 0.95 * before)
      << "the resumed run's wall time does not include the " << before << " s before the interruption";
}

// The handler itself, in this process: raise() delivers each signal before
// it returns, so the second copy is never merged with the first.  Before the
// fix the second one ended the test program.
TEST(Interrupt, TheHandlerTakesASecondCopyAtOnceAsTheSameRequest) {
  clear_interrupt();
  install_interrupt_handlers();
  ASSERT_EQ(::raise(SIGTERM), 0);
  EXPECT_EQ(interrupt_signal(), SIGTERM);
  ASSERT_EQ(::raise(SIGTERM), 0);  // the process is still here
  ASSERT_EQ(::raise(SIGINT), 0);
  EXPECT_EQ(interrupt_signal(), SIGTERM);
  ::signal(SIGTERM, SIG_DFL);
  ::signal(SIGINT, SIG_DFL);
  clear_interrupt();
}

// Only a later signal is an impatient second request.
TEST(Interrupt, OnlyASignalAfterTheWindowEndsTheProcessAtOnce) {
  EXPECT_FALSE(second_signal_aborts(100.0, 100.0));
  EXPECT_FALSE(second_signal_aborts(100.0, 100.0 + 0.5 * kDuplicateSignalWindow));
  EXPECT_TRUE(second_signal_aborts(100.0, 100.0 + kDuplicateSignalWindow));
  EXPECT_TRUE(second_signal_aborts(100.0, 130.0));
}

// A killed run's temporary files are removed by the next run in that
// directory, not only by --resume.
TEST(Interrupt, OrphanedPartialFilesAreRemovedWhenARunStarts) {
  ScratchDir dir("interrupt-orphans");
  const fs::path scene = dir / "plate.toml", out = dir / "out";
  write_text(scene, breaking_plate(20, 10, 60));
  fs::create_directories(out);
  // A pid that no longer runs: a child that has exited and been reaped.
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const std::string orphan = "plate_000010.vtu." + std::to_string(gone) + ".partial";
  write_text(out / orphan, "half a frame");
  const CommandResult r = run_pdsim(run_args(scene, out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / orphan));
  EXPECT_EQ(partial_files(out), std::vector<std::string>{});
}

// A static scene that runs for seconds: the tiny scene on a 200 x 100
// lattice with m = 6 and a tolerance out of reach (CG needs many hundred
// iterations of 2.7 million bonds to get there, ADR never does).
std::string slow_static(const std::string& solver) {
  return edited(edited(edited(tiny_scene(), "max = [0.02, 0.01]", "max = [0.2, 0.1]"), "horizon_factor = 3.0",
                       "horizon_factor = 6.0"),
                "type = \"velocity_verlet\"\nsteps = 20", solver);
}

void interrupt_static(const std::string& solver, int sig, int expected_code) {
  ScratchDir dir("interrupt-static");
  const fs::path scene = dir / "plate.toml", out = dir / "out";
  write_text(scene, slow_static(solver));
  Child child(run_args(scene, out), dir / "static.log");
  // resolved.toml is written once the model is built; let it iterate a while.
  ASSERT_TRUE(wait_until(
      child, [&] { return fs::exists(out / "resolved.toml"); }, 120.0))
      << child.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_TRUE(child.running()) << "the solver finished before the signal\n" << child.output();
  const auto t0 = std::chrono::steady_clock::now();
  child.signal(sig);
  const int code = child.wait(60.0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(code, expected_code) << child.output();
  EXPECT_LT(seconds, 10.0) << "the solver did not stop promptly";
  const auto s = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(s.at("status"), "interrupted");
  EXPECT_EQ(s.at("converged"), false);
  EXPECT_GT(s.at("iterations").get<long>(), 0);
  bool warned = false;
  for (const auto& w : s.at("warnings"))
    warned = warned || w.get<std::string>().find("interrupted") != std::string::npos;
  EXPECT_TRUE(warned) << s.dump(2);
  const auto frames = pvd_files(out / "plate.pvd");
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_NO_THROW(read_vtu(out / frames.front()));
  EXPECT_EQ(partial_files(out), std::vector<std::string>{});
}

TEST(Interrupt, AdrStopsCleanly) {
  interrupt_static("type = \"adr\"\ntolerance = 1.0e-30\nmax_iterations = 100000000", SIGINT, 130);
}

TEST(Interrupt, CgStaticStopsCleanly) {
  interrupt_static("type = \"cg_static\"\ntolerance = 1.0e-30\nmax_iterations = 100000000", SIGTERM, 143);
}

}  // namespace
}  // namespace pdsim::test
