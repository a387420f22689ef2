#pragma once
// Helpers of the framework and CLI tests: the test-only plugin libraries,
// a small scene to edit, positions in scene text, and a substring check.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "support/test_support.hpp"

// EXPECT_CONTAINS(text, part): `part` occurs in `text` (both printed if not).
#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "expected to find: " << (part) << "\nin: " << (text)
#define EXPECT_NOT_CONTAINS(text, part) \
  EXPECT_EQ(std::string(text).find(part), std::string::npos) << "expected not to find: " << (part) << "\nin: " << (text)

namespace pdsim::test {

// Test plugin libraries of tests/plugins/ are built into
// build/lib/pdsim/test-plugins/.  That directory holds libraries that
// conflict on purpose (a duplicate name, a foreign ABI), so tests load one
// file at a time, never the whole directory.

// The library of test plugin target pdsim_test_<name>, e.g. "good".
inline std::filesystem::path test_plugin_library(const std::string& name) {
  std::string file = "libpdsim_test_";
  file.append(name).append(".so");
  return std::filesystem::path(PDSIM_TEST_PLUGIN_DIR) / file;
}

// A real plugin library of build/lib/pdsim/plugins, e.g. "bb_isotropic".
inline std::filesystem::path real_plugin_library(const std::string& name) {
  std::string file = "libpdsim_";
  file.append(name).append(".so");
  return std::filesystem::path(PDSIM_PLUGIN_DIR) / file;
}

// A small valid scene: 20 x 10 points, m = 3, bond-based steel, clamped on
// the left and pulled on the right, a few explicit steps.  Tests edit it
// line by line, so each key sits on a line of its own.
inline const std::string& tiny_scene() {
  static const std::string text = R"([scene]
name = "tiny"
plane = "stress"
thickness = 1.0e-3

[lattice]
spacing = 1.0e-3
horizon_factor = 3.0

[body]
shape = "rectangle"
min = [0.0, 0.0]
max = [0.02, 0.01]

[material]
type = "bb_isotropic"
youngs_modulus = 200.0e9
density = 7800.0
fracture_toughness = 50.0e6

[[boundary]]
name = "clamp"
type = "fixed"
side = "left"

[[boundary]]
name = "pull"
type = "traction"
side = "right"
traction = [1.0e8, 0.0]

[solver]
type = "velocity_verlet"
steps = 20

[output]
every = 10
)";
  return text;
}

// `text` with the first occurrence of `from` replaced by `to` (which may be
// empty, to delete a line); throws when `from` does not occur, so a test
// cannot silently edit nothing.
inline std::string edited(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("scene text has no '" + from + "'");
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

// 1-based line and column of the first occurrence of `needle` in `text`,
// counted from the text itself, as editors and TOML++ count.
struct TextPosition {
  int line = 1;
  int column = 1;
};
inline TextPosition text_position(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) throw std::logic_error("scene text has no '" + needle + "'");
  TextPosition p;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      line_start = i + 1;
    }
  }
  p.column = static_cast<int>(at - line_start) + 1;
  return p;
}

// "file:line:column" of the first occurrence of `needle` in `text`.
inline std::string position_of(const std::string& text, const std::string& needle,
                               const std::string& file = "test.toml") {
  const TextPosition p = text_position(text, needle);
  std::string out = file;
  out.append(":").append(std::to_string(p.line)).append(":").append(std::to_string(p.column));
  return out;
}

}  // namespace pdsim::test
