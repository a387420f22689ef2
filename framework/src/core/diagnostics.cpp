#include "pdsim/core/diagnostics.hpp"

#include "pdsim/core/errors.hpp"

namespace pdsim {

std::string SourcePos::str() const {
  if (from_override()) return file;
  if (file.empty()) return "<defaults>";
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::vector<std::string> Diagnostics::error_strings() const {
  std::vector<std::string> out;
  out.reserve(errors_.size());
  for (const auto& d : errors_) out.push_back(d.str());
  return out;
}

void Diagnostics::throw_if_errors() const {
  if (has_errors()) throw InputError(error_strings());
}

}  // namespace pdsim
