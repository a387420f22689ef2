// Checkpoints and --resume (issue "Robustness", item 3): a run killed with
// SIGKILL leaves only complete files under their final names, and resuming
// it from its newest complete checkpoint ends bitwise identical to a run
// that was never interrupted: every frame, energy.csv and crack.csv.  Damage
// is on and bonds break throughout, so the bond state must be carried.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "framework/test_helpers.hpp"
#include "pdsim/util/crc32.hpp"
#include "robustness_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

const long kSteps = kSanitized ? 1600 : 4000;
const int kNx = kSanitized ? 50 : 80, kNy = kSanitized ? 25 : 40;

std::vector<std::string> run_args(const fs::path& scene, const fs::path& out) {
  return {"run", scene.string(), "--out", out.string(), "--quiet", "--threads", "1"};
}

std::vector<fs::path> checkpoints(const fs::path& out) {
  std::vector<fs::path> all;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out / "checkpoints", ec)) {
    if (e.path().extension() == ".chk") all.push_back(e.path());
  }
  std::sort(all.begin(), all.end());
  return all;
}

long step_of_checkpoint(const fs::path& p) {
  return std::stol(p.stem().string().substr(5));
}

// After a SIGKILL: every file that does not end in ".<pid>.partial" is
// complete, and the .pvd lists only complete frames.
void expect_nothing_looks_complete_that_is_not(const fs::path& out, pid_t pid, const std::string& stem) {
  const std::string partial_suffix = "." + std::to_string(pid) + ".partial";
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(out, ec)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (name.find(".partial") != std::string::npos) {
      EXPECT_TRUE(name.size() > partial_suffix.size() &&
                  name.compare(name.size() - partial_suffix.size(), partial_suffix.size(), partial_suffix) == 0)
          << "a temporary file not named <final>" << partial_suffix << ": " << name;
      continue;
    }
    const std::string ext = e.path().extension().string();
    if (ext == ".vtu") {
      EXPECT_NO_THROW(read_vtu(e.path())) << "incomplete frame under its final name: " << e.path();
    } else if (ext == ".chk") {
      const std::string bytes = read_text(e.path());
      EXPECT_TRUE(bytes.size() > 16 && bytes.compare(0, 8, "PDSIMCK2") == 0 &&
                  bytes.compare(bytes.size() - 8, 8, "ENDOFCK2") == 0)
          << "incomplete checkpoint under its final name: " << e.path();
    } else if (ext == ".pvd") {
      const std::string text = read_text(e.path());
      EXPECT_NE(text.find("</VTKFile>"), std::string::npos) << "incomplete .pvd: " << e.path();
    } else if (name == "resolved.toml") {
      EXPECT_NO_THROW(scene_from_text(read_text(e.path())));
    }
  }
  for (const auto& f : pvd_files(out / (stem + ".pvd"))) {
    ASSERT_TRUE(fs::is_regular_file(out / f)) << "the .pvd lists a missing frame " << f;
    EXPECT_NO_THROW(read_vtu(out / f)) << f;
  }
}

// The resumed run's outputs equal the uninterrupted run's: the same frames,
// bit for bit, and the same energy and crack histories.
void expect_same_outputs(const fs::path& ref, const fs::path& out, const std::string& stem) {
  const auto frames = pvd_files(ref / (stem + ".pvd"));
  ASSERT_GE(frames.size(), 3u);
  EXPECT_EQ(pvd_files(out / (stem + ".pvd")), frames);
  for (const auto& f : frames) {
    SCOPED_TRACE(f);
    expect_frames_bitwise_equal(ref / f, out / f);
  }
  EXPECT_EQ(read_text(out / "energy.csv"), read_text(ref / "energy.csv"));
  EXPECT_EQ(read_text(out / "crack.csv"), read_text(ref / "crack.csv"));
  const auto s = nlohmann::json::parse(read_text(out / "summary.json"));
  const auto r = nlohmann::json::parse(read_text(ref / "summary.json"));
  EXPECT_EQ(s.at("status"), "completed");
  EXPECT_EQ(s.at("max_damage"), r.at("max_damage"));
  EXPECT_EQ(s.at("crack").at("broken_bonds"), r.at("crack").at("broken_bonds"));
}

// Breaks bonds through the run: the broken-bond count rises after the
// checkpoint the resumed run starts from.
long broken_bonds_at(const fs::path& summary) {
  return nlohmann::json::parse(read_text(summary)).at("crack").at("broken_bonds").get<long>();
}

TEST(CheckpointResume, KilledRunsResumeBitwiseIdentical) {
  ScratchDir dir("resume-kill");
  const fs::path scene = dir / "plate.toml";
  write_text(scene, breaking_plate(kNx, kNy, kSteps, "checkpoint_every = 100\n"));
  const fs::path ref = dir / "ref", out = dir / "out";
  const CommandResult full = run_pdsim(run_args(scene, ref));
  ASSERT_EQ(full.exit_code, 0) << full.output;
  ASSERT_GT(broken_bonds_at(ref / "summary.json"), 0) << "the scene must break bonds";
  ASSERT_EQ(checkpoints(ref).size(), 2u) << "only the two newest checkpoints are kept";

  // Kill the run right after its first checkpoint, then its resumed run
  // after a newer one, then resume again to the end.
  long killed_after = 0;
  for (int round = 0; round < 2; ++round) {
    SCOPED_TRACE("kill " + std::to_string(round + 1));
    std::vector<std::string> args = run_args(scene, out);
    if (round > 0) args.push_back("--resume");
    Child child(args, dir / ("killed" + std::to_string(round) + ".log"));
    const bool newer = wait_until(
        child,
        [&] {
          const auto all = checkpoints(out);
          return !all.empty() && step_of_checkpoint(all.back()) > killed_after;
        },
        120.0);
    ASSERT_TRUE(newer) << child.output();
    ASSERT_TRUE(child.running()) << "the run ended before it could be killed; make it longer\n" << child.output();
    ASSERT_TRUE(child.signal(SIGKILL));
    ASSERT_EQ(child.wait(30.0), 128 + SIGKILL);
    EXPECT_FALSE(fs::exists(out / "summary.json")) << "a killed run never wrote its summary";
    expect_nothing_looks_complete_that_is_not(out, child.pid(), "plate");
    const auto all = checkpoints(out);
    ASSERT_FALSE(all.empty());
    killed_after = step_of_checkpoint(all.back());
    EXPECT_LT(killed_after, kSteps);
  }

  const CommandResult resumed = run_pdsim([&] {
    auto a = run_args(scene, out);
    a.push_back("--resume");
    return a;
  }());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_CONTAINS(resumed.output, "resuming from");
  EXPECT_CONTAINS(resumed.output, "(step ");
  expect_same_outputs(ref, out, "plate");
  // The resumed run removed the temporaries the killed runs left behind.
  EXPECT_EQ(partial_files(out), std::vector<std::string>{});
}

TEST(CheckpointResume, IncompleteNewestCheckpointFallsBackToTheOlderOne) {
  ScratchDir dir("resume-truncated");
  const fs::path scene = dir / "plate.toml";
  const long steps = kSanitized ? 400 : 800;
  write_text(scene, breaking_plate(30, 15, steps, "checkpoint_every = 100\n"));
  const fs::path ref = dir / "ref", out = dir / "out";
  ASSERT_EQ(run_pdsim(run_args(scene, ref)).exit_code, 0);
  ASSERT_EQ(run_pdsim(run_args(scene, out)).exit_code, 0);
  auto all = checkpoints(out);
  ASSERT_EQ(all.size(), 2u);
  // Cut the newest one short, as a crash during a non-atomic write would.
  const std::string bytes = read_text(all.back());
  write_text(all.back(), bytes.substr(0, bytes.size() / 2));
  const CommandResult r = run_pdsim([&] {
    auto a = run_args(scene, out);
    a.push_back("--resume");
    return a;
  }());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, all.front().filename().string());
  EXPECT_CONTAINS(r.output, "(step " + std::to_string(step_of_checkpoint(all.front())) + ")");
  expect_same_outputs(ref, out, "plate");
}

// The scene of a completed 400-step run of the breaking plate with a
// checkpoint every 100 steps, into dir/out.
fs::path checkpointed_run(const ScratchDir& dir, int nx, int ny) {
  const fs::path scene = dir / "plate.toml";
  write_text(scene, breaking_plate(nx, ny, 400, "checkpoint_every = 100\n"));
  const CommandResult r = run_pdsim(run_args(scene, dir / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return scene;
}

// The checksum is the standard CRC-32 (its check value), and sees one bit.
TEST(CheckpointResume, Crc32IsTheStandardOne) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(crc32(""), 0u);
  EXPECT_NE(crc32("123456788"), crc32("123456789"));
  EXPECT_EQ(crc32("6789", crc32("12345")), crc32("123456789"));
}

// One flipped byte inside a complete checkpoint (issue 18, item 4) was
// resumed from silently, with a different result.  Its checksum no longer
// matches: the resume is refused with exit 2, naming the file.
TEST(CheckpointResume, ACorruptedCheckpointIsRefused) {
  ScratchDir dir("resume-corrupt");
  const fs::path scene = checkpointed_run(dir, 30, 15), out = dir / "out";
  const auto all = checkpoints(out);
  ASSERT_EQ(all.size(), 2u);
  std::string bytes = read_text(all.back());
  ASSERT_GT(bytes.size(), 5001u);
  bytes[5000] = static_cast<char>(bytes[5000] ^ 0x10);
  write_text(all.back(), bytes);
  auto args = run_args(scene, out);
  args.push_back("--resume");
  const CommandResult r = run_pdsim(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, all.back().filename().string());
  EXPECT_CONTAINS(r.output, "corrupted");
  EXPECT_NOT_CONTAINS(r.output, "resuming from");
}

TEST(CheckpointResume, ResumeWithoutACheckpointStartsFromStepZero) {
  ScratchDir dir("resume-none");
  const fs::path scene = dir / "plate.toml";
  write_text(scene, breaking_plate(20, 10, 120));
  const CommandResult r = run_pdsim([&] {
    auto a = run_args(scene, dir / "out");
    a.push_back("--resume");
    return a;
  }());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "no complete checkpoint");
  EXPECT_CONTAINS(r.output, "starting from step 0");
}

TEST(CheckpointResume, CheckpointOfAnotherSceneIsRefused) {
  ScratchDir dir("resume-other");
  const fs::path scene = checkpointed_run(dir, 20, 10), out = dir / "out";
  auto args = run_args(scene, out);
  args.insert(args.end(), {"--resume", "--set", "material.youngs_modulus=210e9"});
  const CommandResult r = run_pdsim(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "different scene");
  EXPECT_CONTAINS(r.output, "checkpoints");
}

}  // namespace
}  // namespace pdsim::test
