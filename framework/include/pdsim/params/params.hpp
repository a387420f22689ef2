#pragma once
// Read access to one validated scene table.  By the time a Params exists the
// table has passed schema validation and carries every default, so getters
// only convert; they throw std::logic_error on a key the schema never
// declared (a programming error, not a user error).  fail()/error() turn a
// plugin's own checks into messages with file:line:column and the dotted key.
#include <cstdint>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "pdsim/core/diagnostics.hpp"
#include "pdsim/util/vec2.hpp"


namespace pdsim {

class Params {
 public:
  Params() = default;
  // `table` holds the validated values (defaults filled in); `source` is the
  // same table as parsed, which alone keeps line and column information
  // (TOML++ does not copy source positions).  `path` is the dotted path of
  // the table ("material", "boundary.pull").
  Params(const toml::table* table, const toml::table* source, std::string path, std::string file);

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

  double real_or(const std::string& key, double fallback) const {
    return has(key) ? real(key) : fallback;
  }

  const std::string& path() const { return path_; }
  std::string key_path(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  // Where the key's value (or, if absent, this table) was written.
  SourcePos where(const std::string& key = "") const;
  // Records / throws "where: key 'path.key': message".
  void error(Diagnostics& diag, const std::string& key, const std::string& message) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  const toml::table* raw() const { return table_; }

 private:
  const toml::node& node(const std::string& key) const;
  const toml::table* table_ = nullptr;
  const toml::table* source_ = nullptr;
  std::string path_;
  std::string file_;
};

SourcePos source_of(const toml::node& node, const std::string& fallback_file);

}  // namespace pdsim
