// report.md of a study: what it varied, how to reproduce it, the results,
// the plots and the contact sheet.
#include "pdsim/study/report.hpp"
#include "pdsim/study/timing.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "pdsim/core/errors.hpp"
#include "pdsim/output/atomic_file.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace fs = std::filesystem;

namespace {

bool completed(const ResultTable& t, std::size_t row) {
  return t.cell(row, "status") == "completed";
}

std::string file_stem_word(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    out.push_back(std::isalnum(c) || c == '_' || c == '-' || c == '.' ? static_cast<char>(c) : '_');
  }
  return out;
}

// A plot of two columns of the table, one series per value of `series`.
PlotRequest table_plot(const ResultTable& t, const std::string& name, const std::string& title, const std::string& x,
                       const std::string& y, const std::string& series, bool log_x, bool log_y) {
  PlotRequest p;
  p.name = name;
  p.title = title;
  p.x_label = x;
  p.y_label = y;
  p.log_x = log_x;
  p.log_y = log_y;
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.number(r, y) && !t.cell(r, x).empty()) rows.push_back(r);
  }
  const bool categorical =
      std::any_of(rows.begin(), rows.end(), [&](std::size_t r) { return !t.number(r, x).has_value(); });
  if (categorical) {
    for (auto r : rows) {
      const std::string v = t.cell(r, x);
      if (std::find(p.x_categories.begin(), p.x_categories.end(), v) == p.x_categories.end())
        p.x_categories.push_back(v);
    }
  }
  std::vector<std::string> series_values;
  for (auto r : rows) {
    const std::string s = series.empty() ? std::string() : t.cell(r, series);
    auto it = std::find(series_values.begin(), series_values.end(), s);
    if (it == series_values.end()) {
      series_values.push_back(s);
      PlotSeries ps;
      ps.label = series.empty() ? y : series + " = " + (s.empty() ? std::string("(none)") : s);
      p.series.push_back(ps);
      it = series_values.end() - 1;
    }
    PlotSeries& ps = p.series[static_cast<std::size_t>(it - series_values.begin())];
    const double xv = categorical
                          ? static_cast<double>(std::find(p.x_categories.begin(), p.x_categories.end(), t.cell(r, x)) -
                                                p.x_categories.begin())
                          : *t.number(r, x);
    ps.x.push_back(xv);
    ps.y.push_back(*t.number(r, y));
  }
  // Lines join a series only where each x appears once in it.
  for (auto& ps : p.series) {
    std::set<double> xs(ps.x.begin(), ps.x.end());
    ps.lines = xs.size() == ps.x.size();
  }
  return p;
}

std::string percent(double v) {
  return format_sig(100.0 * v, 3) + " %";
}

// Compare mode, one row per value of color_by: the range of the model
// error and of the discretisation error over its cases, and the median of
// their wall times: which choice is more accurate, and at what cost.
std::string by_key_markdown(const Study& study, const ResultTable& t) {
  if (study.color_by.empty() || study.mode != StudyMode::Compare) return "";
  std::vector<std::string> values;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string v = t.cell(r, study.color_by);
    if (completed(t, r) && std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
  }
  if (values.size() < 2) return "";
  auto range = [](std::vector<double> v, auto&& text) {
    if (v.empty()) return std::string("-");
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return *lo == *hi ? text(*lo) : text(*lo) + " to " + text(*hi);
  };
  std::string md =
      "\n## By " + study.color_by + "\n\n| " + study.color_by +
      " | cases | error against the material (field_rel_l2) | discretisation error | wall_seconds (median) |\n"
      "| --- | ---: | ---: | ---: | ---: |\n";
  for (const auto& v : values) {
    std::vector<double> err, disc, wall;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      if (!completed(t, r) || t.cell(r, study.color_by) != v) continue;
      if (const auto e = t.number(r, "field_rel_l2")) err.push_back(*e);
      if (const auto d = t.number(r, "discretisation_rel_l2")) disc.push_back(*d);
      if (const auto w = t.number(r, "wall_seconds")) wall.push_back(*w);
    }
    md.append("| ").append(v).append(" | ").append(std::to_string(err.size())).append(" | ");
    md.append(range(err, percent)).append(" | ").append(range(disc, percent)).append(" | ");
    md.append(wall.empty() ? std::string("-") : format_sig(median(wall), 3) + " s").append(" |\n");
  }
  return md;
}

std::string values_list(const StudyAxis& a) {
  std::vector<std::string> parts;
  for (const auto& point : a.points) {
    std::vector<std::string> vs;
    for (const auto& s : point) vs.push_back(value_cell(s.value));
    if (vs.size() == 1) {
      parts.push_back(vs.front());
    } else {
      std::string tuple = "(";
      tuple.append(join(vs, ", ")).append(")");
      parts.push_back(tuple);
    }
  }
  return join(parts, ", ");
}

std::string keys_list(const std::vector<std::string>& keys) {
  std::vector<std::string> q;
  for (const auto& k : keys) q.push_back("`" + k + "`");
  return join(q, ", ");
}

std::string axis_line(const StudyAxis& a) {
  if (a.keys.size() == 1) return "`" + a.keys.front() + "`: " + values_list(a);
  return "linked " + keys_list(a.keys) + ": " + values_list(a);
}

std::string case_command(const Study& study, const StudyCase& c, const StudyOptions& o, const fs::path& dir) {
  std::vector<std::string> w = {shell_word(o.program), study.mode == StudyMode::Compare ? "compare" : "run",
                                shell_word(study.scene)};
  for (const auto& s : c.settings) {
    w.push_back("--set");
    w.push_back(shell_word(s.override_text()));
  }
  w.push_back("--out");
  w.push_back(shell_word((dir / c.folder).string()));
  if (o.threads > 0) {
    w.push_back("--threads");
    w.push_back(std::to_string(o.threads));
  }
  return join(w, " ");
}

std::string study_command(const Study& study, const StudyOptions& o, const fs::path& dir) {
  std::vector<std::string> w;
  if (!o.command_line.empty()) {
    for (const auto& a : o.command_line) w.push_back(shell_word(a));
    return join(w, " ");
  }
  w = {shell_word(o.program), "study", shell_word(study.file), "--out", shell_word(dir.string())};
  if (o.threads > 0) {
    w.push_back("--threads");
    w.push_back(std::to_string(o.threads));
  }
  for (const auto& f : study.fixed) {
    if (!f.where.from_override()) continue;
    w.push_back("--set");
    w.push_back(shell_word(f.override_text()));
  }
  return join(w, " ");
}

// The contact sheet of the cases' pictures; "" when there is none.
std::string write_sheet(const Study& study, const StudyOutcome& outcome, std::vector<std::string>& notes) {
  const std::string& image = study.sheet.image;
  bool any = false;
  std::error_code ec;
  for (const auto& r : outcome.results) any = any || fs::is_regular_file(outcome.dir / r.folder / image, ec);
  if (!any) {
    if (study.sheet.requested) notes.push_back("no case wrote " + image + ", so there is no contact sheet");
    return "";
  }
  SheetLayout layout;
  layout.title = study.name + ": " + image + " of every case";
  auto label_of = [&](const StudyCase& c) -> std::string {
    std::string label = "#" + std::to_string(c.index);
    const auto it = std::find_if(outcome.results.begin(), outcome.results.end(),
                                 [&](const CaseResult& r) { return r.index == c.index; });
    if (it == outcome.results.end()) return label + " (not run)";
    if (it->status != "completed") return label + " " + it->status;
    if (c.values.empty()) return label + " " + c.name;
    // "key=value, key=value" with the keys' last parts: breaks where a
    // sheet wraps it, unlike the folder name's underscores.
    std::string text = c.group.empty() ? "" : c.group + ": ";
    for (std::size_t k = 0; k < c.values.size(); ++k) {
      const std::string& key = c.values[k].first;
      if (k > 0) text += ", ";
      text += key.substr(key.rfind('.') == std::string::npos ? 0 : key.rfind('.') + 1) + "=" +
              value_cell(c.values[k].second);
    }
    return label + " " + text;
  };
  auto cell_of = [&](const StudyCase& c) { return SheetCell{label_of(c), outcome.dir / c.folder / image}; };
  if (!study.sheet.rows.empty() && !study.sheet.columns.empty()) {
    std::vector<std::string> rv, cv;
    for (const auto& c : study.cases) {
      const std::string r = value_cell(c.value_of(study.sheet.rows)), k = value_cell(c.value_of(study.sheet.columns));
      if (std::find(rv.begin(), rv.end(), r) == rv.end()) rv.push_back(r);
      if (std::find(cv.begin(), cv.end(), k) == cv.end()) cv.push_back(k);
    }
    layout.rows = static_cast<int>(rv.size());
    layout.columns = static_cast<int>(cv.size());
    layout.row_heading = study.sheet.rows;
    layout.column_heading = study.sheet.columns;
    for (const auto& r : rv) layout.row_labels.push_back(r.empty() ? "(base)" : r);
    for (const auto& k : cv) layout.column_labels.push_back(k.empty() ? "(base)" : k);
    layout.cells.resize(rv.size() * cv.size());
    for (const auto& c : study.cases) {
      const auto r = std::find(rv.begin(), rv.end(), value_cell(c.value_of(study.sheet.rows))) - rv.begin();
      const auto k = std::find(cv.begin(), cv.end(), value_cell(c.value_of(study.sheet.columns))) - cv.begin();
      layout.cells[static_cast<std::size_t>(r) * cv.size() + static_cast<std::size_t>(k)] = cell_of(c);
    }
  } else {
    const int n = static_cast<int>(study.cases.size());
    layout.columns = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))), 1, 6);
    layout.rows = (n + layout.columns - 1) / layout.columns;
    for (const auto& c : study.cases) layout.cells.push_back(cell_of(c));
  }
  const std::string file = fs::path(image).stem().string() + "_sheet.png";
  write_contact_sheet(outcome.dir / file, layout);
  return file;
}

}  // namespace

std::vector<PlotRequest> report_plots(const Study& study, const ResultTable& t) {
  std::vector<PlotRequest> plots;
  for (const auto& p : study.plots) {
    PlotRequest r = table_plot(t, p.name, p.title, p.x, p.y, p.series, p.log_x, p.log_y);
    plots.push_back(std::move(r));
  }
  if (study.mode != StudyMode::Compare) return plots;

  // Speed against error: every completed run, the Pareto front emphasised.
  {
    PlotRequest p;
    p.name = "error_vs_wall_time";
    p.title = study.name + ": displacement error against PD wall time (red: Pareto front)";
    p.x_label = "wall_seconds (PD run, s)";
    p.y_label = "field_rel_l2";
    p.log_x = p.log_y = true;
    PlotSeries front;
    front.label = "Pareto front (case numbers)";
    front.emphasis = true;
    std::vector<double> secs, errs;
    std::vector<std::size_t> rows;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const auto s = t.number(r, "wall_seconds"), e = t.number(r, "field_rel_l2");
      if (!completed(t, r) || !s || !e || *s <= 0.0 || *e <= 0.0) continue;
      secs.push_back(*s);
      errs.push_back(*e);
      rows.push_back(r);
    }
    // One colour per value of color_by, named in the legend.
    std::vector<PlotSeries> coloured;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::string label =
          study.color_by.empty() ? std::string("runs") : study.color_by + " = " + t.cell(rows[i], study.color_by);
      auto it = std::find_if(coloured.begin(), coloured.end(), [&](const PlotSeries& c) { return c.label == label; });
      if (it == coloured.end()) {
        coloured.emplace_back();
        it = coloured.end() - 1;
        it->label = label;
        it->lines = false;
      }
      it->x.push_back(secs[i]);
      it->y.push_back(errs[i]);
    }
    for (auto i : pareto_front(secs, errs)) {
      front.x.push_back(secs[i]);
      front.y.push_back(errs[i]);
      front.point_labels.push_back(t.cell(rows[i], "case"));
    }
    p.series = std::move(coloured);
    p.series.push_back(std::move(front));
    plots.push_back(std::move(p));
  }
  // Error against each numeric key the study varies.
  for (const auto& key : study.keys) {
    std::set<double> values;
    bool numeric = true, positive = true;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      if (t.cell(r, key).empty()) continue;
      const auto v = t.number(r, key);
      if (!v) {
        numeric = false;
        break;
      }
      values.insert(*v);
      positive = positive && *v > 0.0;
    }
    if (!numeric || values.size() < 2) continue;
    // One line per [[case]] entry; else, of two keys swept independently, one per value of the other.
    std::string series;
    if (study.case_specs.size() >= 2) {
      series = "group";
    } else if (study.keys.size() == 2) {
      const std::string& other = study.keys[0] == key ? study.keys[1] : study.keys[0];
      const bool linked = std::any_of(study.axes.begin(), study.axes.end(), [&](const StudyAxis& a) {
        return std::find(a.keys.begin(), a.keys.end(), key) != a.keys.end() &&
               std::find(a.keys.begin(), a.keys.end(), other) != a.keys.end();
      });
      if (!linked) series = other;
    }
    const bool log_x = positive && *values.rbegin() / *values.begin() >= 10.0;
    plots.push_back(table_plot(t, "error_vs_" + file_stem_word(key), study.name + ": field_rel_l2 against " + key, key,
                               "field_rel_l2", series, log_x, true));
  }
  return plots;
}

void write_report(const ReportInputs& in, StudyOutcome& outcome) {
  const Study& study = in.study;
  const ResultTable& t = in.table;
  const fs::path& dir = outcome.dir;

  // Plots.
  std::vector<std::pair<PlotRequest, std::string>> drawn;  // request, "" or why it is missing
  bool gnuplot_missing = false;
  for (auto& p : report_plots(study, t)) {
    std::string why;
    try {
      why = write_plot(dir / "plots", p, in.gnuplot);
    } catch (const OutputError& e) {
      why = e.what();
    }
    if (why == "gnuplot is not installed") gnuplot_missing = true;
    if (why.empty()) outcome.plots.push_back("plots/" + p.name + ".png");
    drawn.emplace_back(std::move(p), std::move(why));
  }
  if (gnuplot_missing) {
    outcome.notes.push_back(
        "gnuplot was not found (Debian: apt-get install gnuplot-nox), so the report has no plots; their data and "
        "gnuplot scripts are in plots/");
  }
  for (const auto& [p, why] : drawn) {
    if (!why.empty() && why != "gnuplot is not installed") outcome.notes.push_back("plot " + p.name + ": " + why);
  }
  // Contact sheet.
  try {
    outcome.sheet = write_sheet(study, outcome, outcome.notes);
  } catch (const OutputError& e) {
    outcome.notes.push_back(std::string("contact sheet: ") + e.what());
  }

  // What the numbers cannot tell apart: timings within the noise, and
  // cases that are one model twice.
  for (auto& n : timing_notes(t)) outcome.notes.push_back(std::move(n));
  for (auto& n : identical_result_notes(t)) outcome.notes.push_back(std::move(n));

  std::string md = "# ";
  md.append(study.name).append("\n\n");
  if (!study.description.empty()) md.append(study.description).append("\n\n");
  const std::size_t n = study.cases.size();
  md.append("| | |\n|---|---|\n");
  md.append("| Study file | `").append(study.file).append("` (a copy: [study.toml](study.toml)) |\n");
  md.append("| Base scene | `").append(study.scene).append("` |\n");
  md.append("| Mode | ")
      .append(study.mode == StudyMode::Compare ? "compare: `pdsim compare`, PD against the reference solver"
                                               : "run: `pdsim run`")
      .append(" |\n");
  std::string cases = std::to_string(n) + ": " + std::to_string(outcome.completed) + " completed";
  if (outcome.resumed > 0)
    cases.append(" (").append(std::to_string(outcome.resumed)).append(" kept from an earlier run)");
  if (outcome.failed > 0) cases.append(", ").append(std::to_string(outcome.failed)).append(" failed");
  if (outcome.results.size() < n) {
    cases.append(", ").append(std::to_string(n - outcome.results.size())).append(" not run (interrupted)");
  }
  md.append("| Cases | ").append(cases).append(" |\n");
  md.append("| Wall time | ").append(duration_text(in.wall_seconds)).append(" |\n\n");

  md.append("## What varies\n\n");
  if (study.axes.empty() && study.case_specs.empty()) md.append("Nothing: the study runs the base scene once.\n");
  for (const auto& a : study.axes) md.append("- ").append(axis_line(a)).append("\n");
  if (!study.case_specs.empty()) {
    md.append(study.axes.empty() ? "" : "\ntimes ").append(std::to_string(study.case_specs.size()));
    md.append(study.case_specs.size() == 1 ? " case:\n\n" : " cases:\n\n");
    for (const auto& spec : study.case_specs) {
      std::vector<std::string> parts;
      for (const auto& s : spec.settings) parts.push_back("`" + s.key + " = " + s.value + "`");
      for (const auto& a : spec.axes) parts.push_back(axis_line(a));
      md.append("- ").append(spec.name.empty() ? std::string("(unnamed)") : "**" + spec.name + "**");
      md.append(parts.empty() ? std::string(": the base scene") : ": " + join(parts, "; ")).append("\n");
    }
  }
  if (!study.fixed.empty()) {
    md.append("\nFixed for every case:");
    for (const auto& f : study.fixed) md.append(" `").append(f.key).append(" = ").append(f.value).append("`");
    md.append("\n");
  }

  md.append("\n## Reproduce\n\nThe study (add `--resume` to keep the cases that completed):\n\n```sh\n");
  md.append(study_command(study, in.options, dir)).append("\n```\n\n");
  if (n > 0) {
    md.append("One case alone, e.g. case 1:\n\n```sh\n")
        .append(case_command(study, study.cases.front(), in.options, dir));
    md.append("\n```\n\n<details><summary>Every case's command</summary>\n\n```sh\n");
    for (const auto& c : study.cases) md.append(case_command(study, c, in.options, dir)).append("\n");
    md.append("```\n\n</details>\n");
  }

  md.append("\n## Results\n\n");
  if (t.rows.empty()) {
    md.append("No case has run.\n");
  } else {
    md.append(results_markdown(t));
    md.append(by_key_markdown(study, t));
    md.append("\nEvery column, the messages and the folders: [results.csv](results.csv).\n");
  }

  if (study.mode == StudyMode::Compare) {
    std::vector<double> secs, errs;
    std::vector<std::size_t> rows;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const auto s = t.number(r, "wall_seconds"), e = t.number(r, "field_rel_l2");
      if (!completed(t, r) || !s || !e) continue;
      secs.push_back(*s);
      errs.push_back(*e);
      rows.push_back(r);
    }
    const auto front = pareto_front(secs, errs);
    if (!front.empty()) {
      md.append(
          "\n## Speed against error\n\nThe Pareto-optimal runs (no other run is both as fast and as accurate):\n\n");
      md.append("| case | name | wall_seconds | field_rel_l2 |\n| ---: | --- | ---: | ---: |\n");
      for (auto i : front) {
        md.append("| ").append(t.cell(rows[i], "case")).append(" | ").append(t.cell(rows[i], "name")).append(" | ");
        md.append(format_sig(secs[i], 3)).append(" s | ").append(percent(errs[i])).append(" |\n");
      }
    }
  }

  bool plots_heading = false;
  for (const auto& [p, why] : drawn) {
    if (!plots_heading) {
      md.append("\n## Plots\n\n");
      plots_heading = true;
    }
    md.append("### ").append(p.title).append("\n\n");
    if (why.empty()) {
      md.append("![").append(p.title).append("](plots/").append(p.name).append(".png)\n\n");
    } else {
      md.append("No picture: ").append(why).append(".\n\n");
    }
    md.append("Data: [plots/").append(p.name).append(".dat](plots/").append(p.name).append(".dat), gnuplot script: ");
    md.append("[plots/").append(p.name).append(".gp](plots/").append(p.name).append(".gp)\n\n");
  }
  if (!outcome.sheet.empty()) {
    md.append("\n## Contact sheet\n\n![").append(study.sheet.image).append(" of every case](").append(outcome.sheet);
    md.append(")\n");
  }

  bool failures = false;
  for (const auto& r : outcome.results) {
    if (r.status == "completed") continue;
    if (!failures) {
      md.append("\n## Cases that did not complete\n\n");
      failures = true;
    }
    md.append("- case ").append(std::to_string(r.index)).append(" `").append(r.folder).append("`: ").append(r.status);
    if (!r.failure.empty()) md.append(" (").append(r.failure).append(")");
    if (!r.message.empty()) md.append(": ").append(r.message);
    md.append("\n");
  }
  if (!outcome.notes.empty()) {
    md.append("\n## Notes\n\n");
    for (const auto& note : outcome.notes) md.append("- ").append(note).append("\n");
  }
  write_file_atomic(dir / "report.md", md);
}

}  // namespace pdsim
