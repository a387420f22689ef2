// Study files (docs/studies.md): parsing, strict validation and expansion
// into runs.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "pdsim/core/errors.hpp"
#include "pdsim/scene/input_file.hpp"
#include "pdsim/scene/overrides.hpp"
#include "pdsim/scene/toml_text.hpp"
#include "pdsim/study/study.hpp"
#include "pdsim/util/file_name.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace fs = std::filesystem;

const char* study_mode_name(StudyMode mode) { return mode == StudyMode::Compare ? "compare" : "run"; }

std::string StudySetting::override_text() const {
  if (unset) return unset_override(key);
  std::string s = key;
  s.push_back('=');
  s.append(value);
  return s;
}

std::vector<std::string> StudyCase::overrides() const {
  std::vector<std::string> out;
  out.reserve(settings.size());
  for (const auto& s : settings) out.push_back(s.override_text());
  return out;
}

std::string StudyCase::value_of(const std::string& key) const {
  for (const auto& [k, v] : values) {
    if (k == key) return v;
  }
  return "";
}

const std::vector<std::string>& study_metric_names() {
  static const std::vector<std::string> names = {
      "case", "name", "group", "status", "wall_seconds", "wall_seconds_min", "wall_seconds_max", "repeats",
      "points", "bonds", "iterations", "converged", "residual", "steps", "time", "field_rel_l2", "max_abs_error",
      "discretisation_rel_l2", "reference_wall_seconds", "dofs", "max_damage", "crack.initiation_time",
      "crack.average_speed", "crack.length", "crack.intergranular_fraction", "crack.link_up_time",
      "crack.separate_pieces", "crack.path_deviation", "crack.boundary_misorientation_zone",
      "crack.boundary_misorientation_cracked"};
  return names;
}

bool is_compare_metric(const std::string& column) {
  return column == "field_rel_l2" || column == "max_abs_error" || column == "discretisation_rel_l2" ||
         column == "reference_wall_seconds" ||
         column == "dofs" || column.rfind("probe.", 0) == 0;
}

namespace {

}  // namespace

std::string toml_literal(const toml::node& n) {
  if (const auto* s = n.as_string()) return quote_toml_string(s->get());
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) return format_real(f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (i) out.append(", ");
      out.append(toml_literal(*a->get(i)));
    }
    out.push_back(']');
    return out;
  }
  if (const auto* t = n.as_table()) {
    std::string out = "{";
    bool first = true;
    for (const auto& [k, v] : *t) {
      out.append(first ? " " : ", ");
      first = false;
      const std::string key(k.str());
      out.append(is_bare_key(key) ? key : quote_toml_string(key)).append(" = ").append(toml_literal(v));
    }
    out.append(first ? "}" : " }");
    return out;
  }
  std::ostringstream os;  // dates and times
  n.visit([&](auto&& v) {
    if constexpr (toml::is_date<decltype(v)> || toml::is_time<decltype(v)> || toml::is_date_time<decltype(v)>) os << v;
  });
  return os.str();
}

namespace {

SourcePos pos_of(const toml::source_region& src, const std::string& file) {
  SourcePos p;
  p.file = file;
  p.line = static_cast<int>(src.begin.line);
  p.column = static_cast<int>(src.begin.column);
  return p;
}

bool before(const SourcePos& a, const SourcePos& b) {
  return a.line != b.line ? a.line < b.line : a.column < b.column;
}

std::string dotted(const std::string& path, const std::string& key) {
  if (path.empty()) return key;
  std::string s = path;
  s.push_back('.');
  s.append(key);
  return s;
}

std::string describe(const toml::node& n) {
  if (n.is_string()) return "a string";
  if (n.is_integer()) return "an integer";
  if (n.is_floating_point()) return "a real number";
  if (n.is_boolean()) return "a boolean";
  if (n.is_array()) return "an array";
  if (n.is_table()) return "a table";
  return "a date or time";
}

// A scene key and its value as written in a table of the study.
struct Leaf {
  std::string key;
  const toml::node* node = nullptr;
  SourcePos where;
};

// The last segment of a dotted key, for case names.
std::string leaf_word(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// A value as a word: strings without their quotes.
std::string value_word(const std::string& literal) {
  if (literal.size() >= 2 && literal.front() == '"' && literal.back() == '"') return literal.substr(1, literal.size() - 2);
  return literal;
}

// Letters, digits and . _ - + = survive in folder names; runs of anything
// else become one '-'.
std::string file_word(const std::string& s, std::size_t max_length = 64) {
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '.' || c == '_' || c == '-' || c == '+' || c == '=') {
      out.push_back(static_cast<char>(c));
    } else if (!out.empty() && out.back() != '-') {
      out.push_back('-');
    }
  }
  while (!out.empty() && (out.back() == '-' || out.back() == '.')) out.pop_back();
  while (!out.empty() && (out.front() == '-' || out.front() == '.')) out.erase(out.begin());
  if (out.size() > max_length) out.resize(max_length);
  while (!out.empty() && (out.back() == '-' || out.back() == '.')) out.pop_back();
  return out;
}

class Parser {
 public:
  Parser(std::string file, Diagnostics& diag) : file_(std::move(file)), diag_(diag) {}

  SourcePos where(const toml::node& n) const { return pos_of(n.source(), file_); }
  SourcePos where(const toml::key& k) const { return pos_of(k.source(), file_); }

  void error(const SourcePos& p, const std::string& message) { diag_.error(p, message); }

  // Unknown keys of a table with a fixed set of keys.
  void check_keys(const toml::table& t, const std::string& path, const std::vector<std::string>& allowed) {
    for (const auto& [k, v] : t) {
      const std::string key(k.str());
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string msg = "unknown key '";
      msg.append(dotted(path, key)).append("'");
      const std::string near = closest_match(key, allowed);
      if (!near.empty()) {
        msg.append(" (did you mean '").append(near).append("'?)");
      } else {
        msg.append(" (allowed in [").append(path).append("]: ").append(join(allowed, ", ")).append(")");
      }
      error(where(k), msg);
    }
  }

  const toml::node* typed(const toml::table& t, const std::string& path, const std::string& key, bool ok(const toml::node&),
                          const char* expected) {
    const toml::node* n = t.get(key);
    if (!n) return nullptr;
    if (!ok(*n)) {
      std::string msg = "key '";
      msg.append(dotted(path, key)).append("': expected ").append(expected).append(", not ").append(describe(*n));
      error(where(*n), msg);
      return nullptr;
    }
    return n;
  }

  // `repeat = N`: runs per case, 1 to 100.
  void repeat(const toml::table& t, const std::string& path, int& out) {
    const auto* n = typed(t, path, "repeat", [](const toml::node& x) { return x.is_integer(); }, "an integer");
    if (!n) return;
    const auto v = n->as_integer()->get();
    if (v < 1 || v > 100) {
      error(where(*n), "key '" + dotted(path, "repeat") + "': " + std::to_string(v) + " is out of range [1, 100]");
      return;
    }
    out = static_cast<int>(v);
  }

  // `unset = ["material.C11", ...]`: scene keys a case removes.
  std::vector<StudySetting> unsets(const toml::table& t, const std::string& path) {
    std::vector<StudySetting> out;
    const auto* n = typed(t, path, "unset", [](const toml::node& x) { return x.is_array(); }, "an array of keys");
    if (!n) return out;
    for (const auto& e : *n->as_array()) {
      if (!e.is_string()) {
        error(where(e), "key '" + dotted(path, "unset") + "': expected dotted scene keys (strings), not " + describe(e));
        continue;
      }
      const std::string key = e.as_string()->get();
      if (!scene_key(key, where(e), path + ".unset")) continue;
      out.push_back(StudySetting{key, "", where(e), true});
    }
    return out;
  }

  bool string(const toml::table& t, const std::string& path, const std::string& key, std::string& out) {
    const auto* n = typed(t, path, key, [](const toml::node& x) { return x.is_string(); }, "a string");
    if (!n) return false;
    out = n->as_string()->get();
    return true;
  }

  // A string that becomes a file or folder name (cases/<n>_<name>/,
  // plots/<name>.png): refused unless it is one plain path segment.
  bool file_name(const toml::table& t, const std::string& path, const std::string& key, std::string& out) {
    if (!string(t, path, key, out)) return false;
    const std::string why = file_name_problem(out);
    if (why.empty()) return true;
    std::string msg = "key '";
    msg.append(dotted(path, key)).append("': \"").append(out.substr(0, 40)).append(out.size() > 40 ? "...\" " : "\" ");
    msg.append(why).append("; it must be ").append(file_name_rule());
    error(where(*t.get(key)), msg);
    return false;
  }

  void boolean(const toml::table& t, const std::string& path, const std::string& key, bool& out) {
    const auto* n = typed(t, path, key, [](const toml::node& x) { return x.is_boolean(); }, "true or false");
    if (n) out = n->as_boolean()->get();
  }

  const toml::table* table(const toml::table& t, const std::string& path, const std::string& key) {
    const toml::node* n = typed(t, path, key, [](const toml::node& x) { return x.is_table(); }, "a table");
    return n ? n->as_table() : nullptr;
  }

  // A dotted scene key: segments of letters, digits, '_' and '-'.
  bool scene_key(const std::string& key, const SourcePos& p, const std::string& path) {
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = key.find('.', start);
      const std::string seg = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (!is_bare_key(seg)) {
        std::string msg = "key '";
        msg.append(dotted(path, key)).append("': '").append(key).append(
            "' is not a dotted scene key (letters, digits, '_' and '-' between dots)");
        error(p, msg);
        return false;
      }
      if (dot == std::string::npos) return true;
      start = dot + 1;
    }
  }

  // The values of a table of scene keys, nested tables flattened into
  // dotted keys (`lattice.spacing = 1` and `"lattice.spacing" = 1` alike),
  // in file order.  `skip` names keys of the table itself that are not
  // scene keys.
  std::vector<Leaf> leaves(const toml::table& t, const std::string& path, const std::vector<std::string>& skip = {}) {
    std::vector<Leaf> out;
    collect(t, "", path, skip, out);
    std::stable_sort(out.begin(), out.end(), [](const Leaf& a, const Leaf& b) { return before(a.where, b.where); });
    std::map<std::string, SourcePos> seen;
    std::vector<Leaf> unique;
    for (auto& l : out) {
      if (!scene_key(l.key, l.where, path)) continue;
      const auto [it, fresh] = seen.emplace(l.key, l.where);
      if (!fresh) {
        std::string msg = "key '";
        msg.append(dotted(path, l.key)).append("' is given twice (first at ").append(it->second.str()).append(")");
        error(l.where, msg);
        continue;
      }
      unique.push_back(std::move(l));
    }
    return unique;
  }

  StudySetting setting(const std::string& key, const toml::node& value) {
    return StudySetting{key, toml_literal(value), where(value)};
  }

  // [sweep]: every key an array of values; each key is one axis.
  std::vector<StudyAxis> sweep(const toml::table& t, const std::string& path) {
    std::vector<StudyAxis> axes;
    for (const auto& l : leaves(t, path)) {
      const toml::array* a = l.node->as_array();
      if (!a || a->empty()) {
        std::string msg = "key '";
        msg.append(dotted(path, l.key)).append("': expected a non-empty array of the values to sweep, not ");
        msg.append(a ? "an empty array" : describe(*l.node));
        msg.append(" (to set one value for every case, use [set])");
        error(l.where, msg);
        continue;
      }
      StudyAxis axis;
      axis.keys = {l.key};
      axis.where = l.where;
      for (const auto& v : *a) axis.points.push_back({setting(l.key, v)});
      axes.push_back(std::move(axis));
    }
    return axes;
  }

  // [[zip]]: linked keys, either as parallel arrays (key = [v1, v2, ...],
  // all of one length) or as tuples (keys = [...], values = [[...], ...]).
  std::vector<StudyAxis> zip(const toml::node& n, const std::string& path) {
    std::vector<StudyAxis> axes;
    const toml::array* entries = n.as_array();
    if (!entries || !entries->is_array_of_tables()) {
      std::string msg = "key '";
      msg.append(path).append("': expected an array of tables ([[").append(path).append("]]), not ").append(describe(n));
      error(where(n), msg);
      return axes;
    }
    int index = 0;
    for (const auto& e : *entries) {
      ++index;
      const toml::table& t = *e.as_table();
      StudyAxis axis;
      axis.where = where(e);
      std::string label = "[[";
      label.append(path).append("]] entry ").append(std::to_string(index));
      if (t.contains("keys") || t.contains("values")) {
        zip_tuples(t, path, label, axis);
      } else {
        zip_parallel(t, path, label, axis);
      }
      if (!axis.keys.empty() && !axis.points.empty()) axes.push_back(std::move(axis));
    }
    return axes;
  }

  void zip_tuples(const toml::table& t, const std::string& path, const std::string& label, StudyAxis& axis) {
    check_keys(t, path, {"keys", "values"});
    const toml::node* keys = t.get("keys");
    const toml::node* values = t.get("values");
    if (!keys || !values) {
      std::string msg = label;
      msg.append(": the tuple form needs both 'keys' (the linked scene keys) and 'values' (one array per point)");
      error(where(t), msg);
      return;
    }
    const toml::array* ka = keys->as_array();
    if (!ka || ka->empty()) {
      std::string msg = "key '";
      msg.append(path).append(".keys': expected a non-empty array of dotted scene keys");
      error(where(*keys), msg);
      return;
    }
    std::set<std::string> seen;
    for (const auto& k : *ka) {
      if (!k.is_string()) {
        std::string msg = "key '";
        msg.append(path).append(".keys': expected strings (dotted scene keys), not ").append(describe(k));
        error(where(k), msg);
        return;
      }
      const std::string key = k.as_string()->get();
      if (!scene_key(key, where(k), path + ".keys")) return;
      if (!seen.insert(key).second) {
        std::string msg = "key '";
        msg.append(path).append(".keys': '").append(key).append("' is listed twice");
        error(where(k), msg);
        return;
      }
      axis.keys.push_back(key);
    }
    const toml::array* va = values->as_array();
    if (!va || va->empty()) {
      std::string msg = "key '";
      msg.append(path).append(".values': expected a non-empty array of value tuples, one array per point");
      error(where(*values), msg);
      axis.keys.clear();
      return;
    }
    for (const auto& tuple : *va) {
      const toml::array* ta = tuple.as_array();
      if (!ta || ta->size() != axis.keys.size()) {
        std::string msg = "key '";
        msg.append(path).append(".values': expected a tuple of ").append(std::to_string(axis.keys.size()));
        msg.append(" values (one for each of ").append(join(axis.keys, ", ")).append("), not ");
        msg.append(ta ? "an array of " + std::to_string(ta->size()) : describe(tuple));
        error(where(tuple), msg);
        axis.keys.clear();
        return;
      }
      std::vector<StudySetting> point;
      for (std::size_t k = 0; k < axis.keys.size(); ++k) point.push_back(setting(axis.keys[k], *ta->get(k)));
      axis.points.push_back(std::move(point));
    }
  }

  void zip_parallel(const toml::table& t, const std::string& path, const std::string& label, StudyAxis& axis) {
    const auto ls = leaves(t, path);
    if (ls.empty()) {
      std::string msg = label;
      msg.append(": no keys; give linked keys as equal-length arrays, or keys = [...] and values = [[...], ...]");
      error(where(t), msg);
      return;
    }
    std::size_t n = 0;
    const Leaf* first = nullptr;
    for (const auto& l : ls) {
      const toml::array* a = l.node->as_array();
      if (!a || a->empty()) {
        std::string msg = "key '";
        msg.append(dotted(path, l.key)).append("': expected a non-empty array of values, not ");
        msg.append(a ? "an empty array" : describe(*l.node));
        error(l.where, msg);
        axis.keys.clear();
        return;
      }
      if (!first) {
        first = &l;
        n = a->size();
      } else if (a->size() != n) {
        std::string msg = label;
        msg.append(": linked keys need the same number of values, but '").append(l.key).append("' has ");
        msg.append(std::to_string(a->size())).append(" and '").append(first->key).append("' has ").append(std::to_string(n));
        error(l.where, msg);
        axis.keys.clear();
        return;
      }
      axis.keys.push_back(l.key);
    }
    axis.points.resize(n);
    for (const auto& l : ls) {
      const toml::array& a = *l.node->as_array();
      for (std::size_t i = 0; i < n; ++i) axis.points[i].push_back(setting(l.key, *a.get(i)));
    }
  }

  // The axes of a table's `sweep` and `zip` keys, in file order.
  std::vector<StudyAxis> axes(const toml::table& t, const std::string& path) {
    std::vector<StudyAxis> out;
    if (const toml::table* s = table(t, path, "sweep")) out = sweep(*s, dotted(path, "sweep"));
    if (const toml::node* z = t.get("zip")) {
      for (auto& a : zip(*z, dotted(path, "zip"))) out.push_back(std::move(a));
    }
    std::stable_sort(out.begin(), out.end(), [](const StudyAxis& a, const StudyAxis& b) { return before(a.where, b.where); });
    return out;
  }

  const std::string& file() const { return file_; }

 private:
  void collect(const toml::table& t, const std::string& prefix, const std::string& path,
               const std::vector<std::string>& skip, std::vector<Leaf>& out) {
    for (const auto& [k, v] : t) {
      const std::string key(k.str());
      if (prefix.empty() && std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
      const std::string full = dotted(prefix, key);
      if (const auto* sub = v.as_table(); sub && !sub->empty()) {
        collect(*sub, full, path, {}, out);
      } else {
        out.push_back(Leaf{full, &v, where(k)});
      }
    }
  }

  std::string file_;
  Diagnostics& diag_;
};


// The name of a case: its own, or else its keys' values, then the values
// of its swept keys.
std::string case_name(const StudyCaseSpec& spec, const std::vector<const std::vector<StudySetting>*>& combo) {
  std::vector<std::string> parts;
  if (!spec.name.empty()) {
    parts.push_back(spec.name);
  } else {
    for (const auto& s : spec.settings) parts.push_back(leaf_word(s.key) + "=" + value_word(s.value));
  }
  for (const auto* point : combo) {
    for (const auto& s : *point) parts.push_back(leaf_word(s.key) + "=" + value_word(s.value));
  }
  std::string name = file_word(join(parts, "_"));
  return name.empty() ? std::string("base") : name;
}

// The next point of the product (an odometer, the last axis fastest);
// false after the last.
bool next_combination(std::vector<std::size_t>& at, const std::vector<const StudyAxis*>& axes) {
  for (std::size_t i = axes.size(); i-- > 0;) {
    if (++at[i] < axes[i]->points.size()) return true;
    at[i] = 0;
  }
  return false;
}

}  // namespace

Study load_study(const std::string& path, const std::vector<std::string>& overrides) {
  return load_study_text(read_input_file(path, "study file"), path, overrides);
}

Study load_study_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  const toml::table root = parse_toml_text(text, name);
  Diagnostics diag;
  Parser p(name, diag);
  Study st;
  st.file = name;
  st.text = text;
  const std::string stem = fs::path(name).stem().string();

  p.check_keys(root, "", {"study", "set", "sweep", "zip", "case", "plot", "sheet"});

  // [study]
  st.name = stem.empty() ? std::string("study") : stem;
  st.directory = "out/" + st.name;  // from the working directory, as a scene's output.directory
  if (const toml::table* s = p.table(root, "", "study")) {
    p.check_keys(*s, "study", {"name", "description", "scene", "mode", "directory", "color_by", "repeat"});
    p.repeat(*s, "study", st.repeat);
    p.string(*s, "study", "color_by", st.color_by);
    p.string(*s, "study", "name", st.name);
    p.string(*s, "study", "description", st.description);
    p.string(*s, "study", "directory", st.directory);
    std::string mode = "run";
    if (p.string(*s, "study", "mode", mode)) {
      if (mode == "compare") {
        st.mode = StudyMode::Compare;
      } else if (mode != "run") {
        p.error(p.where(*s->get("mode")),
                "key 'study.mode': '" + mode + "' is not a mode (one of: run, compare)");
      }
    }
    if (p.string(*s, "study", "scene", st.scene_written)) {
      fs::path scene = st.scene_written;
      if (scene.is_relative()) scene = fs::path(name).parent_path() / scene;
      st.scene = scene.lexically_normal().string();
      std::error_code ec;
      if (!fs::is_regular_file(scene, ec)) {
        std::string msg = "key 'study.scene': no scene file ";
        msg.append(st.scene).append(" (the path is relative to the study file)");
        p.error(p.where(*s->get("scene")), msg);
      }
    } else if (!s->contains("scene")) {
      p.error(p.where(*s), "key 'study.scene' is required: the base scene, a path relative to the study file");
    }
  } else if (!root.contains("study")) {
    SourcePos top;
    top.file = name;
    top.line = 1;
    top.column = 1;
    p.error(top, "no [study] table: a study needs at least [study] scene = \"BASE_SCENE.toml\"");
  }

  // [set]
  if (const toml::table* s = p.table(root, "", "set")) {
    for (const auto& l : p.leaves(*s, "set")) st.fixed.push_back(p.setting(l.key, *l.node));
  }
  st.axes = p.axes(root, "");

  // [[case]]
  if (const toml::node* c = root.get("case")) {
    const toml::array* entries = c->as_array();
    if (!entries || !entries->is_array_of_tables()) {
      p.error(p.where(*c), "key 'case': expected an array of tables ([[case]]), not " + describe(*c));
    } else {
      std::map<std::string, SourcePos> names;
      for (const auto& e : *entries) {
        const toml::table& t = *e.as_table();
        StudyCaseSpec spec;
        spec.where = p.where(e);
        if (p.file_name(t, "case", "name", spec.name)) {
          const auto [it, fresh] = names.emplace(spec.name, p.where(*t.get("name")));
          if (!fresh) {
            p.error(p.where(*t.get("name")),
                    "key 'case.name': two cases are named '" + spec.name + "' (the other at " + it->second.str() + ")");
          }
        }
        spec.settings = p.unsets(t, "case");
        p.repeat(t, "case", spec.repeat);
        for (const auto& l : p.leaves(t, "case", {"name", "sweep", "zip", "unset", "repeat"})) spec.settings.push_back(p.setting(l.key, *l.node));
        spec.axes = p.axes(t, "case");
        st.case_specs.push_back(std::move(spec));
      }
    }
  }

  // [[plot]]
  if (const toml::node* n = root.get("plot")) {
    const toml::array* entries = n->as_array();
    if (!entries || !entries->is_array_of_tables()) {
      p.error(p.where(*n), "key 'plot': expected an array of tables ([[plot]]), not " + describe(*n));
    } else {
      for (const auto& e : *entries) {
        const toml::table& t = *e.as_table();
        p.check_keys(t, "plot", {"name", "x", "y", "series", "title", "log_x", "log_y"});
        StudyPlot plot;
        plot.where = p.where(e);
        p.file_name(t, "plot", "name", plot.name);
        p.string(t, "plot", "x", plot.x);
        p.string(t, "plot", "y", plot.y);
        p.string(t, "plot", "series", plot.series);
        p.string(t, "plot", "title", plot.title);
        p.boolean(t, "plot", "log_x", plot.log_x);
        p.boolean(t, "plot", "log_y", plot.log_y);
        if (!t.contains("x")) p.error(plot.where, "key 'plot.x' is required: the column on the x axis");
        if (!t.contains("y")) p.error(plot.where, "key 'plot.y' is required: the column on the y axis");
        st.plots.push_back(std::move(plot));
      }
    }
  }

  // [sheet]
  if (const toml::table* s = p.table(root, "", "sheet")) {
    p.check_keys(*s, "sheet", {"rows", "columns", "image"});
    st.sheet.requested = true;
    st.sheet.where = p.where(*s);
    p.string(*s, "sheet", "rows", st.sheet.rows);
    p.string(*s, "sheet", "columns", st.sheet.columns);
    p.file_name(*s, "sheet", "image", st.sheet.image);
    if (st.sheet.rows.empty() != st.sheet.columns.empty()) {
      p.error(st.sheet.where, "[sheet]: give both 'rows' and 'columns' (two keys the study varies), or neither");
    }
  }

  // Command-line --set: fixed for every case, after [set].
  for (const auto& text_override : overrides) {
    Override o;
    if (!parse_override(text_override, o, diag)) continue;
    SourcePos w;
    w.file = o.unset ? text_override : "--set '" + text_override + "'";
    st.fixed.push_back(StudySetting{o.key, o.value, w, o.unset});
  }

  // Which source varies which key: a key is either fixed or varied, and
  // varied by one source per case.
  std::map<std::string, SourcePos> global;  // key -> where [sweep] / [[zip]] gives it
  for (const auto& a : st.axes) {
    for (std::size_t k = 0; k < a.keys.size(); ++k) {
      const SourcePos w = a.points.front()[k].where;
      const auto [it, fresh] = global.emplace(a.keys[k], w);
      if (!fresh) p.error(w, "key '" + a.keys[k] + "' is swept twice (also at " + it->second.str() + ")");
    }
  }
  std::map<std::string, SourcePos> varied = global;
  for (const auto& spec : st.case_specs) {
    std::map<std::string, SourcePos> own;
    auto claim = [&](const std::string& key, const SourcePos& w) {
      if (auto g = global.find(key); g != global.end()) {
        p.error(w, "key '" + key + "' is set by this case but swept for every case (at " + g->second.str() +
                       "); a case may set only keys that [sweep] and [[zip]] leave alone");
        return;
      }
      const auto [it, fresh] = own.emplace(key, w);
      if (!fresh) p.error(w, "key '" + key + "' is given twice in one case (also at " + it->second.str() + ")");
      varied.emplace(key, w);
    };
    for (const auto& s : spec.settings) {
      if (!s.unset) claim(s.key, s.where);
    }
    for (const auto& a : spec.axes) {
      for (std::size_t k = 0; k < a.keys.size(); ++k) claim(a.keys[k], a.points.front()[k].where);
    }
  }
  for (const auto& f : st.fixed) {
    if (f.where.from_override()) {
      if (auto v = varied.find(f.key); v != varied.end()) {
        p.error(f.where, "'" + f.key + "' is varied by the study (at " + v->second.str() +
                             "); --set fixes keys the study leaves alone");
      }
    } else if (auto g = global.find(f.key); g != global.end()) {
      p.error(f.where, "key 'set." + f.key + "' is also swept (at " + g->second.str() +
                           "); a key is either fixed for every case or swept");
    }
  }

  // The key columns: the swept keys in file order, then those the cases set.
  for (const auto& a : st.axes) {
    for (const auto& k : a.keys) {
      if (std::find(st.keys.begin(), st.keys.end(), k) == st.keys.end()) st.keys.push_back(k);
    }
  }
  for (const auto& spec : st.case_specs) {
    auto add = [&](const std::string& k) {
      if (std::find(st.keys.begin(), st.keys.end(), k) == st.keys.end()) st.keys.push_back(k);
    };
    for (const auto& s : spec.settings) {
      if (!s.unset) add(s.key);
    }
    for (const auto& a : spec.axes) {
      for (const auto& k : a.keys) add(k);
    }
  }
  // color_by names a key the study varies; by default the first of them.
  if (!st.color_by.empty()) {
    if (std::find(st.keys.begin(), st.keys.end(), st.color_by) == st.keys.end()) {
      const toml::node* n = root.get("study")->as_table()->get("color_by");
      p.error(p.where(*n), "key 'study.color_by': '" + st.color_by + "' is not a key the study varies (it varies: " +
                               (st.keys.empty() ? std::string("nothing") : join(st.keys, ", ")) + ")");
    }
  } else if (!st.keys.empty()) {
    st.color_by = st.keys.front();
  }
  // Plots and the sheet name columns of the results.
  auto known_column = [&](const std::string& c) {
    if (std::find(st.keys.begin(), st.keys.end(), c) != st.keys.end()) return true;
    const auto& m = study_metric_names();
    if (std::find(m.begin(), m.end(), c) != m.end()) return true;
    const bool probe = c.rfind("probe.", 0) == 0 &&
                       (c.size() > 16 && (c.compare(c.size() - 10, 10, ".ux_rel_l2") == 0 ||
                                          c.compare(c.size() - 10, 10, ".uy_rel_l2") == 0));
    return probe;
  };
  std::vector<std::string> columns = st.keys;
  for (const auto& m : study_metric_names()) columns.push_back(m);
  std::set<std::string> plot_names;
  int plot_index = 0;
  for (auto& plot : st.plots) {
    ++plot_index;
    for (const auto* field : {&plot.x, &plot.y, &plot.series}) {
      const char* which = field == &plot.x ? "x" : field == &plot.y ? "y" : "series";
      if (field->empty()) continue;
      if (!known_column(*field)) {
        std::string msg = "key 'plot.";
        msg.append(which).append("': '").append(*field).append("' is not a column of the results");
        const std::string near = closest_match(*field, columns);
        if (!near.empty()) {
          msg.append(" (did you mean '").append(near).append("'?)");
        } else {
          msg.append(" (the study varies: ").append(st.keys.empty() ? std::string("nothing") : join(st.keys, ", "));
          msg.append("; metrics: wall_seconds, points, bonds, iterations, steps, field_rel_l2, probe.NAME.ux_rel_l2, "
                     "max_damage, crack.length, ...)");
        }
        p.error(plot.where, msg);
      } else if (st.mode == StudyMode::Run && is_compare_metric(*field)) {
        p.error(plot.where, "key 'plot." + std::string(which) + "': '" + *field +
                                "' is known only to a comparison; set [study] mode = \"compare\"");
      }
    }
    if (plot.name.empty()) plot.name = "plot_" + std::to_string(plot_index);
    plot.name = file_word(plot.name);
    if (plot.name.empty()) plot.name = "plot_" + std::to_string(plot_index);
    if (!plot_names.insert(plot.name).second) {
      p.error(plot.where, "key 'plot.name': two plots are named '" + plot.name + "'");
    }
    if (plot.title.empty()) plot.title = plot.y + " against " + plot.x;
  }
  const bool sheet_keys = st.sheet.requested && !st.sheet.rows.empty() && !st.sheet.columns.empty();
  if (sheet_keys) {
    for (const auto* k : {&st.sheet.rows, &st.sheet.columns}) {
      if (std::find(st.keys.begin(), st.keys.end(), *k) == st.keys.end()) {
        std::string msg = "[sheet] ";
        msg.append(k == &st.sheet.rows ? "rows" : "columns").append(": '").append(*k);
        msg.append("' is not a key the study varies (it varies: ");
        msg.append(st.keys.empty() ? std::string("nothing") : join(st.keys, ", ")).append(")");
        p.error(st.sheet.where, msg);
      }
    }
  }
  diag.throw_if_errors();

  // Expansion: every case (or the base alone) times the product of the
  // axes, the last axis fastest.
  std::vector<StudyCaseSpec> specs = st.case_specs;
  if (specs.empty()) specs.emplace_back();
  double total = 0.0;
  for (const auto& spec : specs) {
    double n = 1.0;
    for (const auto& a : st.axes) n *= static_cast<double>(a.points.size());
    for (const auto& a : spec.axes) n *= static_cast<double>(a.points.size());
    total += n;
  }
  if (total > static_cast<double>(kMaxStudyCases)) {
    throw InputError(name + ": the study expands to " + format_sig(total, 6) + " runs, more than " +
                     std::to_string(kMaxStudyCases) + "; split it into smaller studies");
  }
  const std::size_t digits = std::max<std::size_t>(3, std::to_string(static_cast<long>(total)).size());
  for (std::size_t si = 0; si < specs.size(); ++si) {
    const StudyCaseSpec& spec = specs[si];
    std::string group;
    if (!st.case_specs.empty()) group = spec.name.empty() ? "case " + std::to_string(si + 1) : spec.name;
    std::vector<const StudyAxis*> axes;
    for (const auto& a : st.axes) axes.push_back(&a);
    for (const auto& a : spec.axes) axes.push_back(&a);
    std::vector<std::size_t> at(axes.size(), 0);
    do {
      StudyCase c;
      c.index = static_cast<int>(st.cases.size()) + 1;
      std::vector<const std::vector<StudySetting>*> combo;
      for (std::size_t i = 0; i < axes.size(); ++i) combo.push_back(&axes[i]->points[at[i]]);
      c.settings = st.fixed;
      for (const auto& s : spec.settings) {
        c.settings.push_back(s);
        if (!s.unset) c.values.emplace_back(s.key, s.value);
      }
      for (const auto* point : combo) {
        for (const auto& s : *point) {
          c.settings.push_back(s);
          c.values.emplace_back(s.key, s.value);
        }
      }
      c.name = case_name(spec, combo);
      c.group = group;
      c.repeat = spec.repeat > 0 ? spec.repeat : st.repeat;
      std::string number = std::to_string(c.index);
      if (number.size() < digits) number.insert(0, digits - number.size(), '0');
      c.folder = "cases/" + number + "_" + c.name;
      st.cases.push_back(std::move(c));
    } while (next_combination(at, axes));
  }

  // The sheet's cells must tell the cases apart.
  if (sheet_keys) {
    std::map<std::pair<std::string, std::string>, const StudyCase*> cells;
    for (const auto& c : st.cases) {
      const auto cell = std::make_pair(c.value_of(st.sheet.rows), c.value_of(st.sheet.columns));
      const auto [it, fresh] = cells.emplace(cell, &c);
      if (!fresh) {
        p.error(st.sheet.where, "[sheet]: cases " + it->second->folder + " and " + c.folder +
                                    " fall in the same cell (" + st.sheet.rows + " = " + cell.first + ", " +
                                    st.sheet.columns + " = " + cell.second +
                                    "); lay the sheet out by keys that tell every case apart");
        break;
      }
    }
  }
  diag.throw_if_errors();
  return st;
}

}  // namespace pdsim
