#pragma once
// TOML text helpers shared by scene files, --set overrides and study files:
// parsing with the error placed at file:line:column, and writing keys and
// strings back as TOML.
#include <string>

#include <toml++/toml.h>

namespace pdsim {

// Parses TOML text; a syntax error is an InputError at NAME:line:column.
toml::table parse_toml_text(const std::string& text, const std::string& name);

// Whether a key segment may be written without quotes (A-Z a-z 0-9 _ -).
bool is_bare_key(const std::string& key);

// A TOML basic string: quotes, backslashes and control characters escaped.
std::string quote_toml_string(const std::string& s);

}  // namespace pdsim
