#pragma once
// Collected scene problems.  Validation never stops at the first error: every
// problem is recorded with its source position and dotted key, then reported
// together, so that one run of `pdsim check` shows them all.
#include <string>
#include <vector>

namespace pdsim {

struct SourcePos {
  std::string file;  // scene path as the user gave it, or "--set KEY=VALUE"
  int line = 0;      // 1-based; 0 when unknown (defaults, overrides)
  int column = 0;
  bool from_override() const { return file.rfind("--set", 0) == 0 || file.rfind("--unset", 0) == 0; }
  std::string str() const;  // "scene.toml:14:1" or "--set 'a.b=1'"
};

struct Diagnostic {
  SourcePos where;
  std::string message;  // already names the dotted key
  // A message without a place is already complete (a plugin check's
  // Params::fail carries its own "file:line:col: ").
  std::string str() const { return where.file.empty() && where.line <= 0 ? message : where.str() + ": " + message; }
};

class Diagnostics {
 public:
  void error(SourcePos where, std::string message) { errors_.push_back({std::move(where), std::move(message)}); }
  void warning(std::string message) { warnings_.push_back(std::move(message)); }
  bool has_errors() const { return !errors_.empty(); }
  const std::vector<Diagnostic>& errors() const { return errors_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::vector<std::string> error_strings() const;
  // Throws InputError with every collected message when there is any error.
  void throw_if_errors() const;

 private:
  std::vector<Diagnostic> errors_;
  std::vector<std::string> warnings_;
};

}  // namespace pdsim
