#pragma once
// The checks of a study file across its tables (docs/studies.md), made
// once every table is read and before the study is expanded: which source
// varies which key, and that color_by, plots and the sheet name columns
// the results will have.
#include <string>
#include <vector>

#include "pdsim/core/diagnostics.hpp"
#include "pdsim/params/params.hpp"
#include "pdsim/study/study.hpp"

namespace pdsim {

// A key is either fixed or varied, and varied by one source per case.
void check_key_sources(const Study& st, Diagnostics& diag);
// The key columns: the swept keys in file order, then those the cases set.
std::vector<std::string> varied_keys(const Study& st);
// st.keys set: color_by names a varied key; by default the first of them.
void check_color_by(const Params& study, Study& st, Diagnostics& diag);
// Plots name columns of the results; each gets a unique file name and a title.
void check_plots(Study& st, Diagnostics& diag);
// [sheet] rows and columns name keys the study varies.
void check_sheet_keys(const Study& st, Diagnostics& diag);

}  // namespace pdsim
