#include "pdsim/scene/validate.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "pdsim/params/params.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace {

struct Context {
  const std::string& file;
  const Registry& registry;
  Diagnostics& diag;
};

SourcePos pos_of(const toml::source_region& src, const std::string& file) {
  SourcePos p;
  p.file = src.path ? *src.path : file;
  p.line = static_cast<int>(src.begin.line);
  p.column = static_cast<int>(src.begin.column);
  return p;
}

std::string dotted(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string describe(const toml::node& n) {
  std::ostringstream os;
  switch (n.type()) {
    case toml::node_type::string: os << "string \"" << *n.value<std::string>() << "\""; break;
    case toml::node_type::integer: os << "integer " << *n.value<std::int64_t>(); break;
    case toml::node_type::floating_point: os << "real " << format_real(*n.value<double>()); break;
    case toml::node_type::boolean: os << "boolean " << (*n.value<bool>() ? "true" : "false"); break;
    case toml::node_type::array: os << "an array"; break;
    case toml::node_type::table: os << "a table"; break;
    default: os << n.type(); break;
  }
  return os.str();
}

const char* expected_text(ParamType t) {
  switch (t) {
    case ParamType::Real: return "a real number";
    case ParamType::Integer: return "an integer";
    case ParamType::Boolean: return "true or false";
    case ParamType::String: return "a string";
    case ParamType::Vec2: return "a pair [x, y] of numbers";
    case ParamType::RealList: return "an array of numbers";
    case ParamType::StringList: return "an array of strings";
    case ParamType::Vec2List: return "an array of [x, y] pairs";
    case ParamType::Table: return "a table";
    case ParamType::TableArray: return "an array of tables ([[...]])";
  }
  return "?";
}

bool is_number(const toml::node& n) {
  return n.is_floating_point() || n.is_integer();
}

// Range check of one number; returns "" if fine, else the reason.
std::string range_problem(const ParamSpec& spec, double v) {
  if (!std::isfinite(v)) return "must be finite";
  const bool low = spec.min && (spec.min_exclusive ? !(v > *spec.min) : !(v >= *spec.min));
  const bool high = spec.max && (spec.max_exclusive ? !(v < *spec.max) : !(v <= *spec.max));
  if (low || high) return "value " + format_real(v) + " is out of range (allowed: " + spec.range_string() + ")";
  return "";
}

class Validator {
 public:
  explicit Validator(Context ctx) : ctx_(ctx) {}

  toml::table table(const toml::table& in, const Schema& schema, const std::string& path) {
    toml::table out;

    // 1. Resolve the variant selected by the discriminator, if any.
    Schema effective;
    effective.merge(schema);
    std::string variant;
    bool variant_ok = true;
    std::string variant_desc;
    if (const auto& disc = schema.discriminator()) {
      variant_ok = resolve_variant(in, *disc, path, effective, variant, out);
      variant_desc = disc->key + " '" + variant + "'";
    }

    // 2. Every present key must be declared, of the right type, in range.
    for (auto&& [key, node] : in) {
      const std::string k(key.str());
      if (schema.discriminator() && k == schema.discriminator()->key) continue;
      const ParamSpec* spec = effective.find(k);
      if (!spec) {
        if (!variant_ok) continue;  // the variant is unknown: its keys cannot be judged
        report_unknown(key, k, path, effective, schema, variant_desc);
        continue;
      }
      check_value(node, *spec, dotted(path, k), out, k);
    }

    // 3. Missing keys: required ones are errors, the rest get defaults.
    if (variant_ok) {
      for (const auto& spec : effective.params()) {
        if (in.contains(spec.name)) continue;
        if (spec.required) {
          std::string msg = "missing required key '" + dotted(path, spec.name) + "'";
          if (!spec.doc.empty())
            msg += " (" + spec.doc + (spec.unit.empty() || spec.unit == "1" ? "" : ", " + spec.unit) + ")";
          ctx_.diag.error(pos_of(in.source(), ctx_.file), msg);
        } else if (spec.type == ParamType::Table && spec.auto_create && spec.nested) {
          toml::table empty;
          out.insert_or_assign(spec.name, table(empty, *spec.nested, dotted(path, spec.name)));
        } else if (spec.has_default()) {
          insert_default(out, spec);
        }
      }
    }
    return out;
  }

 private:
  bool resolve_variant(const toml::table& in, const Discriminator& disc, const std::string& path, Schema& effective,
                       std::string& variant, toml::table& out) {
    const toml::node* sel = in.get(disc.key);
    std::vector<std::string> names;
    if (!disc.plugin_kind.empty()) {
      PluginKind kind{};
      kind_from_name(disc.plugin_kind, kind);
      names = ctx_.registry.names(kind);
    } else {
      for (const auto& [name, _] : disc.variants) names.push_back(name);
    }
    const std::string key_path = dotted(path, disc.key);
    if (!sel) {
      if (disc.default_variant) {
        variant = *disc.default_variant;
      } else {
        ctx_.diag.error(pos_of(in.source(), ctx_.file), "missing required key '" + key_path + "' (" + disc.doc +
                                                            "; one of: " + join(names, ", ") + ")");
        return false;
      }
    } else if (!sel->is_string()) {
      ctx_.diag.error(pos_of(sel->source(), ctx_.file),
                      "key '" + key_path + "': expected a string naming the " + disc.doc + ", got " + describe(*sel));
      return false;
    } else {
      variant = *sel->value<std::string>();
    }
    out.insert_or_assign(disc.key, variant);

    if (!disc.plugin_kind.empty()) {
      PluginKind kind{};
      kind_from_name(disc.plugin_kind, kind);
      if (const RegisteredPlugin* plugin = ctx_.registry.find(kind, variant)) {
        effective.merge(plugin->descriptor.schema);
        return true;
      }
    } else if (auto it = disc.variants.find(variant); it != disc.variants.end()) {
      effective.merge(it->second);
      return true;
    }
    std::string msg = "key '" + key_path + "': unknown " + (disc.plugin_kind.empty() ? disc.key : disc.plugin_kind) +
                      " '" + variant + "'";
    const std::string near = closest_match(variant, names);
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    msg += names.empty() ? std::string("; none are registered") : "; registered: " + join(names, ", ");
    ctx_.diag.error(sel ? pos_of(sel->source(), ctx_.file) : pos_of(in.source(), ctx_.file), msg);
    return false;
  }

  void report_unknown(const toml::key& key, const std::string& k, const std::string& path, const Schema& effective,
                      const Schema& schema, const std::string& variant_desc) {
    std::vector<std::string> candidates;
    for (const auto& p : effective.params()) candidates.push_back(p.name);
    if (schema.discriminator()) candidates.push_back(schema.discriminator()->key);
    std::string msg = "unknown key '" + dotted(path, k) + "'";
    const std::string near = closest_match(k, candidates);
    if (!near.empty()) {
      msg += " (did you mean '" + near + "'?)";
    } else if (!variant_desc.empty()) {
      msg += " (not a key of " + variant_desc + "; see `pdsim plugins` for the keys)";
    }
    ctx_.diag.error(pos_of(key.source(), ctx_.file), msg);
  }

  void bad(const toml::node& node, const std::string& key_path, const std::string& why) {
    ctx_.diag.error(pos_of(node.source(), ctx_.file), "key '" + key_path + "': " + why);
  }

  void type_error(const toml::node& node, const ParamSpec& spec, const std::string& key_path) {
    bad(node, key_path, std::string("expected ") + expected_text(spec.type) + ", got " + describe(node));
  }

  void check_value(const toml::node& node, const ParamSpec& spec, const std::string& key_path, toml::table& out,
                   const std::string& key) {
    switch (spec.type) {
      case ParamType::Real: {
        if (!is_number(node)) return type_error(node, spec, key_path);
        const double v = *node.value<double>();
        if (auto p = range_problem(spec, v); !p.empty()) return bad(node, key_path, p);
        out.insert_or_assign(key, v);
        break;
      }
      case ParamType::Integer: {
        if (!node.is_integer()) return type_error(node, spec, key_path);
        const auto v = *node.value<std::int64_t>();
        if (auto p = range_problem(spec, static_cast<double>(v)); !p.empty()) return bad(node, key_path, p);
        out.insert_or_assign(key, v);
        break;
      }
      case ParamType::Boolean:
        if (!node.is_boolean()) return type_error(node, spec, key_path);
        out.insert_or_assign(key, *node.value<bool>());
        break;
      case ParamType::String: {
        if (!node.is_string()) return type_error(node, spec, key_path);
        const std::string v = *node.value<std::string>();
        if (!check_choice(node, spec, key_path, v)) return;
        out.insert_or_assign(key, v);
        break;
      }
      case ParamType::Vec2:
      case ParamType::RealList: {
        const auto* arr = node.as_array();
        if (!arr) return type_error(node, spec, key_path);
        const std::size_t want = spec.type == ParamType::Vec2 ? 2 : spec.length.value_or(0);
        if (want && arr->size() != want) {
          return bad(node, key_path,
                     "expected " + std::to_string(want) + " numbers, got " + std::to_string(arr->size()));
        }
        toml::array values;
        for (const auto& e : *arr) {
          if (!is_number(e)) return bad(e, key_path, "expected a number in the array, got " + describe(e));
          const double v = *e.value<double>();
          if (auto p = range_problem(spec, v); !p.empty()) return bad(e, key_path, p);
          values.push_back(v);
        }
        out.insert_or_assign(key, std::move(values));
        break;
      }
      case ParamType::StringList: {
        const auto* arr = node.as_array();
        if (!arr) return type_error(node, spec, key_path);
        toml::array values;
        for (const auto& e : *arr) {
          if (!e.is_string()) return bad(e, key_path, "expected a string in the array, got " + describe(e));
          const std::string v = *e.value<std::string>();
          if (!check_choice(e, spec, key_path, v)) return;
          values.push_back(v);
        }
        out.insert_or_assign(key, std::move(values));
        break;
      }
      case ParamType::Vec2List: {
        const auto* arr = node.as_array();
        if (!arr) return type_error(node, spec, key_path);
        toml::array values;
        for (const auto& e : *arr) {
          const auto* pair = e.as_array();
          if (!pair || pair->size() != 2 || !is_number((*pair)[0]) || !is_number((*pair)[1])) {
            return bad(e, key_path, "expected [x, y], got " + describe(e));
          }
          for (const auto& c : *pair) {
            if (auto p = range_problem(spec, *c.value<double>()); !p.empty()) return bad(c, key_path, p);
          }
          values.push_back(toml::array{*(*pair)[0].value<double>(), *(*pair)[1].value<double>()});
        }
        out.insert_or_assign(key, std::move(values));
        break;
      }
      case ParamType::Table: {
        const auto* t = node.as_table();
        if (!t) return type_error(node, spec, key_path);
        if (!spec.nested) {
          out.insert_or_assign(key, *t);
          break;
        }
        out.insert_or_assign(key, table(*t, *spec.nested, key_path));
        break;
      }
      case ParamType::TableArray: {
        const auto* arr = node.as_array();
        if (!arr || !arr->is_array_of_tables()) {
          if (!(arr && arr->empty())) return type_error(node, spec, key_path);
        }
        if (!spec.nested) {
          out.insert_or_assign(key, *arr);
          break;
        }
        toml::array tables;
        std::set<std::string> names;
        for (std::size_t i = 0; i < arr->size(); ++i) {
          const auto& t = *(*arr)[i].as_table();
          std::string label = std::to_string(i);
          if (const auto* n = t.get("name"); n && n->is_string()) {
            label = *n->value<std::string>();
            if (!names.insert(label).second) {
              bad(*n, key_path, "two entries are named '" + label + "'; names must be unique");
            }
          }
          tables.push_back(table(t, *spec.nested, key_path + "." + label));
        }
        out.insert_or_assign(key, std::move(tables));
        break;
      }
    }
  }

  bool check_choice(const toml::node& node, const ParamSpec& spec, const std::string& key_path, const std::string& v) {
    std::vector<std::string> allowed = spec.choices;
    if (!spec.plugin_kind.empty()) {
      PluginKind kind{};
      kind_from_name(spec.plugin_kind, kind);
      allowed = ctx_.registry.names(kind);
    }
    if (allowed.empty() && spec.plugin_kind.empty()) return true;
    for (const auto& a : allowed) {
      if (a == v) return true;
    }
    const std::string near = closest_match(v, allowed);
    if (!spec.choice_noun.empty()) {
      std::string msg = "'" + v + "' is not a " + spec.choice_noun + " (one of: " + join(allowed, ", ") + ")";
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      bad(node, key_path, msg);
      return false;
    }
    std::string msg = "value \"" + v + "\" is not allowed";
    if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
    msg += allowed.empty() ? std::string("; no ") + spec.plugin_kind + " plugins are registered"
                           : "; allowed: " + join(allowed, ", ");
    bad(node, key_path, msg);
    return false;
  }

  static void insert_default(toml::table& out, const ParamSpec& spec) {
    struct Visitor {
      toml::table& out;
      const std::string& key;
      void operator()(std::monostate) const {}
      void operator()(double v) const { out.insert_or_assign(key, v); }
      void operator()(std::int64_t v) const { out.insert_or_assign(key, v); }
      void operator()(bool v) const { out.insert_or_assign(key, v); }
      void operator()(const std::string& v) const { out.insert_or_assign(key, v); }
      void operator()(const std::vector<double>& v) const {
        toml::array a;
        for (double x : v) a.push_back(x);
        out.insert_or_assign(key, std::move(a));
      }
      void operator()(const std::vector<std::string>& v) const {
        toml::array a;
        for (const auto& x : v) a.push_back(x);
        out.insert_or_assign(key, std::move(a));
      }
    };
    std::visit(Visitor{out, spec.name}, spec.default_value);
  }

  Context ctx_;
};

}  // namespace

toml::table validate_table(const toml::table& input, const Schema& schema, const std::string& path,
                           const std::string& file, const Registry& registry, Diagnostics& diag) {
  Validator v(Context{file, registry, diag});
  return v.table(input, schema, path);
}

}  // namespace pdsim
