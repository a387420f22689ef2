#include "study_expand.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include "pdsim/core/errors.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace {

// The last segment of a dotted key, for case names.
std::string leaf_word(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// A value as a word: strings without their quotes.
std::string value_word(const std::string& literal) {
  if (literal.size() >= 2 && literal.front() == '"' && literal.back() == '"')
    return literal.substr(1, literal.size() - 2);
  return literal;
}

}  // namespace

std::string file_word(const std::string& s, std::size_t max_length) {
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '.' || c == '_' || c == '-' || c == '+' || c == '=') {
      out.push_back(static_cast<char>(c));
    } else if (!out.empty() && out.back() != '-') {
      out.push_back('-');
    }
  }
  while (!out.empty() && (out.back() == '-' || out.back() == '.')) out.pop_back();
  while (!out.empty() && (out.front() == '-' || out.front() == '.')) out.erase(out.begin());
  if (out.size() > max_length) out.resize(max_length);
  while (!out.empty() && (out.back() == '-' || out.back() == '.')) out.pop_back();
  return out;
}

namespace {

// The name of a case: its own, or else its keys' values, then the values
// of its swept keys.
std::string case_name(const StudyCaseSpec& spec, const std::vector<const std::vector<StudySetting>*>& combo) {
  std::vector<std::string> parts;
  if (!spec.name.empty()) {
    parts.push_back(spec.name);
  } else {
    for (const auto& s : spec.settings) parts.push_back(leaf_word(s.key) + "=" + value_word(s.value));
  }
  for (const auto* point : combo) {
    for (const auto& s : *point) parts.push_back(leaf_word(s.key) + "=" + value_word(s.value));
  }
  std::string name = file_word(join(parts, "_"));
  return name.empty() ? std::string("base") : name;
}

// The next point of the product (an odometer, the last axis fastest);
// false after the last.
bool next_combination(std::vector<std::size_t>& at, const std::vector<const StudyAxis*>& axes) {
  for (std::size_t i = axes.size(); i-- > 0;) {
    if (++at[i] < axes[i]->points.size()) return true;
    at[i] = 0;
  }
  return false;
}

}  // namespace

void expand_study(Study& st) {
  std::vector<StudyCaseSpec> specs = st.case_specs;
  if (specs.empty()) specs.emplace_back();
  double total = 0.0;
  for (const auto& spec : specs) {
    double n = 1.0;
    for (const auto& a : st.axes) n *= static_cast<double>(a.points.size());
    for (const auto& a : spec.axes) n *= static_cast<double>(a.points.size());
    total += n;
  }
  if (total > static_cast<double>(kMaxStudyCases)) {
    throw InputError(st.file + ": the study expands to " + format_sig(total, 6) + " runs, more than " +
                     std::to_string(kMaxStudyCases) + "; split it into smaller studies");
  }
  const std::size_t digits = std::max<std::size_t>(3, std::to_string(static_cast<long>(total)).size());
  for (std::size_t si = 0; si < specs.size(); ++si) {
    const StudyCaseSpec& spec = specs[si];
    std::string group;
    if (!st.case_specs.empty()) group = spec.name.empty() ? "case " + std::to_string(si + 1) : spec.name;
    std::vector<const StudyAxis*> axes;
    for (const auto& a : st.axes) axes.push_back(&a);
    for (const auto& a : spec.axes) axes.push_back(&a);
    std::vector<std::size_t> at(axes.size(), 0);
    do {
      StudyCase c;
      c.index = static_cast<int>(st.cases.size()) + 1;
      std::vector<const std::vector<StudySetting>*> combo;
      for (std::size_t i = 0; i < axes.size(); ++i) combo.push_back(&axes[i]->points[at[i]]);
      c.settings = st.fixed;
      for (const auto& s : spec.settings) {
        c.settings.push_back(s);
        if (!s.unset) c.values.emplace_back(s.key, s.value);
      }
      for (const auto* point : combo) {
        for (const auto& s : *point) {
          c.settings.push_back(s);
          c.values.emplace_back(s.key, s.value);
        }
      }
      c.name = case_name(spec, combo);
      c.group = group;
      c.repeat = spec.repeat > 0 ? spec.repeat : st.repeat;
      std::string number = std::to_string(c.index);
      if (number.size() < digits) number.insert(0, digits - number.size(), '0');
      c.folder = "cases/" + number + "_" + c.name;
      st.cases.push_back(std::move(c));
    } while (next_combination(at, axes));
  }
}

void check_sheet_cells(const Study& st, Diagnostics& diag) {
  if (!st.sheet.requested || st.sheet.rows.empty() || st.sheet.columns.empty()) return;
  std::map<std::pair<std::string, std::string>, const StudyCase*> cells;
  for (const auto& c : st.cases) {
    const auto cell = std::make_pair(c.value_of(st.sheet.rows), c.value_of(st.sheet.columns));
    const auto [it, fresh] = cells.emplace(cell, &c);
    if (!fresh) {
      diag.error(st.sheet.where, "[sheet]: cases " + it->second->folder + " and " + c.folder +
                                     " fall in the same cell (" + st.sheet.rows + " = " + cell.first + ", " +
                                     st.sheet.columns + " = " + cell.second +
                                     "); lay the sheet out by keys that tell every case apart");
      break;
    }
  }
}

}  // namespace pdsim
