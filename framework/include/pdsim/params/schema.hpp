#pragma once
// Declared parameters.  Every key a scene may contain is declared here, by the
// framework for its own sections and by each plugin for its section, with a
// type, a unit, a default or "required", an allowed range and a one-line doc.
// The same declarations validate scenes, fill defaults and print
// `pdsim plugins NAME`.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace pdsim {

enum class ParamType {
  Real,  // TOML float or integer
  Integer,
  Boolean,
  String,
  Vec2,        // [x, y]
  RealList,    // [a, b, ...]
  StringList,  // ["a", "b"]
  Vec2List,    // [[x, y], ...]
  Table,       // nested table with its own schema
  TableArray,  // [[array.of.tables]] with its own schema
};

const char* param_type_name(ParamType type);

using DefaultValue = std::variant<std::monostate, double, std::int64_t, bool, std::string, std::vector<double>,
                                  std::vector<std::string>>;

class Schema;

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Real;
  std::string unit;  // SI unit, "1" for dimensionless, "" for non-numeric
  std::string doc;   // one line
  DefaultValue default_value;
  bool required = false;
  std::optional<double> min, max;  // numeric range (also bounds every list entry)
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> choices;      // allowed strings (String, StringList)
  std::string choice_noun;               // "mode": a refusal reads "'x' is not a mode (one of: ...)"
  std::string plugin_kind;               // String: must name a registered plugin of this kind
  std::optional<std::size_t> length;     // exact list length
  std::shared_ptr<const Schema> nested;  // Table / TableArray; none: keys the schema does not know (kept as written)
  bool auto_create = false;              // Table: created with its defaults when absent

  // Fluent set-up, so declarations read like a table.
  ParamSpec& with_unit(std::string u) {
    unit = std::move(u);
    return *this;
  }
  ParamSpec& with_doc(std::string d) {
    doc = std::move(d);
    return *this;
  }
  ParamSpec& with_default(DefaultValue v) {
    default_value = std::move(v);
    return *this;
  }
  ParamSpec& make_required() {
    required = true;
    return *this;
  }
  ParamSpec& at_least(double v) {
    min = v;
    min_exclusive = false;
    return *this;
  }
  ParamSpec& above(double v) {
    min = v;
    min_exclusive = true;
    return *this;
  }
  ParamSpec& at_most(double v) {
    max = v;
    max_exclusive = false;
    return *this;
  }
  ParamSpec& below(double v) {
    max = v;
    max_exclusive = true;
    return *this;
  }
  ParamSpec& positive() { return above(0.0); }
  ParamSpec& one_of(std::vector<std::string> c) {
    choices = std::move(c);
    return *this;
  }
  ParamSpec& one_of(std::vector<std::string> c, std::string noun) {
    choice_noun = std::move(noun);
    return one_of(std::move(c));
  }
  ParamSpec& naming_plugin(std::string kind) {
    plugin_kind = std::move(kind);
    return *this;
  }
  ParamSpec& with_length(std::size_t n) {
    length = n;
    return *this;
  }

  bool has_default() const { return !std::holds_alternative<std::monostate>(default_value); }
  std::string default_string() const;  // TOML literal of the default, "" if none
  std::string range_string() const;    // "> 0", "[0, 1)", "one of: a, b", ""
};

// A variant-selecting key, such as `type` in [material] or `shape` in [body]:
// its value picks which further keys are allowed.  Variants come either from
// a built-in table (shapes, boundary types) or from the plugin registry.
struct Discriminator {
  std::string key;
  std::string doc;
  std::string plugin_kind;                 // variants = registered plugins of this kind
  std::map<std::string, Schema> variants;  // or these built-in ones
  std::optional<std::string> default_variant;
};

class Schema {
 public:
  ParamSpec& add(std::string name, ParamType type);
  ParamSpec& real(std::string name) { return add(std::move(name), ParamType::Real); }
  ParamSpec& integer(std::string name) { return add(std::move(name), ParamType::Integer); }
  ParamSpec& boolean(std::string name) { return add(std::move(name), ParamType::Boolean); }
  ParamSpec& string(std::string name) { return add(std::move(name), ParamType::String); }
  ParamSpec& vec2(std::string name) { return add(std::move(name), ParamType::Vec2); }
  ParamSpec& real_list(std::string name) { return add(std::move(name), ParamType::RealList); }
  ParamSpec& string_list(std::string name) { return add(std::move(name), ParamType::StringList); }
  ParamSpec& vec2_list(std::string name) { return add(std::move(name), ParamType::Vec2List); }
  ParamSpec& table(std::string name, Schema nested);
  ParamSpec& table_array(std::string name, Schema nested);
  // A table (array of tables) whose keys are free, such as a study's scene
  // keys: checked for its type only, its contents read by their owner.
  ParamSpec& open_table(std::string name) { return add(std::move(name), ParamType::Table); }
  ParamSpec& open_table_array(std::string name) { return add(std::move(name), ParamType::TableArray); }

  Discriminator& discriminate_by(std::string key, std::string doc);

  const std::vector<ParamSpec>& params() const { return params_; }
  const ParamSpec* find(const std::string& name) const;
  const std::optional<Discriminator>& discriminator() const { return discriminator_; }
  // Appends every parameter of `other` (used to merge common and variant keys).
  void merge(const Schema& other);

 private:
  std::vector<ParamSpec> params_;
  std::optional<Discriminator> discriminator_;
};

}  // namespace pdsim
