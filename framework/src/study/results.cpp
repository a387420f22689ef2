#include "pdsim/study/results.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "pdsim/util/format.hpp"

namespace pdsim {

namespace fs = std::filesystem;

namespace {

using json = nlohmann::json;

std::optional<json> read_json(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str());
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

// A JSON scalar as a cell ("" for null, arrays and objects).
std::string text_of(const json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number_unsigned()) return std::to_string(v.get<unsigned long long>());
  if (v.is_number_float()) return format_real(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return "";
}

void take(std::map<std::string, std::string>& m, const std::string& column, const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) return;
  const std::string t = text_of(j.at(key));
  if (!t.empty()) m[column] = t;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') {
      out.append("\\|");
    } else if (c == '\n' || c == '\r') {
      out.push_back(' ');
    } else {
      out.push_back(c);
    }
  }
  return out;
}

std::optional<double> parse_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0') return std::nullopt;
  return v;
}

}  // namespace

std::string value_cell(const std::string& literal) {
  if (literal.size() >= 2 && literal.front() == '"' && literal.back() == '"') {
    // Undo the escapes of a basic string (toml_literal writes \" \\ \n \t \r).
    std::string out;
    for (std::size_t i = 1; i + 1 < literal.size(); ++i) {
      char c = literal[i];
      if (c == '\\' && i + 2 < literal.size()) {
        const char n = literal[++i];
        c = n == 'n' ? '\n' : n == 't' ? '\t' : n == 'r' ? '\r' : n;
      }
      out.push_back(c);
    }
    return out;
  }
  return literal;
}

std::string summary_status(const fs::path& dir) {
  const auto j = read_json(dir / "summary.json");
  if (!j || !j->is_object() || !j->contains("status") || !j->at("status").is_string()) return "";
  return j->at("status").get<std::string>();
}

bool read_case_outputs(const fs::path& dir, CaseResult& r) {
  r.metrics.clear();
  r.probes.clear();
  const auto s = read_json(dir / "summary.json");
  if (!s || !s->is_object()) return false;
  auto& m = r.metrics;
  take(m, "wall_seconds", *s, "wall_seconds");
  take(m, "points", *s, "points");
  take(m, "bonds", *s, "bonds");
  take(m, "iterations", *s, "iterations");
  take(m, "converged", *s, "converged");
  take(m, "residual", *s, "residual");
  take(m, "steps", *s, "steps");
  take(m, "time", *s, "time");
  if (s->contains("crack") && s->at("crack").is_object()) {
    const json& c = s->at("crack");
    take(m, "max_damage", *s, "max_damage");
    take(m, "crack.initiation_time", c, "initiation_time");
    take(m, "crack.average_speed", c, "average_speed");
    take(m, "crack.speed_before_link_up", c, "speed_before_link_up");
    take(m, "crack.length", c, "length");
    take(m, "crack.intergranular_fraction", c, "intergranular_fraction");
    take(m, "crack.link_up_time", c, "link_up_time");
    take(m, "crack.separate_pieces", c, "separate_pieces");
    take(m, "crack.path_deviation", c, "path_deviation");
    take(m, "crack.boundary_misorientation_zone", c, "boundary_misorientation_zone");
    take(m, "crack.boundary_misorientation_cracked", c, "boundary_misorientation_cracked");
  }
  if (const auto c = read_json(dir / "compare.json"); c && c->is_object()) {
    take(m, "field_rel_l2", *c, "field_rel_l2");
    take(m, "max_abs_error", *c, "max_abs_error");
    if (c->contains("discretisation_error") && c->at("discretisation_error").is_object()) {
      take(m, "discretisation_rel_l2", c->at("discretisation_error"), "rel_l2");
    }
    take(m, "reference_wall_seconds", *c, "reference_wall_seconds");
    take(m, "dofs", *c, "dofs");
    if (c->contains("probes") && c->at("probes").is_object()) {
      for (const auto& [name, e] : c->at("probes").items()) {
        r.probes.push_back(name);
        take(m, "probe." + name + ".ux_rel_l2", e, "ux_rel_l2");
        take(m, "probe." + name + ".uy_rel_l2", e, "uy_rel_l2");
      }
    }
  }
  return true;
}

int ResultTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::string ResultTable::cell(std::size_t row, const std::string& name) const {
  const int c = column(name);
  if (c < 0 || row >= rows.size()) return "";
  return rows[row][static_cast<std::size_t>(c)];
}

std::optional<double> ResultTable::number(std::size_t row, const std::string& name) const {
  return parse_number(cell(row, name));
}

ResultTable results_table(const Study& study, const std::vector<CaseResult>& results,
                          const std::map<std::string, std::string>& base_values) {
  auto any = [&](const std::string& column) {
    return std::any_of(results.begin(), results.end(),
                       [&](const CaseResult& r) { return r.metrics.count(column) > 0; });
  };
  ResultTable t;
  t.columns = {"case", "name"};
  if (!study.case_specs.empty()) t.columns.emplace_back("group");
  t.key_begin = t.columns.size();
  for (const auto& k : study.keys) t.columns.push_back(k);
  t.key_end = t.columns.size();
  t.columns.emplace_back("status");
  t.columns.emplace_back("wall_seconds");
  if (any("repeats")) {
    for (const char* c : {"wall_seconds_min", "wall_seconds_max", "repeats"}) t.columns.emplace_back(c);
  }
  t.columns.emplace_back("points");
  t.columns.emplace_back("bonds");
  if (any("iterations")) {
    for (const char* c : {"iterations", "converged", "residual"}) t.columns.emplace_back(c);
  }
  if (any("steps")) {
    t.columns.emplace_back("steps");
    t.columns.emplace_back("time");  // the simulated time: equal across cases with solver.end_time
  }
  if (study.mode == StudyMode::Compare) {
    t.columns.emplace_back("field_rel_l2");
    t.columns.emplace_back("max_abs_error");
    if (any("discretisation_rel_l2")) t.columns.emplace_back("discretisation_rel_l2");
    std::vector<std::string> probes;
    for (const auto& r : results) {
      for (const auto& p : r.probes) {
        if (std::find(probes.begin(), probes.end(), p) == probes.end()) probes.push_back(p);
      }
    }
    for (const auto& p : probes) {
      t.columns.push_back("probe." + p + ".ux_rel_l2");
      t.columns.push_back("probe." + p + ".uy_rel_l2");
    }
    t.columns.emplace_back("reference_wall_seconds");
    t.columns.emplace_back("dofs");
  }
  if (any("crack.length")) {
    for (const char* c :
         {"max_damage", "crack.initiation_time", "crack.average_speed", "crack.length", "crack.intergranular_fraction",
          "crack.speed_before_link_up", "crack.link_up_time", "crack.separate_pieces", "crack.path_deviation",
          "crack.boundary_misorientation_zone", "crack.boundary_misorientation_cracked"}) {
      t.columns.emplace_back(c);
    }
  }
  t.columns.emplace_back("folder");
  t.columns.emplace_back("message");

  for (const auto& r : results) {
    std::vector<std::string> row;
    row.reserve(t.columns.size());
    const StudyCase* c = r.index >= 1 && static_cast<std::size_t>(r.index) <= study.cases.size()
                             ? &study.cases[static_cast<std::size_t>(r.index) - 1]
                             : nullptr;
    for (std::size_t i = 0; i < t.columns.size(); ++i) {
      const std::string& col = t.columns[i];
      if (i >= t.key_begin && i < t.key_end) {
        std::string v = c ? c->value_of(col) : "";
        if (v.empty()) {
          const auto b = base_values.find(col);
          v = b == base_values.end() ? "" : b->second;
        }
        row.push_back(value_cell(v));
      } else if (col == "case") {
        row.push_back(std::to_string(r.index));
      } else if (col == "name") {
        row.push_back(r.name);
      } else if (col == "group") {
        row.push_back(c ? c->group : std::string());
      } else if (col == "status") {
        row.push_back(r.status);
      } else if (col == "folder") {
        row.push_back(r.folder);
      } else if (col == "message") {
        row.push_back(r.message);
      } else {
        const auto m = r.metrics.find(col);
        row.push_back(m == r.metrics.end() ? "" : m->second);
      }
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string results_csv(const ResultTable& t) {
  std::string out;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (i) out.push_back(',');
    out.append(csv_cell(t.columns[i]));
  }
  out.push_back('\n');
  for (const auto& row : t.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out.push_back(',');
      out.append(csv_cell(row[i]));
    }
    out.push_back('\n');
  }
  return out;
}

std::string results_markdown(const ResultTable& t) {
  std::vector<std::size_t> shown;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i] != "folder" && t.columns[i] != "message") shown.push_back(i);
  }
  const int folder = t.column("folder");
  std::string out = "|";
  for (auto i : shown) out.append(" ").append(md_cell(t.columns[i])).append(" |");
  out.append("\n|");
  for (auto i : shown) {
    const bool key = i >= t.key_begin && i < t.key_end;
    const std::string& c = t.columns[i];
    out.append(key || c == "name" || c == "group" || c == "status" ? " --- |" : " ---: |");
  }
  out.push_back('\n');
  for (const auto& row : t.rows) {
    out.push_back('|');
    for (auto i : shown) {
      const std::string& v = row[i];
      std::string shown_text;
      const bool key = i >= t.key_begin && i < t.key_end;
      if (t.columns[i] == "name" && folder >= 0 && !row[static_cast<std::size_t>(folder)].empty()) {
        shown_text = "[";
        shown_text.append(md_cell(v)).append("](").append(row[static_cast<std::size_t>(folder)]).append("/)");
      } else if (!key && t.columns[i] != "case" && parse_number(v) && v.find_first_of(".eE") != std::string::npos) {
        shown_text = format_sig(*parse_number(v), 4);
      } else {
        shown_text = md_cell(v);
      }
      out.append(" ").append(shown_text).append(" |");
    }
    out.push_back('\n');
  }
  return out;
}

}  // namespace pdsim
