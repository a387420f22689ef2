#pragma once
// `--set KEY=VALUE` overrides (docs/scenes.md "Program").  KEY is the dotted path
// of any scene key; an array of tables is addressed by the `name` of an entry
// (boundary.pull.traction=[1e8,0]).  VALUE is a TOML value; a bare word that
// is not valid TOML is taken as a string (material.type=bb_cubic).
// `--unset KEY` removes a key, a table or a named array entry from the scene
// (its text is "--unset KEY" in the same list); every unset is applied
// before every set, so --unset material.C11 --set material.C11=1e11 sets it.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "pdsim/core/diagnostics.hpp"

namespace pdsim {

struct Override {
  std::string key;     // dotted path
  std::string value;   // TOML literal or bare word
  std::string text;    // as given, "KEY=VALUE", for messages
  bool unset = false;  // "--unset KEY": remove the key
};

// The text of an unset in an override list: "--unset KEY".
std::string unset_override(const std::string& key);

// Parses "KEY=VALUE" or "--unset KEY"; records a problem in diag if it is malformed.
bool parse_override(const std::string& text, Override& out, Diagnostics& diag);
// Applies the overrides to the parsed scene.  Problems (no such array entry,
// setting a key inside a non-table, ...) go to diag.
void apply_overrides(toml::table& scene, const std::vector<Override>& overrides, Diagnostics& diag);

}  // namespace pdsim
