#pragma once
// Helpers of the robustness tests: the pdsim program as a child process
// (fork/exec, so a test can signal or kill it mid-run), frames compared bit
// for bit, a small dynamic scene with damage, and a tmpfs for full-disk
// tests.
#include <gtest/gtest.h>

#include <omp.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "pdsim/core/errors.hpp"
#include "pdsim/output/vtk_io.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {

// True when the tests are built with the address sanitizer: slower, so some
// tests pick smaller sizes.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

// One OpenMP thread while it lives, then the previous count again.  The
// small models of these tests run faster on one thread than on a shared,
// loaded machine's two, and the rest of the test program keeps its default.
class OneThread {
 public:
  OneThread() : previous_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(previous_); }
  OneThread(const OneThread&) = delete;
  OneThread& operator=(const OneThread&) = delete;

 private:
  int previous_;
};

// The pdsim program running as a child process, its stdout and stderr in a
// log file.
class Child {
 public:
  Child(const std::vector<std::string>& args, const std::filesystem::path& log) : log_(log) {
    std::vector<std::string> argv_s{PDSIM_BINARY};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string log_s = log.string();
    pid_ = ::fork();
    if (pid_ == 0) {  // only async-signal-safe calls until exec
      const int fd = ::open(log_s.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
      }
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  bool signal(int sig) const { return pid_ > 0 && ::kill(pid_, sig) == 0; }
  // Exit code, 128 + signal when killed by one, or -1 after `timeout_s`
  // (the child is then killed).
  int wait(double timeout_s) {
    const auto t0 = std::chrono::steady_clock::now();
    for (;;) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        reaped_ = true;
        signalled_ = WIFSIGNALED(status);
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        reaped_ = true;
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  bool killed_by_signal() const { return signalled_; }
  // Whether the child is still running (not reaped, no exit status yet).
  bool running() {
    if (reaped_) return false;
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      signalled_ = WIFSIGNALED(status);
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return false;
    }
    return true;
  }
  int exit_code_after_running() const { return exit_code_; }
  std::string output() const { return read_text(log_); }

 private:
  std::filesystem::path log_;
  pid_t pid_ = -1;
  bool reaped_ = false;
  bool signalled_ = false;
  int exit_code_ = -1;
};

// Polls `ready` every millisecond while the child runs; true once it holds,
// false when the child ended first or `timeout_s` passed.
inline bool wait_until(Child& child, const std::function<bool()>& ready, double timeout_s) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < timeout_s) {
    if (ready()) return true;
    if (!child.running()) return ready();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// The messages of the InputError that `load` throws, one a line; "" and a
// test failure when it throws none.
inline std::string input_error_of(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& e) {
    std::string all;
    for (const auto& m : e.messages()) all.append(m).append("\n");
    return all;
  }
  ADD_FAILURE() << "the input was accepted";
  return "";
}

// Files in a directory (names), sorted.
inline std::vector<std::string> file_names(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Every file under `dir` whose name contains ".partial".
inline std::vector<std::string> partial_files(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir, ec)) {
    if (e.path().filename().string().find(".partial") != std::string::npos) out.push_back(e.path().string());
  }
  return out;
}

// The `file="..."` entries of a .pvd, in order.
inline std::vector<std::string> pvd_files(const std::filesystem::path& pvd) {
  const std::string text = read_text(pvd);
  std::vector<std::string> files;
  for (std::size_t at = text.find("file=\""); at != std::string::npos; at = text.find("file=\"", at + 1)) {
    const std::size_t begin = at + 6, end = text.find('"', begin);
    files.push_back(text.substr(begin, end - begin));
  }
  return files;
}

// Two frames hold the same points and the same arrays, bit for bit.
inline void expect_frames_bitwise_equal(const std::filesystem::path& a, const std::filesystem::path& b) {
  const PointCloud x = read_vtu(a), y = read_vtu(b);
  ASSERT_EQ(x.positions.size(), y.positions.size());
  ASSERT_EQ(x.arrays.size(), y.arrays.size());
  for (std::size_t i = 0; i < x.arrays.size(); ++i) {
    const PointArray &p = x.arrays[i], &q = y.arrays[i];
    ASSERT_EQ(p.name, q.name);
    ASSERT_EQ(p.values.size(), q.values.size()) << p.name;
    std::size_t differ = 0, first = 0;
    for (std::size_t k = 0; k < p.values.size(); ++k) {
      if (std::memcmp(&p.values[k], &q.values[k], sizeof(double)) != 0) {
        if (differ++ == 0) first = k;
      }
    }
    EXPECT_EQ(differ, 0u) << "array '" << p.name << "' differs in " << differ << " of " << p.values.size()
                          << " values, first at " << first << ": " << p.values[first] << " vs " << q.values[first];
  }
}

// The largest absolute value of an array of a frame.
inline double max_abs(const PointCloud& c, const std::string& name) {
  double m = 0.0;
  for (const auto& a : c.arrays) {
    if (a.name != name) continue;
    for (double v : a.values) m = std::max(m, std::abs(v));
  }
  return m;
}

// A tmpfs of `bytes` mounted on `dir` while it lives (root only; mounting
// may also be refused inside a container).  ok() tells whether it is there.
class SmallTmpfs {
 public:
  SmallTmpfs(const std::filesystem::path& dir, std::size_t bytes, bool read_only = false) : dir_(dir) {
    std::filesystem::create_directories(dir);
    if (::geteuid() != 0) return;
    const std::string opts = "size=" + std::to_string(bytes) + ",mode=0755";
    ok_ = ::mount("tmpfs", dir.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, opts.c_str()) == 0;
  }
  ~SmallTmpfs() {
    if (ok_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool ok() const { return ok_; }

 private:
  std::filesystem::path dir_;
  bool ok_ = false;
};

// A velocity-driven plate with damage and a pre-crack: bonds break during the
// run, so checkpoints must carry the bond state.  nx x ny points, m = 3.
inline std::string breaking_plate(int nx, int ny, long steps, const std::string& output_extra = "",
                                  const std::string& solver_extra = "") {
  const double dx = 1.0e-4;
  auto num = [](double v) {
    char b[64];
    std::snprintf(b, sizeof(b), "%.17g", v);
    return std::string(b);
  };
  std::string s;
  s.append("[scene]\nname = \"breaking plate\"\nthickness = 1.0e-4\n");
  s.append("[lattice]\nspacing = ").append(num(dx)).append("\nhorizon_factor = 3.0\n");
  s.append("[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [")
      .append(num(nx * dx))
      .append(", ")
      .append(num(ny * dx))
      .append("]\n");
  s.append("[[crack]]\nfrom = [").append(num(nx * dx / 2)).append(", 0.0]\nto = [").append(num(nx * dx / 2));
  s.append(", ").append(num(ny * dx / 3)).append("]\n");
  s.append(
      "[material]\ntype = \"bb_isotropic\"\nyoungs_modulus = 200.0e9\ndensity = 7800.0\n"
      "fracture_toughness = 2.0e6\n");
  s.append("[damage]\ntype = \"critical_stretch\"\n");
  s.append(
      "[[boundary]]\nname = \"left\"\ntype = \"velocity\"\nside = \"left\"\nvelocity = [-20.0, 0.0]\n"
      "components = [\"x\"]\n");
  s.append(
      "[[boundary]]\nname = \"right\"\ntype = \"velocity\"\nside = \"right\"\nvelocity = [20.0, 0.0]\n"
      "components = [\"x\"]\n");
  s.append("[solver]\ntype = \"velocity_verlet\"\nsteps = ").append(std::to_string(steps)).append("\n");
  s.append(solver_extra);
  s.append("[output]\nevery = ").append(std::to_string(std::max<long>(1, steps / 6))).append("\n");
  s.append("fields = [\"displacement\", \"velocity\", \"damage\"]\npicture = false\n");
  s.append(output_extra);
  return s;
}

}  // namespace pdsim::test
