// Mutated scenes (issue "Robustness", item 1): hundreds of variants of the
// scenes in share/ (lines deleted and duplicated, numbers made 0, negative,
// huge, NaN or infinite, values of the wrong type, misspelt keys, truncated
// files, lost brackets, ...).  Each one either validates, and then a small
// version of its model is built and evaluated once, or is refused with an
// InputError whose every message names the file.  Nothing crashes, nothing
// hangs (each case runs under a watchdog), nothing fails silently (any other
// exception, or a non-finite force on the undeformed model, fails the test).
// A few dozen go through the real program too: `pdsim check` exits 0 or 2,
// with a message naming the file on 2.
#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <random>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/geometry/body.hpp"
#include "pdsim/model/model.hpp"
#include "pdsim/util/format.hpp"
#include "robustness_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

constexpr int kMutantsPerScene = 110;
const double kCaseSeconds = kSanitized ? 120.0 : 20.0;
// Models of valid mutants are built at most this large (cells of the body's
// bounding box); larger ones get a coarser lattice through --set.
constexpr double kMaxCells = 2500.0;

struct Mutant {
  std::string name;         // stands for the file name in messages
  std::string description;  // what was changed
  std::string text;
};

std::vector<fs::path> seed_scenes() {
  std::vector<fs::path> out;
  for (const char* dir : {"share/scenes/paper", "share/scenes"}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(source_path(dir), ec)) {
      if (e.path().extension() == ".toml") out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) {
      if (begin < text.size()) lines.push_back(text.substr(begin));
      break;
    }
    lines.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out.append(l).push_back('\n');
  return out;
}

bool is_key_line(const std::string& l) {
  const auto eq = l.find('=');
  const auto first = l.find_first_not_of(" \t");
  return eq != std::string::npos && first != std::string::npos && l[first] != '#' && l[first] != '[' && first < eq;
}

// Spans [begin, end) of the numbers in the value part of a key line.
std::vector<std::pair<std::size_t, std::size_t>> number_spans(const std::string& l) {
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  const auto eq = l.find('=');
  if (eq == std::string::npos) return spans;
  const auto comment = l.find('#', eq);
  const std::size_t stop = comment == std::string::npos ? l.size() : comment;
  bool in_string = false;
  for (std::size_t i = eq + 1; i < stop; ++i) {
    if (l[i] == '"') in_string = !in_string;
    if (in_string) continue;
    const bool starts = std::isdigit(static_cast<unsigned char>(l[i])) ||
                        ((l[i] == '-' || l[i] == '+' || l[i] == '.') && i + 1 < stop &&
                         std::isdigit(static_cast<unsigned char>(l[i + 1])));
    if (!starts) continue;
    std::size_t j = i + 1;
    while (j < stop && (std::isalnum(static_cast<unsigned char>(l[j])) || l[j] == '.' || l[j] == '_' ||
                        ((l[j] == '-' || l[j] == '+') && (l[j - 1] == 'e' || l[j - 1] == 'E')))) {
      ++j;
    }
    spans.emplace_back(i, j);
    i = j;
  }
  return spans;
}

class Mutator {
 public:
  Mutator(std::string name, std::string text, std::uint64_t seed)
      : name_(std::move(name)), text_(std::move(text)), lines_(split_lines(text_)), rng_(seed) {
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      if (is_key_line(lines_[i])) keys_.push_back(i);
      if (!number_spans(lines_[i]).empty()) numbers_.push_back(i);
      const auto first = lines_[i].find_first_not_of(" \t");
      if (first != std::string::npos && lines_[i][first] == '[') headers_.push_back(i);
      if (lines_[i].find('"') != std::string::npos && is_key_line(lines_[i])) strings_.push_back(i);
    }
  }

  Mutant make(int index) {
    static const char* specials[] = {"0",
                                     "0.0",
                                     "-1",
                                     "-1.0",
                                     "1.0e300",
                                     "-1.0e300",
                                     "1.0e-300",
                                     "nan",
                                     "inf",
                                     "-inf",
                                     "+inf",
                                     "-0.0",
                                     "2147483648",
                                     "9223372036854775807",
                                     "-9223372036854775808",
                                     "1e9",
                                     "5e-324",
                                     "1.7976931348623157e308",
                                     "0x7fffffff",
                                     "1_000",
                                     "1e200",
                                     "1e17",
                                     "-1e17"};
    static const char* wrong_values[] = {"\"text\"", "[1.0, 2.0]",           "true",         "{ a = 1 }", "[]", "\"\"",
                                         "[[1.0]]",  "1979-05-27T07:32:00Z", "[\"x\", 1.0]", "'lit'"};
    Mutant m;
    m.name = name_ + ".mutant" + std::to_string(index) + ".toml";
    std::vector<std::string> l = lines_;
    auto pick = [&](const std::vector<std::size_t>& from) { return from[rng_() % from.size()]; };
    auto describe = [&](const std::string& what, std::size_t line) {
      m.description = what + " (line " + std::to_string(line + 1) + ": " + lines_[line] + ")";
    };
    switch (index % 13) {
      case 0: {  // delete a line
        const std::size_t i = rng_() % l.size();
        describe("deleted", i);
        l.erase(l.begin() + static_cast<std::ptrdiff_t>(i));
        break;
      }
      case 1: {  // duplicate a line (a key or a table header)
        const std::size_t i = rng_() % 2 ? pick(keys_) : pick(headers_);
        describe("duplicated", i);
        l.insert(l.begin() + static_cast<std::ptrdiff_t>(i), l[i]);
        break;
      }
      case 2:
      case 3:
      case 4: {  // a number made special
        const std::size_t i = pick(numbers_);
        const auto spans = number_spans(l[i]);
        const auto [b, e] = spans[rng_() % spans.size()];
        const std::string v = specials[rng_() % std::size(specials)];
        describe("number -> " + v, i);
        l[i] = l[i].substr(0, b) + v + l[i].substr(e);
        break;
      }
      case 5: {  // a value of the wrong type
        const std::size_t i = pick(keys_);
        const auto eq = l[i].find('=');
        const std::string v = wrong_values[rng_() % std::size(wrong_values)];
        describe("value -> " + v, i);
        l[i] = l[i].substr(0, eq + 1) + " " + v;
        break;
      }
      case 6: {  // a misspelt key
        const std::size_t i = pick(keys_);
        std::string& s = l[i];
        const auto first = s.find_first_not_of(" \t");
        const auto eq = s.find('=');
        std::size_t end = eq;
        while (end > first && (s[end - 1] == ' ' || s[end - 1] == '\t')) --end;
        const std::size_t len = end - first;
        const int how = static_cast<int>(rng_() % 4);
        describe("misspelt key (" + std::to_string(how) + ")", i);
        if (how == 0 && len > 1) {
          s.erase(first + rng_() % len, 1);
        } else if (how == 1 && len > 1) {
          const std::size_t k = first + rng_() % (len - 1);
          std::swap(s[k], s[k + 1]);
        } else if (how == 2) {
          s.insert(end, "s");
        } else {
          s[first] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[first])));
        }
        break;
      }
      case 7: {  // truncated file
        const std::size_t at = rng_() % (text_.size() + 1);
        m.description = "truncated at byte " + std::to_string(at);
        m.text = text_.substr(0, at);
        return m;
      }
      case 8: {  // a bracket dropped
        std::vector<std::size_t> at;
        for (std::size_t k = 0; k < text_.size(); ++k) {
          if (text_[k] == '[' || text_[k] == ']' || text_[k] == '{' || text_[k] == '}') at.push_back(k);
        }
        const std::size_t k = at[rng_() % at.size()];
        m.description = "dropped '" + std::string(1, text_[k]) + "' at byte " + std::to_string(k);
        m.text = text_.substr(0, k) + text_.substr(k + 1);
        return m;
      }
      case 9: {  // two lines swapped
        const std::size_t i = rng_() % l.size(), j = rng_() % l.size();
        describe("swapped with line " + std::to_string(j + 1), i);
        std::swap(l[i], l[j]);
        break;
      }
      case 10: {  // a string made an unknown name, empty, or very long
        const std::size_t i = pick(strings_);
        const auto q = l[i].find('"'), r = l[i].find('"', q + 1);
        if (r == std::string::npos) break;
        // Issue 18: names that are paths must never become files.
        static const char* const paths[] = {"../../evil", "/abs/name", "..", "a/b", ".hidden"};
        const int how = static_cast<int>(rng_() % 4);
        const std::string v = how == 0   ? "nosuch"
                              : how == 1 ? ""
                              : how == 2 ? std::string(5000, 'x')
                                         : std::string(paths[rng_() % std::size(paths)]);
        describe("string -> \"" + v.substr(0, 10) + "\"", i);
        l[i] = l[i].substr(0, q + 1) + v + l[i].substr(r);
        break;
      }
      case 11: {  // a key line moved into another table
        const std::size_t i = pick(keys_), h = pick(headers_);
        describe("moved below line " + std::to_string(h + 1), i);
        const std::string moved = l[i];
        l.erase(l.begin() + static_cast<std::ptrdiff_t>(i));
        l.insert(l.begin() + static_cast<std::ptrdiff_t>(std::min(h + (h < i ? 1 : 0), l.size())), moved);
        break;
      }
      default: {  // bytes that are not TOML, or a table header commented out
        const std::size_t at = rng_() % (text_.size() + 1);
        static const std::string junk[] = {std::string("\0\xff\xfe", 3),
                                           "\xc3\x28",
                                           "\"unterminated",
                                           "=\n",
                                           "[[]]\n",
                                           "\t\r\n\x0b",
                                           "\xe2\x80\xae",
                                           "a.b.c.d.e = 1\n"};
        const std::string j = junk[rng_() % std::size(junk)];
        if (rng_() % 2 && !headers_.empty()) {
          const std::size_t h = pick(headers_);
          describe("header commented out", h);
          l[h] = "# " + l[h];
          break;
        }
        m.description = "inserted " + std::to_string(j.size()) + " odd bytes at byte " + std::to_string(at);
        m.text = text_.substr(0, at) + j + text_.substr(at);
        return m;
      }
    }
    m.text = join_lines(l);
    return m;
  }

 private:
  std::string name_, text_;
  std::vector<std::string> lines_;
  std::vector<std::size_t> keys_, numbers_, headers_, strings_;
  std::mt19937_64 rng_;
};

// Aborts the whole test program, naming the case, when one case runs longer
// than its bound: a hang must not pass as a slow test.
class Watchdog {
 public:
  Watchdog() : thread_([this] { watch(); }) {}
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void start(const Mutant& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    current_ = m.name + ": " + m.description;
    deadline_ = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                       std::chrono::duration<double>(kCaseSeconds));
    armed_ = true;
    cv_.notify_all();
  }
  void stop() {
    std::lock_guard<std::mutex> lock(mutex_);
    armed_ = false;
  }

 private:
  void watch() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!quit_) {
      if (armed_ && std::chrono::steady_clock::now() > deadline_) {
        std::cerr << "scene mutation test: case ran over " << kCaseSeconds << " s (hang?): " << current_ << std::endl;
        std::abort();
      }
      cv_.wait_for(lock, std::chrono::milliseconds(100));
    }
  }
  std::mutex mutex_;
  std::condition_variable cv_;
  bool quit_ = false, armed_ = false;
  std::string current_;
  std::chrono::steady_clock::time_point deadline_;
  std::thread thread_;
};

struct Tally {
  int valid = 0, refused = 0, built = 0, refused_at_build = 0;
};

// Every message of an InputError names the file.
void expect_located(const InputError& e, const Mutant& m, const char* stage) {
  ASSERT_FALSE(e.messages().empty()) << stage << ": " << m.description;
  for (const auto& msg : e.messages()) {
    EXPECT_NE(msg.find(m.name), std::string::npos)
        << stage << ": a message that does not name the file\n  " << msg << "\n  case: " << m.description;
  }
}

// The bounding box cells of a validated scene at its own spacing.
double estimated_cells(const Scene& scene) {
  const Box b = Body::from_scene(scene.root()).bounds();
  const double dx = scene.section("lattice").real("spacing");
  return ((b.max.x - b.min.x) / dx + 1.0) * ((b.max.y - b.min.y) / dx + 1.0);
}

void check_mutant(const Mutant& m, Tally& tally) {
  std::unique_ptr<Scene> scene;
  try {
    scene = std::make_unique<Scene>(load_scene_text(m.text, m.name, {}, plugins()));
  } catch (const InputError& e) {
    ++tally.refused;
    expect_located(e, m, "validation");
    return;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "validation threw " << typeid(e).name() << ": " << e.what() << "\n  case " << m.name << ": "
                  << m.description;
    return;
  }
  ++tally.valid;
  // A small version: a coarser lattice when the scene's would be large, with
  // a spacing that divides the shorter side (the seeds' sides are in whole
  // ratios), so that edge conditions still find their points.
  std::vector<std::string> overrides;
  const double cells = estimated_cells(*scene);
  if (!(cells <= kMaxCells)) {
    const Box b = Body::from_scene(scene->root()).bounds();
    const double w = b.max.x - b.min.x, h = b.max.y - b.min.y;
    const double shorter = std::min(w, h), ratio = std::max(w, h) / shorter;
    const double per_side = std::max(4.0, std::floor(std::sqrt(kMaxCells / ratio)));
    overrides.push_back("lattice.spacing=" + format_real(shorter / per_side));
  }
  try {
    std::unique_ptr<Scene> coarser;
    if (!overrides.empty()) coarser = std::make_unique<Scene>(load_scene_text(m.text, m.name, overrides, plugins()));
    const Scene& small = coarser ? *coarser : *scene;
    auto model = Model::build(small, plugins(), ModelNeeds{true});
    model->internal_force(small.has("damage"));
    for (auto c : model->points) {
      if (!std::isfinite(model->fields.fx[c]) || !std::isfinite(model->fields.fy[c])) {
        ADD_FAILURE() << "a non-finite force on the undeformed model\n  case " << m.name << ": " << m.description;
        break;
      }
    }
    ++tally.built;
  } catch (const InputError& e) {
    ++tally.refused_at_build;
    // Refused when the model is assembled (an empty family, no point in the
    // body, ...): located like any scene error, at the file or the --set.
    for (const auto& msg : e.messages()) {
      EXPECT_TRUE(msg.find(m.name) != std::string::npos || msg.find("--set") != std::string::npos)
          << "model: a message that names neither the file nor the override\n  " << msg << "\n  case " << m.name << ": "
          << m.description;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "building the model threw " << typeid(e).name() << ": " << e.what() << "\n  case " << m.name
                  << ": " << m.description;
  }
}

std::vector<Mutant> all_mutants() {
  std::vector<Mutant> out;
  std::uint64_t seed = 20240601;
  for (const auto& path : seed_scenes()) {
    Mutator mut(path.filename().string(), read_text(path), seed++);
    for (int i = 0; i < kMutantsPerScene; ++i) out.push_back(mut.make(i));
  }
  return out;
}

TEST(SceneMutation, EveryMutantValidatesOrIsRefusedWithItsFileNamed) {
  const auto mutants = all_mutants();
  ASSERT_GE(seed_scenes().size(), 4u) << "the scenes of share/ are the seeds";
  ASSERT_GE(mutants.size(), 400u);
  const OneThread one;
  Watchdog watchdog;
  Tally tally;
  for (const auto& m : mutants) {
    SCOPED_TRACE(m.name + ": " + m.description);
    watchdog.start(m);
    check_mutant(m, tally);
    watchdog.stop();
  }
  // Both outcomes occur often: the mutations are neither all harmless nor
  // all fatal, so both paths were exercised.
  EXPECT_GT(tally.refused, static_cast<int>(mutants.size() / 3));
  EXPECT_GT(tally.valid, static_cast<int>(mutants.size() / 10));
  EXPECT_GT(tally.built, tally.valid / 2);
  std::cout << "scene mutation: " << mutants.size() << " mutants: " << tally.refused << " refused, " << tally.valid
            << " valid (" << tally.built << " models built, " << tally.refused_at_build << " refused at assembly)\n";
}

// Issue 18, item 2: in every seed, each name of a probe, boundary or
// cut-out made a path (or empty) is refused, naming the file and the line of
// the name; nothing is built from it.
TEST(SceneMutation, PathLikeNamesOfFileNamedEntriesAreRefused) {
  int mutated = 0;
  for (const auto& path : seed_scenes()) {
    const auto lines = split_lines(read_text(path));
    std::string section;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const auto first = lines[i].find_first_not_of(" \t");
      if (first != std::string::npos && lines[i][first] == '[') section = lines[i].substr(first);
      const bool named = section.rfind("[[boundary]]", 0) == 0 || section.rfind("[[output.probe]]", 0) == 0 ||
                         section.rfind("[[body.cutout]]", 0) == 0;
      if (!named || lines[i].compare(first == std::string::npos ? 0 : first, 7, "name = ") != 0) continue;
      for (const char* bad : {"../../evil", "/abs/name", "", "..", "a b"}) {
        auto l = lines;
        l[i] = "name = \"" + std::string(bad) + "\"";
        const std::string name = path.filename().string() + ".name" + std::to_string(mutated++) + ".toml";
        SCOPED_TRACE(name + ": line " + std::to_string(i + 1) + " -> " + l[i]);
        try {
          load_scene_text(join_lines(l), name, {}, plugins());
          ADD_FAILURE() << "accepted";
        } catch (const InputError& e) {
          std::string all;
          for (const auto& m : e.messages()) all += m + "\n";
          EXPECT_NE(all.find(name + ":" + std::to_string(i + 1) + ":"), std::string::npos) << all;
          EXPECT_NE(all.find("a file name"), std::string::npos) << all;
        }
      }
    }
  }
  EXPECT_GE(mutated, 20) << "the seeds name boundaries and probes";
}

// The hostile fuzz seeds (fuzz/seeds/: path-like names, C11 = 1e200, an
// orientation of 1e308 deg, a self-crossing cut-out) are refused, every
// message naming the file, and each of their problems reported.
TEST(SceneMutation, HostileFuzzSeedsAreRefusedWithEveryProblemNamed) {
  const fs::path seed = source_path("fuzz/seeds/path_names.toml");
  try {
    load_scene(seed.string(), {}, plugins());
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    std::string all;
    for (const auto& m : e.messages()) {
      EXPECT_NE(m.find(seed.string()), std::string::npos) << m;
      all += m + "\n";
    }
    for (const char* part : {"key 'body.cutout.name'", "key 'boundary.name'", "key 'output.probe.name'",
                             "crosses itself", "overflows", "beyond +-1e6 deg"}) {
      EXPECT_NE(all.find(part), std::string::npos) << part << "\n" << all;
    }
  }
}

// The unmutated seeds are valid: the mutants start from working scenes.
TEST(SceneMutation, SeedScenesAreValid) {
  for (const auto& path : seed_scenes()) {
    SCOPED_TRACE(path.string());
    EXPECT_NO_THROW(load_scene(path.string(), {}, plugins()));
  }
}

// Through the program: `pdsim check` on every 12th mutant exits 0 or 2,
// and on 2 prints a message naming the file.
TEST(SceneMutation, ProgramChecksMutantsWithExitZeroOrTwo) {
  ScratchDir dir("mutants-cli");
  const auto mutants = all_mutants();
  int checked = 0, refused = 0;
  for (std::size_t i = 0; i < mutants.size(); i += 12) {
    const Mutant& m = mutants[i];
    SCOPED_TRACE(m.name + ": " + m.description);
    const fs::path file = dir / m.name;
    write_text(file, m.text);
    const CommandResult r = run_pdsim({"check", file.string()});
    ++checked;
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << "exit " << r.exit_code << "\n" << r.output;
    if (r.exit_code == 2) {
      ++refused;
      EXPECT_FALSE(r.output.empty());
      EXPECT_CONTAINS(r.output, file.string());
    } else if (r.exit_code == 0) {
      EXPECT_CONTAINS(r.output, "is valid");
    }
  }
  EXPECT_GE(checked, 30);
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace pdsim::test
