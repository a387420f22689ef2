#include "pdsim/params/schema.hpp"

#include <sstream>
#include <stdexcept>

#include "pdsim/util/format.hpp"

namespace pdsim {

const char* param_type_name(ParamType type) {
  switch (type) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::String: return "string";
    case ParamType::Vec2: return "[real, real]";
    case ParamType::RealList: return "list of reals";
    case ParamType::StringList: return "list of strings";
    case ParamType::Vec2List: return "list of [real, real]";
    case ParamType::Table: return "table";
    case ParamType::TableArray: return "array of tables";
  }
  return "?";
}

std::string ParamSpec::default_string() const {
  struct Visitor {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(double v) const { return format_real(v); }
    std::string operator()(std::int64_t v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return "\"" + v + "\""; }
    std::string operator()(const std::vector<double>& v) const {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_real(v[i]);
      return s + "]";
    }
    std::string operator()(const std::vector<std::string>& v) const {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", \"" : "\"") + v[i] + "\"";
      return s + "]";
    }
  };
  return std::visit(Visitor{}, default_value);
}

std::string ParamSpec::range_string() const {
  if (!choices.empty()) return "one of: " + join(choices, ", ");
  if (!plugin_kind.empty()) return "a registered " + plugin_kind + " plugin";
  if (min && max) {
    return std::string(min_exclusive ? "(" : "[") + format_real(*min) + ", " + format_real(*max) +
           (max_exclusive ? ")" : "]");
  }
  if (min) return std::string(min_exclusive ? "> " : ">= ") + format_real(*min);
  if (max) return std::string(max_exclusive ? "< " : "<= ") + format_real(*max);
  return "";
}

ParamSpec& Schema::add(std::string name, ParamType type) {
  for (const auto& p : params_) {
    if (p.name == name) throw std::logic_error("parameter '" + name + "' declared twice");
  }
  ParamSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  params_.push_back(std::move(spec));
  return params_.back();
}

ParamSpec& Schema::table(std::string name, Schema nested) {
  ParamSpec& p = add(std::move(name), ParamType::Table);
  p.nested = std::make_shared<const Schema>(std::move(nested));
  return p;
}

ParamSpec& Schema::table_array(std::string name, Schema nested) {
  ParamSpec& p = add(std::move(name), ParamType::TableArray);
  p.nested = std::make_shared<const Schema>(std::move(nested));
  return p;
}

Discriminator& Schema::discriminate_by(std::string key, std::string doc) {
  discriminator_ = Discriminator{};
  discriminator_->key = std::move(key);
  discriminator_->doc = std::move(doc);
  return *discriminator_;
}

const ParamSpec* Schema::find(const std::string& name) const {
  for (const auto& p : params_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

void Schema::merge(const Schema& other) {
  for (const auto& p : other.params_) {
    if (find(p.name)) throw std::logic_error("parameter '" + p.name + "' declared twice");
    params_.push_back(p);
  }
}

}  // namespace pdsim
