#pragma once
// The results of a study: one CaseResult per run, read from the run's own
// summary.json and compare.json (so a case run now and a case kept by
// --resume give the same row), and the table of results.csv / report.md.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pdsim/study/study.hpp"

namespace pdsim {

struct CaseResult {
  int index = 0;
  std::string name, folder;
  std::string status = "pending";  // completed | failed | interrupted
  std::string failure;             // failed: input | numerical | output | error
  std::string message;             // failed: the error message(s)
  bool resumed = false;            // kept from an earlier run (--resume)
  double case_seconds = 0.0;       // the whole case: loading, run, reference, outputs
  // Column -> value: numbers as format_real, booleans true / false; absent
  // where the run has no such value.
  std::map<std::string, std::string> metrics;
  std::vector<std::string> probes;  // probe names of compare.json, in order
};

// Fills `metrics` (and `probes`) from <dir>/summary.json and, when present,
// <dir>/compare.json.  Returns false when summary.json is missing or
// unreadable; does not touch status, failure or message.
bool read_case_outputs(const std::filesystem::path& dir, CaseResult& r);
// summary.json's "status" ("" when there is none).
std::string summary_status(const std::filesystem::path& dir);

struct ResultTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // cell texts, as in results.csv
  std::size_t key_begin = 0, key_end = 0;      // the key columns are [key_begin, key_end)
  int column(const std::string& name) const;   // -1 when absent
  // The cell as a number (nullopt when it is empty or not a number).
  std::optional<double> number(std::size_t row, const std::string& column) const;
  std::string cell(std::size_t row, const std::string& column) const;
};

// Columns: case, name, group (with [[case]] entries), the study's keys, status, wall_seconds, points,
// bonds, then iterations / converged / residual (statics), steps
// (dynamics), field_rel_l2, max_abs_error, probe.<name>.ux_rel_l2 /
// uy_rel_l2, reference_wall_seconds, dofs (compare mode), max_damage and
// crack.* (damage), folder, message.  A key cell is the case's value, or
// `base_values`' (the base scene's resolved value) when the case leaves the
// key alone; strings without their quotes.
ResultTable results_table(const Study& study, const std::vector<CaseResult>& results,
                          const std::map<std::string, std::string>& base_values);
std::string results_csv(const ResultTable& table);
// A markdown table without the folder and message columns; the name links
// to the case's folder, numbers have 4 significant digits.
std::string results_markdown(const ResultTable& table);

// A value as a table cell: strings without their quotes.
std::string value_cell(const std::string& toml_literal);

}  // namespace pdsim
