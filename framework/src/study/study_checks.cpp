#include "study_checks.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "pdsim/util/format.hpp"
#include "study_expand.hpp"

namespace pdsim {

namespace {

// The varied keys for a message ("nothing" when none).
std::string varied_list(const Study& st) {
  return st.keys.empty() ? std::string("nothing") : join(st.keys, ", ");
}

// A column of the results: a varied key, a metric or a probe's error.
bool known_column(const Study& st, const std::string& c) {
  if (std::find(st.keys.begin(), st.keys.end(), c) != st.keys.end()) return true;
  const auto& m = study_metric_names();
  if (std::find(m.begin(), m.end(), c) != m.end()) return true;
  return c.rfind("probe.", 0) == 0 && (c.size() > 16 && (c.compare(c.size() - 10, 10, ".ux_rel_l2") == 0 ||
                                                         c.compare(c.size() - 10, 10, ".uy_rel_l2") == 0));
}

}  // namespace

// Which source varies which key: a key is either fixed or varied, and
// varied by one source per case.
void check_key_sources(const Study& st, Diagnostics& diag) {
  std::map<std::string, SourcePos> global;  // key -> where [sweep] / [[zip]] gives it
  for (const auto& a : st.axes) {
    for (std::size_t k = 0; k < a.keys.size(); ++k) {
      const SourcePos w = a.points.front()[k].where;
      const auto [it, fresh] = global.emplace(a.keys[k], w);
      if (!fresh) diag.error(w, "key '" + a.keys[k] + "' is swept twice (also at " + it->second.str() + ")");
    }
  }
  std::map<std::string, SourcePos> varied = global;
  for (const auto& spec : st.case_specs) {
    std::map<std::string, SourcePos> own;
    auto claim = [&](const std::string& key, const SourcePos& w) {
      if (auto g = global.find(key); g != global.end()) {
        diag.error(w, "key '" + key + "' is set by this case but swept for every case (at " + g->second.str() +
                          "); a case may set only keys that [sweep] and [[zip]] leave alone");
        return;
      }
      const auto [it, fresh] = own.emplace(key, w);
      if (!fresh) diag.error(w, "key '" + key + "' is given twice in one case (also at " + it->second.str() + ")");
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
        diag.error(f.where, "'" + f.key + "' is varied by the study (at " + v->second.str() +
                                "); --set fixes keys the study leaves alone");
      }
    } else if (auto g = global.find(f.key); g != global.end()) {
      diag.error(f.where, "key 'set." + f.key + "' is also swept (at " + g->second.str() +
                              "); a key is either fixed for every case or swept");
    }
  }
}

// The key columns: the swept keys in file order, then those the cases set.
std::vector<std::string> varied_keys(const Study& st) {
  std::vector<std::string> keys;
  auto add = [&](const std::string& k) {
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  };
  for (const auto& a : st.axes) {
    for (const auto& k : a.keys) add(k);
  }
  for (const auto& spec : st.case_specs) {
    for (const auto& s : spec.settings) {
      if (!s.unset) add(s.key);
    }
    for (const auto& a : spec.axes) {
      for (const auto& k : a.keys) add(k);
    }
  }
  return keys;
}

// color_by names a key the study varies; by default the first of them.
void check_color_by(const Params& study, Study& st, Diagnostics& diag) {
  if (st.color_by.empty()) {
    if (!st.keys.empty()) st.color_by = st.keys.front();
    return;
  }
  if (std::find(st.keys.begin(), st.keys.end(), st.color_by) == st.keys.end()) {
    study.error(diag, "color_by",
                "'" + st.color_by + "' is not a key the study varies (it varies: " + varied_list(st) + ")");
  }
}

// Plots name columns of the results; each gets a unique file name and a title.
void check_plots(Study& st, Diagnostics& diag) {
  std::vector<std::string> columns = st.keys;
  for (const auto& m : study_metric_names()) columns.push_back(m);
  std::set<std::string> plot_names;
  int plot_index = 0;
  for (auto& plot : st.plots) {
    ++plot_index;
    for (const auto* field : {&plot.x, &plot.y, &plot.series}) {
      const char* which = field == &plot.x ? "x" : field == &plot.y ? "y" : "series";
      if (field->empty()) continue;
      if (!known_column(st, *field)) {
        std::string msg = "key 'plot.";
        msg.append(which).append("': '").append(*field).append("' is not a column of the results");
        const std::string near = closest_match(*field, columns);
        if (!near.empty()) {
          msg.append(" (did you mean '").append(near).append("'?)");
        } else {
          msg.append(" (the study varies: ").append(varied_list(st));
          msg.append(
              "; metrics: wall_seconds, points, bonds, iterations, steps, field_rel_l2, probe.NAME.ux_rel_l2, "
              "max_damage, crack.length, ...)");
        }
        diag.error(plot.where, msg);
      } else if (st.mode == StudyMode::Run && is_compare_metric(*field)) {
        diag.error(plot.where, "key 'plot." + std::string(which) + "': '" + *field +
                                   "' is known only to a comparison; set [study] mode = \"compare\"");
      }
    }
    if (plot.name.empty()) plot.name = "plot_" + std::to_string(plot_index);
    plot.name = file_word(plot.name);
    if (plot.name.empty()) plot.name = "plot_" + std::to_string(plot_index);
    if (!plot_names.insert(plot.name).second) {
      diag.error(plot.where, "key 'plot.name': two plots are named '" + plot.name + "'");
    }
    if (plot.title.empty()) plot.title = plot.y + " against " + plot.x;
  }
}

// [sheet] rows and columns name keys the study varies.
void check_sheet_keys(const Study& st, Diagnostics& diag) {
  if (!st.sheet.requested || st.sheet.rows.empty() || st.sheet.columns.empty()) return;
  for (const auto* k : {&st.sheet.rows, &st.sheet.columns}) {
    if (std::find(st.keys.begin(), st.keys.end(), *k) != st.keys.end()) continue;
    diag.error(st.sheet.where, std::string("[sheet] ") + (k == &st.sheet.rows ? "rows" : "columns") + ": '" + *k +
                                   "' is not a key the study varies (it varies: " + varied_list(st) + ")");
  }
}

}  // namespace pdsim
