// Study files (docs/studies.md): parsing and strict validation.  The keys
// of the study itself are checked by the scene validator against
// study_file_schema(); the tables of scene keys ([set], [sweep], [[zip]],
// [[case]]) are read here; the checks across tables are study_checks.cpp's
// and the expansion into runs study_expand.cpp's.
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "pdsim/core/errors.hpp"
#include "pdsim/params/params.hpp"
#include "pdsim/params/toml_params.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/scene/input_file.hpp"
#include "pdsim/scene/overrides.hpp"
#include "pdsim/scene/toml_text.hpp"
#include "pdsim/scene/validate.hpp"
#include "pdsim/study/study.hpp"
#include "pdsim/study/study_schema.hpp"
#include "pdsim/util/file_name.hpp"
#include "pdsim/util/format.hpp"
#include "study_checks.hpp"
#include "study_expand.hpp"

namespace pdsim {

namespace fs = std::filesystem;

const char* study_mode_name(StudyMode mode) {
  return mode == StudyMode::Compare ? "compare" : "run";
}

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
  static const std::vector<std::string> names = {"case",
                                                 "name",
                                                 "group",
                                                 "status",
                                                 "wall_seconds",
                                                 "wall_seconds_min",
                                                 "wall_seconds_max",
                                                 "repeats",
                                                 "points",
                                                 "bonds",
                                                 "iterations",
                                                 "converged",
                                                 "residual",
                                                 "steps",
                                                 "time",
                                                 "field_rel_l2",
                                                 "max_abs_error",
                                                 "discretisation_rel_l2",
                                                 "reference_wall_seconds",
                                                 "dofs",
                                                 "max_damage",
                                                 "crack.initiation_time",
                                                 "crack.average_speed",
                                                 "crack.length",
                                                 "crack.intergranular_fraction",
                                                 "crack.speed_before_link_up",
                                                 "crack.link_up_time",
                                                 "crack.separate_pieces",
                                                 "crack.path_deviation",
                                                 "crack.boundary_misorientation_zone",
                                                 "crack.boundary_misorientation_cracked"};
  return names;
}

bool is_compare_metric(const std::string& column) {
  return column == "field_rel_l2" || column == "max_abs_error" || column == "discretisation_rel_l2" ||
         column == "reference_wall_seconds" || column == "dofs" || column.rfind("probe.", 0) == 0;
}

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

// Why `name` cannot be a file or folder name ("" if it can).
std::string file_name_refusal(const std::string& name) {
  const std::string why = file_name_problem(name);
  if (why.empty()) return "";
  std::string msg = "\"";
  msg.append(name.substr(0, 40)).append(name.size() > 40 ? "...\" " : "\" ");
  return msg.append(why).append("; it must be ").append(file_name_rule());
}

// A scene key and its value as written in a table of the study.
struct Leaf {
  std::string key;
  const toml::node* node = nullptr;
  SourcePos where;
};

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

  const toml::node* typed(const toml::table& t, const std::string& path, const std::string& key,
                          bool ok(const toml::node&), const char* expected) {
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
    const auto* n = typed(
        t, path, "repeat", [](const toml::node& x) { return x.is_integer(); }, "an integer");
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
    const auto* n = typed(
        t, path, "unset", [](const toml::node& x) { return x.is_array(); }, "an array of keys");
    if (!n) return out;
    for (const auto& e : *n->as_array()) {
      if (!e.is_string()) {
        error(where(e),
              "key '" + dotted(path, "unset") + "': expected dotted scene keys (strings), not " + describe(e));
        continue;
      }
      const std::string key = e.as_string()->get();
      if (!scene_key(key, where(e), path + ".unset")) continue;
      out.push_back(StudySetting{key, "", where(e), true});
    }
    return out;
  }

  bool string(const toml::table& t, const std::string& path, const std::string& key, std::string& out) {
    const auto* n = typed(
        t, path, key, [](const toml::node& x) { return x.is_string(); }, "a string");
    if (!n) return false;
    out = n->as_string()->get();
    return true;
  }

  // A string that becomes a file or folder name (cases/<n>_<name>/,
  // plots/<name>.png): refused unless it is one plain path segment.
  bool file_name(const toml::table& t, const std::string& path, const std::string& key, std::string& out) {
    if (!string(t, path, key, out)) return false;
    const std::string why = file_name_refusal(out);
    if (why.empty()) return true;
    error(where(*t.get(key)), "key '" + dotted(path, key) + "': " + why);
    return false;
  }

  const toml::table* table(const toml::table& t, const std::string& path, const std::string& key) {
    const toml::node* n = typed(
        t, path, key, [](const toml::node& x) { return x.is_table(); }, "a table");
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
        msg.append(dotted(path, key))
            .append("': '")
            .append(key)
            .append("' is not a dotted scene key (letters, digits, '_' and '-' between dots)");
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
      msg.append(path)
          .append("': expected an array of tables ([[")
          .append(path)
          .append("]]), not ")
          .append(describe(n));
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
        msg.append(std::to_string(a->size()))
            .append(" and '")
            .append(first->key)
            .append("' has ")
            .append(std::to_string(n));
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
    return axes_of(table(t, path, "sweep"), t.get("zip"), path);
  }

  // The axes of a `sweep` table and a `zip` array (either may be null).
  std::vector<StudyAxis> axes_of(const toml::table* sweep_table, const toml::node* zip_node, const std::string& path) {
    std::vector<StudyAxis> out;
    if (sweep_table) out = sweep(*sweep_table, dotted(path, "sweep"));
    if (zip_node) {
      for (auto& a : zip(*zip_node, dotted(path, "zip"))) out.push_back(std::move(a));
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const StudyAxis& a, const StudyAxis& b) { return before(a.where, b.where); });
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

// The study as the validator resolved it (defaults filled in) beside the
// file as parsed, which alone keeps the source positions.
struct StudyTables {
  const toml::table& parsed;
  toml::table resolved;
  const std::string& file;
  // A section the validator accepted as a table (Params over both), or an
  // invalid Params.
  Params section(const std::string& key) const {
    const toml::table* r = resolved.get_as<toml::table>(key);
    const toml::table* p = parsed.get_as<toml::table>(key);
    return r && p ? params_from_toml(r, p, key, file) : Params();
  }
  // An array of tables the validator accepted: the parsed entries.
  const toml::array* entries(const std::string& key) const {
    return resolved.contains(key) ? parsed.get_as<toml::array>(key) : nullptr;
  }
};

// Records "key 'path.key': why" when the key's value cannot be a file name.
bool check_file_name(const Params& p, const std::string& key, Diagnostics& diag) {
  const std::string why = file_name_refusal(p.string(key));
  if (!why.empty()) p.error(diag, key, why);
  return why.empty();
}

// [study]: the base scene (relative to the study file), mode, names.
void read_study_section(const StudyTables& tables, Study& st, Diagnostics& diag) {
  const std::string stem = fs::path(st.file).stem().string();
  st.name = stem.empty() ? std::string("study") : stem;
  st.directory = "out/" + st.name;  // from the working directory, as a scene's output.directory
  const Params s = tables.section("study");
  if (!s.valid()) {
    if (!tables.parsed.contains("study")) {
      diag.error(SourcePos{st.file, 1, 1},
                 "no [study] table: a study needs at least [study] scene = \"BASE_SCENE.toml\"");
    }
    return;
  }
  // A value the validator refused is absent: its default does not stand in.
  if (s.has("repeat")) st.repeat = static_cast<int>(s.integer("repeat"));
  st.mode = s.has("mode") && s.string("mode") == "compare" ? StudyMode::Compare : StudyMode::Run;
  const std::pair<const char*, std::string*> strings[] = {
      {"color_by", &st.color_by}, {"name", &st.name}, {"description", &st.description}, {"directory", &st.directory}};
  for (const auto& [key, out] : strings) {
    if (s.has(key)) *out = s.string(key);
  }
  if (!s.has("scene")) {
    if (!tables.parsed.get_as<toml::table>("study")->contains("scene")) {
      diag.error(s.where(), "key 'study.scene' is required: the base scene, a path relative to the study file");
    }
    return;
  }
  st.scene_written = s.string("scene");
  fs::path scene = st.scene_written;
  if (scene.is_relative()) scene = fs::path(st.file).parent_path() / scene;
  st.scene = scene.lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(scene, ec)) {
    s.error(diag, "scene", "no scene file " + st.scene + " (the path is relative to the study file)");
  }
}

// [[case]]: each entry's name, repeat, unset keys, scene keys and axes.
void read_cases(Parser& p, const toml::array& entries, Study& st) {
  std::map<std::string, SourcePos> names;
  for (const auto& e : entries) {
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
    for (const auto& l : p.leaves(t, "case", {"name", "sweep", "zip", "unset", "repeat"})) {
      spec.settings.push_back(p.setting(l.key, *l.node));
    }
    spec.axes = p.axes(t, "case");
    st.case_specs.push_back(std::move(spec));
  }
}

// [[plot]]: each entry checked against study_plot_schema().
void read_plots(const toml::array& entries, const std::string& file, Study& st, Diagnostics& diag) {
  const Registry no_plugins;
  for (const auto& e : entries) {
    const toml::table& parsed = *e.as_table();
    const toml::table resolved = validate_table(parsed, study_plot_schema(), "plot", file, no_plugins, diag);
    const Params t = params_from_toml(&resolved, &parsed, "plot", file);
    StudyPlot plot;
    plot.where = t.where();
    if (t.has("name") && check_file_name(t, "name", diag)) plot.name = t.string("name");
    const std::pair<const char*, std::string*> strings[] = {
        {"x", &plot.x}, {"y", &plot.y}, {"series", &plot.series}, {"title", &plot.title}};
    for (const auto& [key, out] : strings) {
      if (t.has(key)) *out = t.string(key);
    }
    plot.log_x = t.has("log_x") && t.boolean("log_x");
    plot.log_y = t.has("log_y") && t.boolean("log_y");
    st.plots.push_back(std::move(plot));
  }
}

// [sheet]: the keys that lay out the contact sheet, and its picture.
void read_sheet(const Params& s, Study& st, Diagnostics& diag) {
  st.sheet.requested = true;
  st.sheet.where = s.where();
  if (s.has("rows")) st.sheet.rows = s.string("rows");
  if (s.has("columns")) st.sheet.columns = s.string("columns");
  if (s.has("image") && check_file_name(s, "image", diag)) st.sheet.image = s.string("image");
  if (st.sheet.rows.empty() != st.sheet.columns.empty()) {
    diag.error(st.sheet.where, "[sheet]: give both 'rows' and 'columns' (two keys the study varies), or neither");
  }
}

// Command-line --set: fixed for every case, after [set].
void add_command_line_sets(const std::vector<std::string>& overrides, Study& st, Diagnostics& diag) {
  for (const auto& text_override : overrides) {
    Override o;
    if (!parse_override(text_override, o, diag)) continue;
    SourcePos w;
    w.file = o.unset ? text_override : "--set '" + text_override + "'";
    st.fixed.push_back(StudySetting{o.key, o.value, w, o.unset});
  }
}

}  // namespace

Study load_study(const std::string& path, const std::vector<std::string>& overrides) {
  return load_study_text(read_input_file(path, "study file"), path, overrides);
}

Study load_study_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  const toml::table root = parse_toml_text(text, name);
  Diagnostics diag;
  const Registry no_plugins;
  const StudyTables tables{root, validate_table(root, study_file_schema(), "", name, no_plugins, diag), name};
  Parser p(name, diag);
  Study st;
  st.file = name;
  st.text = text;

  read_study_section(tables, st, diag);
  if (tables.resolved.contains("set")) {
    for (const auto& l : p.leaves(*root.get_as<toml::table>("set"), "set"))
      st.fixed.push_back(p.setting(l.key, *l.node));
  }
  st.axes = p.axes_of(tables.resolved.contains("sweep") ? root.get_as<toml::table>("sweep") : nullptr,
                      tables.resolved.contains("zip") ? root.get("zip") : nullptr, "");
  if (const toml::array* cases = tables.entries("case")) read_cases(p, *cases, st);
  if (const toml::array* plots = tables.entries("plot")) read_plots(*plots, name, st, diag);
  if (const Params sheet = tables.section("sheet"); sheet.valid()) read_sheet(sheet, st, diag);
  add_command_line_sets(overrides, st, diag);

  check_key_sources(st, diag);
  st.keys = varied_keys(st);
  check_color_by(tables.section("study"), st, diag);
  check_plots(st, diag);
  check_sheet_keys(st, diag);
  diag.throw_if_errors();

  expand_study(st);
  check_sheet_cells(st, diag);
  diag.throw_if_errors();
  return st;
}

}  // namespace pdsim
