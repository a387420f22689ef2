#pragma once
// Params over TOML tables, for the scene loader and tests: the one header of
// the params layer that names toml++ (plugins never include it; the SDK does
// not install it).
#include <string>

#include <toml++/toml.h>

#include "pdsim/params/params.hpp"

namespace pdsim {

// `table` holds the validated values (defaults filled in); `source` is the
// same table as parsed, for line and column.  `path` is the dotted path of
// the table ("material", "boundary.pull"); `file` names the scene file.
Params params_from_toml(const toml::table* table, const toml::table* source, std::string path, std::string file);

SourcePos source_of(const toml::node& node, const std::string& fallback_file);

}  // namespace pdsim
