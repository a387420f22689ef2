#include "pdsim/study/study_schema.hpp"

namespace pdsim {

namespace {

Schema study_table() {
  Schema s;
  s.string("name").with_doc("the study's name (default: the file's stem)");
  s.string("description").with_doc("one line for the report");
  // Not make_required(): a missing scene is named with what it is for.
  s.string("scene").with_doc("the base scene, a path relative to the study file (required)");
  s.string("mode")
      .one_of({"run", "compare"}, "mode")
      .with_default(std::string("run"))
      .with_doc("run each case, or compare each with its reference solution");
  s.string("directory").with_doc("output directory (default: out/<name>, from the working directory)");
  s.string("color_by").with_doc("the varied key that colours the summary plots (default: the first)");
  s.integer("repeat")
      .at_least(1)
      .at_most(100)
      .with_default(std::int64_t{1})
      .with_doc("runs of every case: results from the last, wall time the median of all");
  return s;
}

Schema sheet_table() {
  Schema s;
  s.string("rows").with_doc("the varied key whose values lay out the rows");
  s.string("columns").with_doc("the varied key whose values lay out the columns");
  s.string("image").with_default(std::string("damage.png")).with_doc("the picture of each case on the sheet");
  return s;
}

Schema plot_entry() {
  Schema s;
  s.string("name").with_doc("file stem under plots/ (default: plot_<n>)");
  s.string("x").make_required().with_doc("the column on the x axis");
  s.string("y").make_required().with_doc("the column on the y axis");
  s.string("series").with_doc("a column whose values make one line each");
  s.string("title").with_doc("default: \"<y> against <x>\"");
  s.boolean("log_x").with_default(false).with_doc("logarithmic x axis");
  s.boolean("log_y").with_default(false).with_doc("logarithmic y axis");
  return s;
}

Schema file_schema() {
  Schema s;
  s.table("study", study_table()).with_doc("the base scene and the study's name");
  s.open_table("set").with_doc("scene keys fixed for every case");
  s.open_table("sweep").with_doc("scene keys, each an array of values: one axis of the product each");
  s.open_table_array("zip").with_doc("linked scene keys swept together");
  s.open_table_array("case").with_doc("explicit cases: a name, scene keys, their own sweep and zip");
  s.open_table_array("plot").with_doc("summary plots of the results");
  s.table("sheet", sheet_table()).with_doc("a contact sheet of one picture per case");
  return s;
}

}  // namespace

const Schema& study_file_schema() {
  static const Schema schema = file_schema();
  return schema;
}

const Schema& study_plot_schema() {
  static const Schema schema = plot_entry();
  return schema;
}

}  // namespace pdsim
