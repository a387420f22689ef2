#pragma once
// Expansion of a checked study into its runs (docs/studies.md): every case
// (or the base scene alone) times the product of the axes, the last axis
// fastest, each run with its name and folder.
#include <cstddef>
#include <string>

#include "pdsim/core/diagnostics.hpp"
#include "pdsim/study/study.hpp"

namespace pdsim {

// Letters, digits and . _ - + = survive in folder names; runs of anything
// else become one '-'.
std::string file_word(const std::string& s, std::size_t max_length = 64);

// Fills st.cases.  Throws InputError when the study expands to more than
// kMaxStudyCases runs.
void expand_study(Study& st);

// With [sheet] rows and columns: no two cases may fall in one cell.
void check_sheet_cells(const Study& st, Diagnostics& diag);

}  // namespace pdsim
