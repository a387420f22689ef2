#include "pdsim/params/params.hpp"

#include <toml++/toml.h>
#include <stdexcept>

#include "pdsim/core/errors.hpp"
#include "pdsim/params/toml_params.hpp"

namespace pdsim {

namespace {

// The opaque table pointers of Params, as what they are.
const toml::table* toml_table(const void* table) {
  return static_cast<const toml::table*>(table);
}

}  // namespace

struct TomlParams {
  static Params make(const toml::table* table, const toml::table* source, std::string path, std::string file) {
    return Params(table, source, std::move(path), std::move(file));
  }
  static const toml::node& node(const Params& p, const std::string& key) {
    const toml::node* n = p.table_ ? toml_table(p.table_)->get(key) : nullptr;
    if (!n) throw std::logic_error("scene key '" + p.key_path(key) + "' is not set");
    return *n;
  }
};

Params params_from_toml(const toml::table* table, const toml::table* source, std::string path, std::string file) {
  return TomlParams::make(table, source, std::move(path), std::move(file));
}

SourcePos source_of(const toml::node& node, const std::string& fallback_file) {
  SourcePos pos;
  const auto& src = node.source();
  pos.file = src.path ? *src.path : fallback_file;
  pos.line = static_cast<int>(src.begin.line);
  pos.column = static_cast<int>(src.begin.column);
  return pos;
}

Params::Params(const void* table, const void* source, std::string path, std::string file)
    : table_(table), source_(source), path_(std::move(path)), file_(std::move(file)) {}

bool Params::has(const std::string& key) const {
  return table_ && toml_table(table_)->contains(key);
}

double Params::real(const std::string& key) const {
  const auto& n = TomlParams::node(*this, key);
  if (auto v = n.value<double>()) return *v;  // integers convert too
  throw std::logic_error("scene key '" + key_path(key) + "' is not a number");
}

std::int64_t Params::integer(const std::string& key) const {
  if (auto v = TomlParams::node(*this, key).value_exact<std::int64_t>()) return *v;
  throw std::logic_error("scene key '" + key_path(key) + "' is not an integer");
}

bool Params::boolean(const std::string& key) const {
  if (auto v = TomlParams::node(*this, key).value_exact<bool>()) return *v;
  throw std::logic_error("scene key '" + key_path(key) + "' is not a boolean");
}

std::string Params::string(const std::string& key) const {
  if (auto v = TomlParams::node(*this, key).value_exact<std::string>()) return *v;
  throw std::logic_error("scene key '" + key_path(key) + "' is not a string");
}

std::vector<double> Params::reals(const std::string& key) const {
  const auto* arr = TomlParams::node(*this, key).as_array();
  if (!arr) throw std::logic_error("scene key '" + key_path(key) + "' is not an array");
  std::vector<double> out;
  for (const auto& e : *arr) out.push_back(e.value<double>().value_or(0.0));
  return out;
}

Vec2 Params::vec2(const std::string& key) const {
  const auto v = reals(key);
  if (v.size() != 2) throw std::logic_error("scene key '" + key_path(key) + "' is not [x, y]");
  return {v[0], v[1]};
}

std::vector<std::string> Params::strings(const std::string& key) const {
  const auto* arr = TomlParams::node(*this, key).as_array();
  if (!arr) throw std::logic_error("scene key '" + key_path(key) + "' is not an array");
  std::vector<std::string> out;
  for (const auto& e : *arr) out.push_back(e.value<std::string>().value_or(""));
  return out;
}

std::vector<Vec2> Params::vec2s(const std::string& key) const {
  const auto* arr = TomlParams::node(*this, key).as_array();
  if (!arr) throw std::logic_error("scene key '" + key_path(key) + "' is not an array");
  std::vector<Vec2> out;
  for (const auto& e : *arr) {
    const auto* p = e.as_array();
    if (!p || p->size() != 2) throw std::logic_error("scene key '" + key_path(key) + "' entry is not [x, y]");
    out.push_back({(*p)[0].value<double>().value_or(0.0), (*p)[1].value<double>().value_or(0.0)});
  }
  return out;
}

Params Params::table(const std::string& key) const {
  const auto* t = TomlParams::node(*this, key).as_table();
  if (!t) throw std::logic_error("scene key '" + key_path(key) + "' is not a table");
  const toml::node* from = source_ ? toml_table(source_)->get(key) : nullptr;
  const toml::table* src = from ? from->as_table() : nullptr;
  return Params(t, src, key_path(key), file_);
}

std::vector<Params> Params::tables(const std::string& key) const {
  std::vector<Params> out;
  if (!has(key)) return out;
  const auto* arr = TomlParams::node(*this, key).as_array();
  if (!arr) throw std::logic_error("scene key '" + key_path(key) + "' is not an array of tables");
  const toml::node* from = source_ ? toml_table(source_)->get(key) : nullptr;
  const toml::array* src_arr = from ? from->as_array() : nullptr;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto* t = (*arr)[i].as_table();
    if (!t) continue;
    const toml::table* src = src_arr && i < src_arr->size() ? (*src_arr)[i].as_table() : nullptr;
    std::string name = t->get("name") ? t->get("name")->value<std::string>().value_or("") : "";
    out.push_back(TomlParams::make(t, src, key_path(key) + "." + (name.empty() ? std::to_string(i) : name), file_));
  }
  return out;
}

SourcePos Params::where(const std::string& key) const {
  if (source_ && !key.empty()) {
    if (const toml::node* n = toml_table(source_)->get(key)) {
      SourcePos p = source_of(*n, file_);
      if (p.line > 0 || p.from_override()) return p;
    }
  }
  if (source_) {
    SourcePos p = source_of(*toml_table(source_), file_);
    if (p.line > 0 || p.from_override()) return p;
  }
  SourcePos p;
  p.file = file_;
  return p;
}

void Params::error(Diagnostics& diag, const std::string& key, const std::string& message) const {
  diag.error(where(key), "key '" + key_path(key) + "': " + message);
}

void Params::fail(const std::string& key, const std::string& message) const {
  throw InputError(where(key).str() + ": key '" + key_path(key) + "': " + message);
}

}  // namespace pdsim
