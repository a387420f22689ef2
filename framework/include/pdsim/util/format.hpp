#pragma once
// Small text helpers shared by messages, CSV and JSON writers.
#include <string>
#include <vector>

namespace pdsim {

// Shortest decimal form that reads back to the same double ("1e-08", "0.25").
std::string format_real(double v);
// Fixed significant digits, for human-facing messages ("2.41e+10").
std::string format_sig(double v, int digits = 4);
std::string join(const std::vector<std::string>& parts, const std::string& sep);
// Edit distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
// Closest candidate within a small edit distance, or "" if none is close.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);
// Human duration: "42 s", "3 min 20 s", "1 h 05 min".
std::string format_duration(double seconds);

}  // namespace pdsim
