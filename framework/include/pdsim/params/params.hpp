#pragma once
// Read access to one validated scene table.  By the time a Params exists the
// table has passed schema validation and carries every default, so getters
// only convert; they throw std::logic_error on a key the schema never
// declared (a programming error, not a user error).  fail()/error() turn a
// plugin's own checks into messages with file:line:column and the dotted key.
// The TOML tables behind it stay opaque here, so that plugins compile without
// toml++; the scene loader makes Params with pdsim/params/toml_params.hpp.
#include <cstdint>
#include <string>
#include <vector>

#include "pdsim/core/diagnostics.hpp"
#include "pdsim/util/vec2.hpp"

namespace pdsim {

class Params {
 public:
  Params() = default;

  bool valid() const { return table_ != nullptr; }
  bool has(const std::string& key) const;
  double real(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;
  Vec2 vec2(const std::string& key) const;
  std::vector<double> reals(const std::string& key) const;
  std::vector<std::string> strings(const std::string& key) const;
  std::vector<Vec2> vec2s(const std::string& key) const;
  Params table(const std::string& key) const;
  std::vector<Params> tables(const std::string& key) const;

  double real_or(const std::string& key, double fallback) const { return has(key) ? real(key) : fallback; }

  const std::string& path() const { return path_; }
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  // Where the key's value (or, if absent, this table) was written.
  SourcePos where(const std::string& key = "") const;
  // Records / throws "where: key 'path.key': message".
  void error(Diagnostics& diag, const std::string& key, const std::string& message) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  friend struct TomlParams;  // params.cpp: the one place that sees the toml++ types
  Params(const void* table, const void* source, std::string path, std::string file);
  // toml::table pointers (see params_from_toml): `table_` holds the validated
  // values (defaults filled in); `source_` is the same table as parsed, which
  // alone keeps line and column information (TOML++ does not copy source
  // positions).
  const void* table_ = nullptr;
  const void* source_ = nullptr;
  std::string path_;
  std::string file_;
};

}  // namespace pdsim
