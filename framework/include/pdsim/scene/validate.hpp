#pragma once
// Schema validation of a parsed scene: unknown keys (with a suggestion),
// wrong types, out-of-range values, missing required keys and unknown plugin
// types, each with file:line:column and the dotted key.  All problems are
// collected; the result carries every default filled in.
#include <string>

#include <toml++/toml.h>

#include "pdsim/core/diagnostics.hpp"
#include "pdsim/params/schema.hpp"

namespace pdsim {

class Registry;

toml::table validate_table(const toml::table& input, const Schema& schema, const std::string& path,
                           const std::string& file, const Registry& registry, Diagnostics& diag);

}  // namespace pdsim
