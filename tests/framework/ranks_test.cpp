// The ranks of a job (pdsim/parallel/ranks.hpp, docs/mpi.md): which launcher
// variables ask for how many ranks, a process not under mpirun is rank 0 of
// one, and a build without MPI refuses a launcher that asks for several
// rather than running copies side by side.  The MPI side runs through
// mpirun in tests/mpi/.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "framework/test_helpers.hpp"
#include "pdsim/parallel/ranks.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

// Sets (or, with nullopt, removes) an environment variable for one scope.
class EnvVar {
 public:
  EnvVar(std::string name, const std::optional<std::string>& value) : name_(std::move(name)) {
    if (const char* old = std::getenv(name_.c_str())) old_ = old;
    if (value) {
      ::setenv(name_.c_str(), value->c_str(), 1);
    } else {
      ::unsetenv(name_.c_str());
    }
  }
  ~EnvVar() {
    if (old_) {
      ::setenv(name_.c_str(), old_->c_str(), 1);
    } else {
      ::unsetenv(name_.c_str());
    }
  }

 private:
  std::string name_;
  std::optional<std::string> old_;
};

TEST(Ranks, LauncherVariablesGiveTheRankCount) {
  EnvVar ompi("OMPI_COMM_WORLD_SIZE", std::nullopt), pmix("PMIX_SIZE", std::nullopt), pmi("PMI_SIZE", std::nullopt);
  EXPECT_EQ(ranks::launcher_rank_count(), 0);  // no launcher
  {
    EnvVar v("OMPI_COMM_WORLD_SIZE", "3");
    EXPECT_EQ(ranks::launcher_rank_count(), 3);
  }
  {
    EnvVar v("PMI_SIZE", "5");
    EXPECT_EQ(ranks::launcher_rank_count(), 5);
  }
  {
    EnvVar v("PMIX_SIZE", "1");
    EXPECT_EQ(ranks::launcher_rank_count(), 1);
  }
  for (const char* junk : {"", "two", "0", "-2", "4x"}) {
    EnvVar v("OMPI_COMM_WORLD_SIZE", junk);
    EXPECT_EQ(ranks::launcher_rank_count(), 0) << "'" << junk << "'";
  }
}

TEST(Ranks, AProcessNotUnderMpirunIsRankZeroOfOne) {
  EXPECT_EQ(ranks::rank(), 0);
  EXPECT_EQ(ranks::count(), 1);
  EXPECT_TRUE(ranks::is_root());
}

TEST(Ranks, ABuildWithoutMpiRefusesSeveralRanks) {
  if (ranks::built_with_mpi()) GTEST_SKIP() << "this build has MPI (tests/mpi/ run it through mpirun)";
  ScratchDir dir("ranks-without-mpi");
  write_text(dir / "tiny.toml", tiny_scene());
  const CommandResult r =
      run_pdsim({"run", (dir / "tiny.toml").string(), "--out", (dir / "out").string()}, "OMPI_COMM_WORLD_SIZE=2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "built without MPI (PDSIM_MPI=OFF), but the launcher asked for 2 ranks");
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));
}

}  // namespace
}  // namespace pdsim::test
