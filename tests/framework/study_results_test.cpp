// The parts of a study report: the Pareto front, the results table and
// its CSV / markdown forms, case outputs read back from summary.json and
// compare.json, gnuplot plots and contact sheets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include "framework/test_helpers.hpp"
#include "pdsim/output/raster.hpp"
#include "pdsim/study/plots.hpp"
#include "pdsim/study/results.hpp"
#include "pdsim/study/runner.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

TEST(StudyResults, ParetoFrontKeepsTheRunsNoOtherBeats) {
  //            0     1     2     3     4     5
  const std::vector<double> t = {1.0, 2.0, 2.0, 4.0, 8.0, 3.0};
  const std::vector<double> e = {0.5, 0.3, 0.2, 0.25, 0.05, NAN};
  // 1 is beaten by 2 (as fast, more accurate), 3 by 2 (faster, more
  // accurate); 5 has no error.
  EXPECT_EQ(pareto_front(t, e), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_TRUE(pareto_front({}, {}).empty());
  EXPECT_EQ(pareto_front({5.0}, {0.1}), (std::vector<std::size_t>{0}));
}

TEST(StudyResults, ShellWordsAreQuotedWhenNeeded) {
  EXPECT_EQ(shell_word("lattice.spacing=1e-07"), "lattice.spacing=1e-07");
  EXPECT_EQ(shell_word("boundary.pull.traction=[1e8, 0]"), "'boundary.pull.traction=[1e8, 0]'");
  EXPECT_EQ(shell_word("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_word(""), "''");
}

// A study of two keys and three results, by hand.
struct Fixture {
  Study study;
  std::vector<CaseResult> results;
  Fixture() {
    study.mode = StudyMode::Compare;
    study.keys = {"lattice.spacing", "material.type"};
    for (int i = 1; i <= 3; ++i) {
      StudyCase c;
      c.index = i;
      c.name = "c" + std::to_string(i);
      c.folder = "cases/00" + std::to_string(i) + "_" + c.name;
      c.values = {{"lattice.spacing", i == 3 ? "2e-07" : "1e-07"}};
      if (i == 2) c.values.emplace_back("material.type", "\"bb_cubic\"");
      study.cases.push_back(c);
      CaseResult r;
      r.index = i;
      r.name = c.name;
      r.folder = c.folder;
      r.status = i == 3 ? "failed" : "completed";
      if (i == 3) r.message = "bad, \"very\" bad";
      if (i != 3) {
        r.metrics = {{"wall_seconds", "0.5"},         {"points", "200"},
                     {"field_rel_l2", "0.0123"},      {"probe.mid.ux_rel_l2", "0.01"},
                     {"probe.mid.uy_rel_l2", "0.02"}, {"iterations", "40"}};
        r.probes = {"mid"};
      }
      results.push_back(r);
    }
  }
};

TEST(StudyResults, TableHasTheKeysTheMetricsAndTheBaseValues) {
  Fixture f;
  const ResultTable t = results_table(f.study, f.results, {{"material.type", "\"osb_cubic\""}});
  EXPECT_EQ(t.columns,
            (std::vector<std::string>{"case", "name", "lattice.spacing", "material.type", "status", "wall_seconds",
                                      "points", "bonds", "iterations", "converged", "residual", "field_rel_l2",
                                      "max_abs_error", "probe.mid.ux_rel_l2", "probe.mid.uy_rel_l2",
                                      "reference_wall_seconds", "dofs", "folder", "message"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.cell(0, "material.type"), "osb_cubic");  // the base scene's, without quotes
  EXPECT_EQ(t.cell(1, "material.type"), "bb_cubic");   // the case's own
  EXPECT_EQ(t.cell(2, "lattice.spacing"), "2e-07");
  EXPECT_EQ(t.cell(2, "field_rel_l2"), "");
  EXPECT_EQ(*t.number(0, "field_rel_l2"), 0.0123);
  EXPECT_FALSE(t.number(2, "field_rel_l2").has_value());
  EXPECT_EQ(t.key_end - t.key_begin, 2u);

  const std::string csv = results_csv(t);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "case,name,lattice.spacing,material.type,status,wall_seconds,points,bonds,iterations,converged,residual,"
            "field_rel_l2,max_abs_error,probe.mid.ux_rel_l2,probe.mid.uy_rel_l2,reference_wall_seconds,dofs,folder,"
            "message");
  EXPECT_CONTAINS(csv, "\n3,c3,2e-07,osb_cubic,failed,,,,,,,,,,,,,cases/003_c3,\"bad, \"\"very\"\" bad\"\n");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);

  const std::string md = results_markdown(t);
  EXPECT_CONTAINS(md, "| [c1](cases/001_c1/) |");
  EXPECT_CONTAINS(md, "| 0.0123 |");
  EXPECT_NOT_CONTAINS(md, "very");  // messages go to their own section
}

TEST(StudyResults, RunModeTableLeavesComparisonColumnsOut) {
  Fixture f;
  f.study.mode = StudyMode::Run;
  for (auto& r : f.results) {
    r.metrics = {{"steps", "20"}, {"crack.length", "0.001"}, {"max_damage", "0.4"}};
    r.probes.clear();
  }
  const ResultTable t = results_table(f.study, f.results, {});
  EXPECT_EQ(t.column("field_rel_l2"), -1);
  EXPECT_EQ(t.column("iterations"), -1);
  EXPECT_GE(t.column("steps"), 0);
  EXPECT_GE(t.column("crack.length"), 0);
  EXPECT_GE(t.column("crack.initiation_time"), 0);
  EXPECT_EQ(t.cell(0, "material.type"), "");  // neither the case nor the base has it
}

TEST(StudyResults, CaseOutputsAreReadBackFromTheRunsFiles) {
  ScratchDir dir("study-read");
  write_text(dir / "summary.json", R"({"status": "completed", "points": 200, "bonds": 6624, "wall_seconds": 0.25,
    "iterations": 40, "converged": true, "residual": 1e-9, "max_damage": 0.5,
    "crack": {"initiated": false, "initiation_time": null, "length": 0.002, "average_speed": 0.0,
              "intergranular_fraction": 0.0}})");
  write_text(dir / "compare.json", R"({"field_rel_l2": 0.034, "max_abs_error": 4e-7, "reference_wall_seconds": 0.003,
    "dofs": 1280, "probes": {"centre_y0": {"ux_rel_l2": 0.02, "uy_rel_l2": null}}})");
  CaseResult r;
  r.status = "failed";
  ASSERT_TRUE(read_case_outputs(dir.path(), r));
  EXPECT_EQ(r.status, "failed");  // left alone
  EXPECT_EQ(r.metrics.at("points"), "200");
  EXPECT_EQ(r.metrics.at("converged"), "true");
  EXPECT_EQ(std::stod(r.metrics.at("residual")), 1e-9);
  EXPECT_EQ(r.metrics.at("crack.length"), "0.002");
  EXPECT_EQ(r.metrics.count("crack.initiation_time"), 0u);  // null: no crack started
  EXPECT_EQ(std::stod(r.metrics.at("field_rel_l2")), 0.034);
  EXPECT_EQ(r.metrics.at("dofs"), "1280");
  EXPECT_EQ(std::stod(r.metrics.at("probe.centre_y0.ux_rel_l2")), 0.02);
  EXPECT_EQ(r.metrics.count("probe.centre_y0.uy_rel_l2"), 0u);
  EXPECT_EQ(r.probes, (std::vector<std::string>{"centre_y0"}));
  EXPECT_EQ(summary_status(dir.path()), "completed");
  EXPECT_FALSE(read_case_outputs(dir / "nosuch", r));
  EXPECT_TRUE(r.metrics.empty());
  EXPECT_EQ(summary_status(dir / "nosuch"), "");
}

TEST(StudyResults, PlotDataLeavesOutWhatALogAxisCannotShow) {
  ScratchDir dir("study-plot");
  PlotRequest p;
  p.name = "p";
  p.title = "it's a title";
  p.log_y = true;
  PlotSeries s;
  s.label = "a";
  s.x = {3.0, 1.0, 2.0, 4.0};
  s.y = {0.3, 0.1, 0.0, NAN};
  p.series = {s};
  const std::string why = write_plot(dir.path(), p, find_gnuplot());
  const std::string dat = read_text(dir / "p.dat");
  // y = 0 and NaN are dropped, the rest sorted by x.
  EXPECT_CONTAINS(dat, "1.0 0.1 \"\"\n3.0 0.3 \"\"\n");
  EXPECT_NOT_CONTAINS(dat, "2.0 0.0");
  const std::string gp = read_text(dir / "p.gp");
  EXPECT_CONTAINS(gp, "set logscale y");
  EXPECT_CONTAINS(gp, "'it''s a title'");
  if (find_gnuplot().empty()) {
    EXPECT_EQ(why, "gnuplot is not installed");
  } else {
    EXPECT_EQ(why, "");
    EXPECT_TRUE(fs::exists(dir / "p.png"));
    EXPECT_FALSE(fs::exists(dir / "p.log"));
  }
  // Nothing to show: no files at all.
  PlotRequest empty;
  empty.name = "e";
  empty.log_x = true;
  PlotSeries z;
  z.x = {0.0, -1.0};
  z.y = {1.0, 2.0};
  empty.series = {z};
  EXPECT_EQ(write_plot(dir.path(), empty, find_gnuplot()), "no data points to plot");
  EXPECT_FALSE(fs::exists(dir / "e.dat"));
}

TEST(StudyResults, ContactSheetPlacesEachPictureInItsCell) {
  ScratchDir dir("study-sheet");
  RgbImage red(200, 100, {220, 0, 0}), blue(200, 100, {0, 0, 220});
  red.save_png(dir / "red.png");
  blue.save_png(dir / "blue.png");
  SheetLayout layout;
  layout.title = "two";
  layout.rows = 1;
  layout.columns = 3;
  layout.column_labels = {"a", "b", "c"};
  layout.cells = {{"red", dir / "red.png"}, {"missing", dir / "nosuch.png"}, {"blue", dir / "blue.png"}};
  layout.cell_width = 320;
  EXPECT_EQ(write_contact_sheet(dir / "sheet.png", layout), 2);

  vtkNew<vtkPNGReader> reader;
  reader->SetFileName((dir / "sheet.png").c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  EXPECT_GE(dims[0], 3 * layout.cell_width);
  // Every red pixel lies left of every blue one, and there are about as
  // many of each as a scaled-up 200 x 100 picture has (width 320).
  long reds = 0, blues = 0;
  int red_max_x = -1, blue_min_x = dims[0];
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < dims[0]; ++x) {
      const auto* p = static_cast<unsigned char*>(img->GetScalarPointer(x, y, 0));
      if (p[0] > 200 && p[1] < 30 && p[2] < 30) {
        ++reds;
        red_max_x = std::max(red_max_x, x);
      }
      if (p[2] > 200 && p[0] < 30 && p[1] < 30) {
        ++blues;
        blue_min_x = std::min(blue_min_x, x);
      }
    }
  }
  EXPECT_EQ(reds, 200 * 100);  // not enlarged: pictures are only ever scaled down
  EXPECT_EQ(blues, 200 * 100);
  EXPECT_LT(red_max_x, dims[0] / 3);
  EXPECT_GT(blue_min_x, 2 * dims[0] / 3 - 20);
}

// A run's damage.png is about 1050 pixels wide with 14-16 point text; at
// the old fixed 320-pixel thumbnails that text shrank to 5 points.  The
// sheet now keeps at least 0.6 of the picture (text of 8 points and more)
// and sizes its own labels to the thumbnail.
TEST(StudyResults, ContactSheetKeepsPictureTextLegible) {
  EXPECT_GE(sheet_cell_width(3, 1050), 0.6 * 1050 - 1);
  EXPECT_EQ(sheet_cell_width(3, 200), 320);        // small pictures: the floor
  EXPECT_LE(6 * sheet_cell_width(6, 1050), 3600);  // wide studies stay on one screen
  EXPECT_GT(sheet_label_size(630), sheet_label_size(320));

  ScratchDir dir("study-sheet-legible");
  RgbImage red(1000, 500, {220, 0, 0});
  red.save_png(dir / "red.png");
  SheetLayout layout;
  layout.title = "legible";
  layout.columns = 3;
  layout.cells = {{"#1 type=osb_cubic, grain_boundary_coefficient=0.5", dir / "red.png"}};
  EXPECT_EQ(write_contact_sheet(dir / "sheet.png", layout), 1);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName((dir / "sheet.png").c_str());
  reader->Update();
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  long reds = 0;
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < dims[0]; ++x) {
      const auto* p = static_cast<unsigned char*>(reader->GetOutput()->GetScalarPointer(x, y, 0));
      if (p[0] > 200 && p[1] < 30 && p[2] < 30) ++reds;
    }
  }
  // The thumbnail keeps at least 0.6 of each side (the cell's grey frame
  // covers its outermost pixels).
  EXPECT_GE(reds, static_cast<long>(0.6 * 1000 - 2) * static_cast<long>(0.6 * 500 - 2));
}

TEST(StudyResults, SheetLabelsWrapInsteadOfLosingTheirEnd) {
  const std::string label = "#12 type=osb_cubic, grain_boundary_coefficient=0.5, seed=7";
  const int width = 200, size = 14;
  const auto lines = wrap_label(label, width, size);
  ASSERT_GE(lines.size(), 2u);
  std::string joined;
  for (const auto& l : lines) {
    EXPECT_LE(RgbImage::text_width(l, size), width) << l;
    joined += l;
  }
  // Nothing lost but the spaces the breaks took.
  auto no_spaces = [](std::string s) {
    s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
    return s;
  };
  EXPECT_EQ(no_spaces(joined), no_spaces(label));
  std::size_t at = 0;
  for (std::size_t l = 0; l + 1 < lines.size(); ++l) {  // every break after a separator
    at = label.find(lines[l], at) + lines[l].size();
    const bool after_separator = std::string("_,=").find(lines[l].back()) != std::string::npos || label[at] == ' ';
    EXPECT_TRUE(after_separator) << lines[l];
  }
  // Beyond max_lines the last line is cut, visibly.
  const auto one = wrap_label(label, width, size, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].substr(one[0].size() - 3), "...");
}

}  // namespace
}  // namespace pdsim::test
