#include "pdsim/study/timing.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "pdsim/util/format.hpp"

namespace pdsim {

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

namespace {

bool completed(const ResultTable& t, std::size_t r) {
  return t.cell(r, "status") == "completed";
}

std::string case_label(const ResultTable& t, std::size_t r) {
  return t.cell(r, "case") + " (" + t.cell(r, "name") + ")";
}

}  // namespace

std::vector<std::string> timing_notes(const ResultTable& t) {
  struct Range {
    std::size_t row;
    double lo, hi, mid;
  };
  std::vector<Range> ranges;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto w = t.number(r, "wall_seconds");
    if (!completed(t, r) || !w) continue;
    const double lo = t.number(r, "wall_seconds_min").value_or(*w), hi = t.number(r, "wall_seconds_max").value_or(*w);
    ranges.push_back({r, lo, hi, *w});
  }
  std::vector<std::string> notes;
  for (std::size_t a = 0; a < ranges.size(); ++a) {
    for (std::size_t b = a + 1; b < ranges.size(); ++b) {
      const Range &x = ranges[a], &y = ranges[b];
      if (std::max(x.mid, y.mid) >= kNoiseSeconds) continue;
      if (x.hi < y.lo || y.hi < x.lo) continue;
      notes.push_back("cases " + case_label(t, x.row) + " and " + case_label(t, y.row) + " take " +
                      format_sig(x.mid, 3) + " s and " + format_sig(y.mid, 3) + " s, under " +
                      format_sig(kNoiseSeconds, 2) + " s with overlapping ranges: neither is faster");
    }
  }
  return notes;
}

std::vector<std::string> identical_result_notes(const ResultTable& t) {
  static const char* const kResults[] = {"field_rel_l2", "max_abs_error", "discretisation_rel_l2",
                                         "max_damage",   "crack.length",  "crack.initiation_time"};
  auto same = [&](std::size_t a, std::size_t b) {
    int compared = 0;
    for (const char* k : kResults) {
      const auto x = t.number(a, k), y = t.number(b, k);
      if (!x && !y) continue;
      if (!x || !y) return false;
      if (std::abs(*x - *y) > 1e-9 * std::max(std::abs(*x), std::abs(*y))) return false;
      ++compared;
    }
    return compared > 0 && (t.column("field_rel_l2") >= 0 || t.number(a, "max_damage").value_or(0.0) > 0.0);
  };
  std::vector<std::string> notes;
  for (std::size_t a = 0; a < t.rows.size(); ++a) {
    if (!completed(t, a)) continue;
    for (std::size_t b = a + 1; b < t.rows.size(); ++b) {
      if (!completed(t, b) || !same(a, b)) continue;
      std::string what = t.column("field_rel_l2") >= 0 ? "field_rel_l2 " + t.cell(a, "field_rel_l2")
                                                       : "max_damage " + t.cell(a, "max_damage");
      notes.push_back("cases " + case_label(t, a) + " and " + case_label(t, b) + " give identical results (" + what +
                      "): they are the same model here, and their lines in the plots lie on top of each other");
    }
  }
  return notes;
}

}  // namespace pdsim
