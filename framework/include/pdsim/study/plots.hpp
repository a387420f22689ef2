#pragma once
// Pictures of study reports: line plots drawn by gnuplot (the data and the
// script are written next to the PNG, so a plot can be redrawn or restyled
// by hand), and contact sheets of the cases' pictures (damage.png) drawn
// with the framework's raster.
#include <filesystem>
#include <string>
#include <vector>

namespace pdsim {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  std::vector<std::string> point_labels;  // optional, one per point (drawn next to it)
  bool lines = true;                      // join the points (in order of x)
  bool emphasis = false;                  // drawn larger, on top (e.g. a Pareto front)
};

struct PlotRequest {
  std::string name;  // file stem: <dir>/<name>.png, .dat, .gp
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  // Non-empty when x is categorical: point x values are indices into it.
  std::vector<std::string> x_categories;
  std::vector<PlotSeries> series;
};

// The gnuplot program: $PDSIM_GNUPLOT when set (empty or not executable:
// none), else `gnuplot` on PATH; "" when there is none.
std::string find_gnuplot();

// Writes <dir>/<name>.dat and <name>.gp and runs gnuplot on them (when
// `gnuplot` is not empty), which writes <name>.png (atomically).  Points that a log axis cannot show
// (<= 0) and non-finite ones are left out.  Returns "" on success, else why
// there is no picture (no data, gnuplot failed: its last output lines).
std::string write_plot(const std::filesystem::path& dir, const PlotRequest& request, const std::string& gnuplot);

// A grid of pictures with labels.
struct SheetCell {
  std::string label;
  std::filesystem::path image;  // a PNG; missing or unreadable: an empty box with the label
};
struct SheetLayout {
  std::string title;
  int rows = 1, columns = 1;
  std::vector<std::string> row_labels, column_labels;  // empty, or one per row / column
  std::string row_heading, column_heading;             // the keys the labels are values of
  std::vector<SheetCell> cells;                        // row-major, rows * columns (missing cells stay empty)
  int cell_width = 0;  // pixels of each thumbnail; 0: from the pictures (sheet_cell_width)
};
// Returns how many pictures it placed.  Throws OutputError.
int write_contact_sheet(const std::filesystem::path& path, const SheetLayout& layout);

// The thumbnail width for `columns` pictures at most `picture_width` wide:
// at least 0.6 of the picture, so that the text drawn inside it (titles,
// colour-bar numbers) stays legible, unless the sheet would pass 3600
// pixels; never below 320.
int sheet_cell_width(int columns, int picture_width);
// Text of the sheet is sized to the thumbnail: labels in points for a
// thumbnail `cell_width` pixels wide.
int sheet_label_size(int cell_width);
// `label` broken into lines of at most `width` pixels at `size`, after a
// space, '_', ',' or '=' where it can, at most `max_lines` lines (the last
// one cut with "..." only when even that is not enough).
std::vector<std::string> wrap_label(const std::string& label, int width, int size, int max_lines = 3);

}  // namespace pdsim
