// `pdsim study` end to end (docs/studies.md): tiny real studies through the
// program, their folders, results.csv, report.md, plots and contact sheet;
// failed cases recorded while the others complete; --resume; a comparison
// study with field_rel_l2.  Expectations come from the study text and from
// lattice counts (a 20 x 10 mm plate has 200 points at dx = 1 mm and 50 at
// 2 mm), not from the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "framework/test_helpers.hpp"
#include "pdsim/study/plots.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

// results.csv as rows of column -> cell (a small RFC 4180 reader of its own).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
};

std::vector<std::string> csv_record(std::istream& in) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false, any = false;
  for (int ch; (ch = in.get()) != EOF;) {
    any = true;
    const char c = static_cast<char>(ch);
    if (quoted) {
      if (c == '"') {
        if (in.peek() == '"') {
          cell.push_back('"');
          in.get();
        } else {
          quoted = false;
        }
      } else {
        cell.push_back(c);
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      out.push_back(cell);
      return out;
    } else {
      cell.push_back(c);
    }
  }
  if (any) out.push_back(cell);
  return out;
}

Csv read_csv(const fs::path& p) {
  std::istringstream in(read_text(p));
  Csv csv;
  csv.header = csv_record(in);
  for (auto rec = csv_record(in); !rec.empty(); rec = csv_record(in)) {
    EXPECT_EQ(rec.size(), csv.header.size()) << "ragged row in " << p;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < rec.size() && i < csv.header.size(); ++i) row[csv.header[i]] = rec[i];
    csv.rows.push_back(row);
  }
  return csv;
}

bool has_column(const Csv& csv, const std::string& c) {
  return std::find(csv.header.begin(), csv.header.end(), c) != csv.header.end();
}

// Width and height from a PNG's IHDR chunk (0, 0 if it is not a PNG).
std::pair<int, int> png_size(const fs::path& p) {
  const std::string s = read_text(p);
  if (s.size() < 24 || s.compare(1, 3, "PNG") != 0 || s.compare(12, 4, "IHDR") != 0) return {0, 0};
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(s[at]) << 24) | (static_cast<unsigned char>(s[at + 1]) << 16) |
           (static_cast<unsigned char>(s[at + 2]) << 8) | static_cast<unsigned char>(s[at + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

bool gnuplot_here() {
  return !find_gnuplot().empty();
}

std::string damage_scene() {
  std::string text = tiny_scene();
  text.append("\n[damage]\ntype = \"critical_stretch\"\n");
  return text;
}

// The tiny plate as a static scene with a probe along y = 5 mm.
std::string static_scene() {
  std::string text = edited(tiny_scene(), "type = \"velocity_verlet\"\nsteps = 20\n", "type = \"cg_static\"\n");
  text = edited(text, "[output]\nevery = 10\n",
                "[output]\n\n[[output.probe]]\nname = \"mid\"\nfrom = [0.0, 0.005]\nto = [0.02, 0.005]\npoints = 21\n");
  return text;
}

CommandResult study(const fs::path& file, const fs::path& out, std::vector<std::string> extra = {},
                    const std::string& env = "") {
  std::vector<std::string> args = {"study", file.string(), "--out", out.string(), "--threads", "1"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_pdsim(args, env);
}

TEST(StudyCommand, TinyDynamicSweepWritesEverything) {
  ScratchDir dir("study-sweep");
  write_text(dir / "tiny.toml", damage_scene());
  write_text(dir / "sweep.toml", R"([study]
name = "tiny sweep"
description = "Four quick dynamic runs."
scene = "tiny.toml"

[set]
"solver.steps" = 12

[sweep]
"lattice.spacing" = [1.0e-3, 2.0e-3]
"lattice.horizon_factor" = [2, 3]

[[plot]]
name = "bonds"
x = "lattice.horizon_factor"
y = "bonds"
series = "lattice.spacing"

[sheet]
rows = "lattice.spacing"
columns = "lattice.horizon_factor"
)");
  const fs::path out = dir / "out";
  const CommandResult r = study(dir / "sweep.toml", out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Progress: one line per case, with the elapsed time and, after the first, an ETA.
  EXPECT_CONTAINS(r.output, "case 1/4");
  EXPECT_CONTAINS(r.output, "case 4/4");
  EXPECT_CONTAINS(r.output, "ETA");
  EXPECT_CONTAINS(r.output, "4 of 4 cases completed");

  const Csv csv = read_csv(out / "results.csv");
  ASSERT_EQ(csv.rows.size(), 4u);
  for (const char* c : {"case", "name", "lattice.spacing", "lattice.horizon_factor", "status", "wall_seconds", "points",
                        "bonds", "steps", "max_damage", "crack.initiation_time", "crack.average_speed", "crack.length",
                        "crack.intergranular_fraction", "folder", "message"}) {
    EXPECT_TRUE(has_column(csv, c)) << c;
  }
  EXPECT_FALSE(has_column(csv, "field_rel_l2"));  // no comparison in run mode
  EXPECT_FALSE(has_column(csv, "iterations"));    // dynamics
  EXPECT_FALSE(has_column(csv, "solver.steps"));  // fixed, not varied
  const char* dx[] = {"0.001", "0.001", "0.002", "0.002"};
  const char* m[] = {"2", "3", "2", "3"};
  const char* points[] = {"200", "200", "50", "50"};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& row = csv.rows[i];
    EXPECT_EQ(row.at("case"), std::to_string(i + 1));
    EXPECT_EQ(row.at("lattice.spacing"), dx[i]);
    EXPECT_EQ(row.at("lattice.horizon_factor"), m[i]);
    EXPECT_EQ(row.at("status"), "completed");
    EXPECT_EQ(row.at("points"), points[i]);
    EXPECT_EQ(row.at("steps"), "12");
    EXPECT_GT(std::stod(row.at("wall_seconds")), 0.0);
    // Each case in its own folder with the usual outputs.
    const fs::path folder = out / row.at("folder");
    EXPECT_EQ(row.at("folder").rfind("cases/00" + std::to_string(i + 1) + "_", 0), 0u) << row.at("folder");
    for (const char* f : {"summary.json", "resolved.toml", "energy.csv", "crack.csv", "damage.png", "case.json"}) {
      EXPECT_TRUE(fs::exists(folder / f)) << folder / f;
    }
    const auto s = nlohmann::json::parse(read_text(folder / "summary.json"));
    EXPECT_EQ(std::to_string(s.at("bonds").get<long>()), row.at("bonds"));
    EXPECT_CONTAINS(read_text(folder / "resolved.toml"), std::string("spacing = ") + (i < 2 ? "0.001" : "0.002"));
  }
  // A larger horizon has more bonds on the same lattice.
  EXPECT_GT(std::stol(csv.rows[1].at("bonds")), std::stol(csv.rows[0].at("bonds")));
  EXPECT_GT(std::stol(csv.rows[0].at("bonds")), std::stol(csv.rows[2].at("bonds")));

  const std::string report = read_text(out / "report.md");
  EXPECT_CONTAINS(report, "# tiny sweep");
  EXPECT_CONTAINS(report, "Four quick dynamic runs.");
  EXPECT_CONTAINS(report, "tiny.toml");
  EXPECT_CONTAINS(report, " study ");  // the command to reproduce
  EXPECT_CONTAINS(report, "--set lattice.spacing=0.002 --set lattice.horizon_factor=3");
  EXPECT_CONTAINS(report, "| lattice.spacing | lattice.horizon_factor |");
  EXPECT_CONTAINS(report, "damage_sheet.png");
  EXPECT_TRUE(fs::exists(out / "study.toml"));

  // The declared plot: data and script always, the picture with gnuplot.
  EXPECT_TRUE(fs::exists(out / "plots" / "bonds.dat"));
  EXPECT_TRUE(fs::exists(out / "plots" / "bonds.gp"));
  if (gnuplot_here()) {
    const auto [w, h] = png_size(out / "plots" / "bonds.png");
    EXPECT_GT(w, 100);
    EXPECT_GT(h, 100);
    EXPECT_CONTAINS(report, "![bonds against lattice.horizon_factor](plots/bonds.png)");
  }
  // The contact sheet: two columns of 320-pixel pictures, two rows.
  const auto [sw, sh] = png_size(out / "damage_sheet.png");
  EXPECT_GT(sw, 2 * 320);
  EXPECT_GT(sh, 2 * 100);
  // Nothing is left half-written.
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
  }
}

TEST(StudyCommand, FailedCasesAreRecordedAndTheOthersComplete) {
  ScratchDir dir("study-fail");
  write_text(dir / "tiny.toml", tiny_scene());
  const std::string text = R"([study]
scene = "tiny.toml"

[[case]]
name = "first"

[[case]]
name = "out_of_range"
"lattice.horizon_factor" = 0.5

[[case]]
name = "refused_dt"
"solver.dt" = 1.0e-5

[[case]]
name = "blows_up"
"solver.dt" = 1.0e-5
"solver.allow_unstable" = true
"solver.steps" = 2000

[[case]]
name = "last"
"lattice.horizon_factor" = 2
)";
  write_text(dir / "fail.toml", text);
  const fs::path out = dir / "out";
  const CommandResult r = study(dir / "fail.toml", out);
  EXPECT_EQ(r.exit_code, 1) << r.output;  // the study ran, but not every case completed
  EXPECT_CONTAINS(r.output, "2 of 5 cases completed, 3 failed");

  const Csv csv = read_csv(out / "results.csv");
  ASSERT_EQ(csv.rows.size(), 5u);
  EXPECT_EQ(csv.rows[0].at("status"), "completed");
  EXPECT_EQ(csv.rows[4].at("status"), "completed");
  EXPECT_EQ(csv.rows[4].at("lattice.horizon_factor"), "2");
  EXPECT_EQ(csv.rows[0].at("lattice.horizon_factor"), "3.0");  // the base scene's (default) value
  // Out of range: named at its place in the study file.
  EXPECT_EQ(csv.rows[1].at("status"), "failed");
  EXPECT_CONTAINS(csv.rows[1].at("message"), position_of(text, "0.5", (dir / "fail.toml").string()));
  EXPECT_CONTAINS(csv.rows[1].at("message"), "lattice.horizon_factor");
  EXPECT_CONTAINS(csv.rows[1].at("message"), "out of range");
  EXPECT_EQ(csv.rows[1].at("points"), "");
  // Refused by the integrator at run time.
  EXPECT_EQ(csv.rows[2].at("status"), "failed");
  EXPECT_CONTAINS(csv.rows[2].at("message"), "stable step");
  // A numerical failure: the run's summary records how far it got.
  EXPECT_EQ(csv.rows[3].at("status"), "failed");
  EXPECT_CONTAINS(csv.rows[3].at("message"), "numerical failure at step");
  EXPECT_EQ(csv.rows[3].at("points"), "200");
  const auto failed = nlohmann::json::parse(read_text(out / csv.rows[3].at("folder") / "case.json"));
  EXPECT_EQ(failed.at("status"), "failed");
  EXPECT_EQ(failed.at("failure"), "numerical");
  const auto invalid = nlohmann::json::parse(read_text(out / csv.rows[1].at("folder") / "case.json"));
  EXPECT_EQ(invalid.at("failure"), "input");

  const std::string report = read_text(out / "report.md");
  EXPECT_CONTAINS(report, "## Cases that did not complete");
  EXPECT_CONTAINS(report, "cases/002_out_of_range");
  EXPECT_CONTAINS(report, "cases/004_blows_up`: failed (numerical)");
}

TEST(StudyCommand, InvalidStudiesExitWithInvalidInput) {
  ScratchDir dir("study-invalid");
  write_text(dir / "tiny.toml", tiny_scene());
  // A misspelt study key: file:line:column, nothing run.
  const std::string text = "[study]\nscene = \"tiny.toml\"\n[sweep]\n\"lattice.horizon_factor\" = [2, 3]\n[[plott]]\n";
  write_text(dir / "bad.toml", text);
  const CommandResult r = study(dir / "bad.toml", dir / "out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, position_of(text, "plott", (dir / "bad.toml").string()) + ": unknown key 'plott'");
  EXPECT_FALSE(fs::exists(dir / "out" / "results.csv"));
  // Every case invalid (a key no scene has): stopped before running.
  write_text(dir / "keys.toml", "[study]\nscene = \"tiny.toml\"\n[sweep]\n\"lattice.horizon_factr\" = [2, 3]\n");
  const CommandResult k = study(dir / "keys.toml", dir / "out2");
  EXPECT_EQ(k.exit_code, 2) << k.output;
  EXPECT_CONTAINS(k.output, "every case of the study is invalid");
  EXPECT_CONTAINS(k.output, "horizon_factr");
  EXPECT_FALSE(fs::exists(dir / "out2"));  // not even the directory
  // No study file.
  EXPECT_EQ(run_pdsim({"study"}).exit_code, 2);
  EXPECT_EQ(run_pdsim({"study", (dir / "nosuch.toml").string()}).exit_code, 2);
}

TEST(StudyCommand, ResumeKeepsCompletedCases) {
  ScratchDir dir("study-resume");
  write_text(dir / "tiny.toml", tiny_scene());
  write_text(dir / "s.toml", "[study]\nscene = \"tiny.toml\"\n[sweep]\n\"lattice.horizon_factor\" = [2, 3, 4]\n");
  const fs::path out = dir / "out";
  ASSERT_EQ(study(dir / "s.toml", out).exit_code, 0);
  const Csv first = read_csv(out / "results.csv");
  ASSERT_EQ(first.rows.size(), 3u);
  // Case 2 as if it had been killed before it finished.
  const fs::path two = out / first.rows[1].at("folder");
  fs::remove(two / "summary.json");
  const std::string kept_summary = read_text(out / first.rows[0].at("folder") / "summary.json");

  const CommandResult r = study(dir / "s.toml", out, {"--resume"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "case 1/3 horizon_factor=2: completed before, kept (--resume)");
  EXPECT_CONTAINS(r.output, "case 3/3 horizon_factor=4: completed before, kept (--resume)");
  EXPECT_CONTAINS(r.output, "case 2/3 horizon_factor=3 (lattice.horizon_factor=3)");  // run again
  EXPECT_CONTAINS(r.output, "3 of 3 cases completed (2 kept from before)");
  EXPECT_EQ(read_text(out / first.rows[0].at("folder") / "summary.json"), kept_summary);  // untouched
  EXPECT_TRUE(fs::exists(two / "summary.json"));
  const Csv again = read_csv(out / "results.csv");
  ASSERT_EQ(again.rows.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(again.rows[i].at("status"), "completed");
    EXPECT_EQ(again.rows[i].at("bonds"), first.rows[i].at("bonds"));
  }
  EXPECT_EQ(again.rows[0].at("wall_seconds"), first.rows[0].at("wall_seconds"));  // read back, not rerun

  // A different scene (here a --set) keeps nothing.
  const CommandResult changed = study(dir / "s.toml", out, {"--resume", "--set", "solver.steps=5"});
  ASSERT_EQ(changed.exit_code, 0) << changed.output;
  EXPECT_NOT_CONTAINS(changed.output, "kept (--resume)");
  EXPECT_EQ(read_csv(out / "results.csv").rows[0].at("steps"), "5");
}

TEST(StudyCommand, CompareModeReportsFieldErrors) {
  ScratchDir dir("study-compare");
  write_text(dir / "static.toml", static_scene());
  write_text(dir / "c.toml", R"([study]
name = "dx convergence"
scene = "static.toml"
mode = "compare"
[sweep]
"lattice.spacing" = [1.0e-3, 5.0e-4]
[[plot]]
x = "lattice.spacing"
y = "field_rel_l2"
log_x = true
log_y = true
)");
  const fs::path out = dir / "out";
  const CommandResult r = study(dir / "c.toml", out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "field_rel_l2");
  const Csv csv = read_csv(out / "results.csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  for (const char* c : {"field_rel_l2", "max_abs_error", "probe.mid.ux_rel_l2", "probe.mid.uy_rel_l2",
                        "reference_wall_seconds", "dofs", "iterations", "converged", "residual"}) {
    EXPECT_TRUE(has_column(csv, c)) << c;
  }
  const char* points[] = {"200", "800"};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& row = csv.rows[i];
    EXPECT_EQ(row.at("status"), "completed");
    EXPECT_EQ(row.at("points"), points[i]);
    EXPECT_EQ(row.at("converged"), "true");
    const fs::path folder = out / row.at("folder");
    // The same numbers as the case's compare.json, which pdsim compare writes.
    const auto j = nlohmann::json::parse(read_text(folder / "compare.json"));
    EXPECT_EQ(std::stod(row.at("field_rel_l2")), j.at("field_rel_l2").get<double>());
    EXPECT_EQ(std::stod(row.at("probe.mid.ux_rel_l2")), j.at("probes").at("mid").at("ux_rel_l2").get<double>());
    EXPECT_GT(j.at("field_rel_l2").get<double>(), 0.0);
    EXPECT_LT(j.at("field_rel_l2").get<double>(), 0.3);
    for (const char* f : {"error.png", "summary.json", "fem/static.pvd"}) EXPECT_TRUE(fs::exists(folder / f)) << f;
  }
  // The finer lattice is closer to the reference.
  EXPECT_LT(std::stod(csv.rows[1].at("field_rel_l2")), std::stod(csv.rows[0].at("field_rel_l2")));

  const std::string report = read_text(out / "report.md");
  EXPECT_CONTAINS(report, "## Speed against error");
  EXPECT_CONTAINS(report, "compare");
  // One row per value of color_by (default: the swept key): error and cost.
  EXPECT_CONTAINS(report, "## By lattice.spacing");
  EXPECT_CONTAINS(report, "| " + csv.rows[0].at("lattice.spacing") + " | 1 | ");
  for (const char* p : {"error_vs_wall_time", "error_vs_lattice.spacing", "plot_1"}) {
    EXPECT_TRUE(fs::exists(out / "plots" / (std::string(p) + ".dat"))) << p;
    if (gnuplot_here()) {
      EXPECT_GT(png_size(out / "plots" / (std::string(p) + ".png")).first, 100) << p;
    }
  }
  // The data of the speed-against-error plot: the runs, one series per
  // value of the first swept key (color_by's default), then the front.
  const std::string dat = read_text(out / "plots" / "error_vs_wall_time.dat");
  EXPECT_CONTAINS(dat, "# series 0: lattice.spacing = " + csv.rows[0].at("lattice.spacing"));
  EXPECT_CONTAINS(dat, "# series 1: lattice.spacing = " + csv.rows[1].at("lattice.spacing"));
  EXPECT_CONTAINS(dat, "# series 2: Pareto front");
  // A dynamic solver cannot be compared: a failed case.
  const CommandResult dyn =
      study(dir / "c.toml", dir / "dyn", {"--set", "solver.type=velocity_verlet", "--set", "solver.steps=5"});
  EXPECT_EQ(dyn.exit_code, 1) << dyn.output;
  EXPECT_CONTAINS(read_text(dir / "dyn" / "results.csv"), "compares static solutions");
}

TEST(StudyCommand, WithoutGnuplotTheReportSaysSo) {
  ScratchDir dir("study-nognuplot");
  write_text(dir / "tiny.toml", tiny_scene());
  write_text(dir / "s.toml", R"([study]
scene = "tiny.toml"
[sweep]
"lattice.horizon_factor" = [2, 3]
[[plot]]
x = "lattice.horizon_factor"
y = "bonds"
)");
  const fs::path out = dir / "out";
  const CommandResult r = study(dir / "s.toml", out, {}, "PDSIM_GNUPLOT=");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "gnuplot was not found");
  EXPECT_CONTAINS(read_text(out / "report.md"), "gnuplot was not found");
  EXPECT_TRUE(fs::exists(out / "plots" / "plot_1.dat"));
  EXPECT_TRUE(fs::exists(out / "plots" / "plot_1.gp"));
  EXPECT_FALSE(fs::exists(out / "plots" / "plot_1.png"));
  EXPECT_EQ(read_csv(out / "results.csv").rows.size(), 2u);
  EXPECT_FALSE(fs::exists(out / "damage_sheet.png"));  // no damage, no sheet
}

TEST(StudyCommand, HelpNamesTheCommand) {
  const CommandResult r = run_pdsim({"--help"});
  EXPECT_CONTAINS(r.output, "pdsim study STUDY.toml");
  EXPECT_CONTAINS(r.output, "--verbose");
}

// repeat = N (issue 17, point 5) runs a case N times: results.csv has
// the median wall time within its range and the count; a case's own
// repeat wins over the study's.
TEST(StudyCommand, RepeatReportsTheMedianAndTheRange) {
  ScratchDir dir("study-repeat");
  write_text(dir / "tiny.toml", tiny_scene());
  write_text(
      dir / "s.toml",
      "[study]\nscene = \"tiny.toml\"\nrepeat = 3\n[[case]]\nname = \"three\"\n[[case]]\nname = \"two\"\nrepeat = 2\n");
  const CommandResult r = study(dir / "s.toml", dir / "out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Csv csv = read_csv(dir / "out" / "results.csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  const char* want[] = {"3", "2"};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& row = csv.rows[i];
    EXPECT_EQ(row.at("repeats"), want[i]);
    const double w = std::stod(row.at("wall_seconds")), lo = std::stod(row.at("wall_seconds_min")),
                 hi = std::stod(row.at("wall_seconds_max"));
    EXPECT_LE(lo, w);
    EXPECT_LE(w, hi);
  }
}

}  // namespace
}  // namespace pdsim::test
