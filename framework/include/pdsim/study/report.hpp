#pragma once
// report.md of a study, with its plots (plots/*.png by gnuplot) and the
// contact sheet of the cases' pictures.
#include <string>

#include "pdsim/study/plots.hpp"
#include "pdsim/study/results.hpp"
#include "pdsim/study/runner.hpp"

namespace pdsim {

struct ReportInputs {
  const Study& study;
  const ResultTable& table;
  const StudyOptions& options;
  std::string gnuplot;  // "" when there is none
  double wall_seconds = 0.0;
};

// The plots a study's report has: those it declares ([[plot]]), then, in
// compare mode, field_rel_l2 against wall time (with the Pareto front) and
// against each numeric key the study varies.
std::vector<PlotRequest> report_plots(const Study& study, const ResultTable& table);

// Draws the plots and the sheet, writes report.md (atomically); reads the
// outcome's results and fills its plots, sheet and notes.
void write_report(const ReportInputs& in, StudyOutcome& outcome);

}  // namespace pdsim
