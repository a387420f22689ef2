#include "pdsim/scene/overrides.hpp"

#include <cctype>

#include "pdsim/scene/toml_text.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace {

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

constexpr const char* kUnsetPrefix = "--unset ";

SourcePos override_pos(const Override& o) {
  SourcePos p;
  p.file = o.unset ? o.text : "--set '" + o.text + "'";
  return p;
}

// Parses the override's value into a one-key table {v = VALUE} whose node
// carries the override text as its source, so later messages can name it.
bool parse_value(const Override& o, toml::table& holder, Diagnostics& diag) {
  const std::string source = "--set '" + o.text + "'";
  try {
    holder = toml::parse("v = " + o.value, source);
    return true;
  } catch (const toml::parse_error&) {
  }
  const char first = o.value.empty() ? '\0' : o.value.front();
  if (first == '[' || first == '{' || first == '"' || first == '\'') {
    diag.error(override_pos(o), "value '" + o.value + "' of '" + o.key + "' is not a valid TOML value");
    return false;
  }
  // A bare word: take it as a string (material.type=bb_cubic).
  try {
    holder = toml::parse("v = " + quote_toml_string(o.value), source);
    return true;
  } catch (const toml::parse_error& e) {
    diag.error(override_pos(o),
               "value '" + o.value + "' of '" + o.key + "' could not be read: " + std::string(e.description()));
    return false;
  }
}

std::vector<std::string> entry_names(const toml::array& arr) {
  std::vector<std::string> names;
  for (const auto& e : arr) {
    if (const auto* t = e.as_table()) {
      if (const auto* n = t->get("name"); n && n->is_string()) names.push_back(*n->value<std::string>());
    }
  }
  return names;
}

// Walks the dotted key of `o` down to the table that holds (or is to hold)
// its last segment, creating missing tables located at `created` (the set
// value) when it is given.  An array of
// tables is entered through the `name` of an entry; with `entry`, a key
// that ends at such a name returns the array and the entry's index instead.
struct Target {
  toml::table* table = nullptr;  // holds the last segment
  toml::array* array = nullptr;  // or: the array whose entry `index` the key names
  std::size_t index = 0;
  std::string last;
};

bool walk(toml::table& scene, const Override& o, const toml::node* created, Target& out, Diagnostics& diag) {
  const auto parts = split_key(o.key);
  toml::table* cur = &scene;
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& seg = parts[i];
    walked = walked.empty() ? seg : walked + "." + seg;
    if (i + 1 == parts.size()) {
      out.table = cur;
      out.last = seg;
      return true;
    }
    toml::node* child = cur->get(seg);
    if (!child) {
      if (!created) {
        diag.error(override_pos(o), "the scene has no '" + walked + "', so '" + o.key + "' cannot be unset");
        return false;
      }
      // A table the override creates is located at the override too, so a
      // misspelt section (--set materail.C11=...) is not blamed on the file.
      cur->insert_or_assign(toml::key(seg, created->source()), toml::table{});
      cur = cur->get(seg)->as_table();
      continue;
    }
    if (auto* t = child->as_table()) {
      cur = t;
      continue;
    }
    if (auto* arr = child->as_array(); arr && arr->is_array_of_tables()) {
      // The next segment names one entry ([[boundary]] name = "pull").
      const std::string& name = parts[i + 1];
      toml::table* found = nullptr;
      std::size_t index = 0;
      for (std::size_t e = 0; e < arr->size(); ++e) {
        auto* t = (*arr)[e].as_table();
        if (const auto* n = t->get("name"); n && n->value<std::string>() == name) {
          found = t;
          index = e;
        }
      }
      if (!found) {
        const auto names = entry_names(*arr);
        diag.error(override_pos(o), "no entry of [[" + walked + "]] is named '" + name + "'" +
                                        (names.empty() ? std::string(" (its entries have no names)")
                                                       : " (names: " + join(names, ", ") + ")"));
        return false;
      }
      if (i + 2 == parts.size()) {
        if (o.unset) {
          out.array = arr;
          out.index = index;
          return true;
        }
        diag.error(override_pos(o), "'" + o.key + "' names a whole [[" + walked + "]] entry; set one of its keys");
        return false;
      }
      cur = found;
      walked += "." + name;
      ++i;
      continue;
    }
    diag.error(override_pos(o),
               "'" + walked + "' is a value, not a table, so '" + o.key + "' cannot be " + (o.unset ? "unset" : "set"));
    return false;
  }
  return false;
}

void apply_one(toml::table& scene, const Override& o, Diagnostics& diag) {
  toml::table holder;
  if (!parse_value(o, holder, diag)) return;
  toml::node& value = *holder.get("v");
  Target target;
  if (!walk(scene, o, &value, target, diag)) return;
  // The key carries the override as its source too, so an unknown key set
  // by --set is reported at the override, not at the scene file.
  const toml::key located(target.last, value.source());
  value.visit([&](auto&& v) { target.table->insert_or_assign(located, std::move(v)); });
}

void unset_one(toml::table& scene, const Override& o, Diagnostics& diag) {
  Target target;
  if (!walk(scene, o, nullptr, target, diag)) return;
  if (target.array) {
    target.array->erase(target.array->begin() + static_cast<std::ptrdiff_t>(target.index));
    return;
  }
  if (!target.table->contains(target.last)) {
    diag.error(override_pos(o), "the scene has no key '" + o.key + "' to unset");
    return;
  }
  target.table->erase(target.last);
}

bool dotted_key_is_valid(const std::string& key, const SourcePos& pos, Diagnostics& diag) {
  for (const auto& seg : split_key(key)) {
    if (!is_bare_key(seg)) {
      diag.error(pos, "'" + key + "' is not a dotted key (letters, digits, '_' and '-' between dots)");
      return false;
    }
  }
  return true;
}

}  // namespace

std::string unset_override(const std::string& key) {
  return kUnsetPrefix + key;
}

bool parse_override(const std::string& text, Override& out, Diagnostics& diag) {
  const std::size_t eq = text.find('=');
  SourcePos pos;
  pos.file = "--set '" + text + "'";
  if (text.rfind(kUnsetPrefix, 0) == 0) {
    out.text = text;
    out.key = text.substr(std::string(kUnsetPrefix).size());
    out.value.clear();
    out.unset = true;
    pos.file = text;
    return dotted_key_is_valid(out.key, pos, diag);
  }
  if (eq == std::string::npos) {
    diag.error(pos, "expected KEY=VALUE");
    return false;
  }
  out.text = text;
  out.key = text.substr(0, eq);
  out.value = text.substr(eq + 1);
  // Trim spaces around the key and the value.
  auto trim = [](std::string& s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(s.begin());
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  };
  trim(out.key);
  trim(out.value);
  if (!dotted_key_is_valid(out.key, pos, diag)) return false;
  if (out.value.empty()) {
    diag.error(pos, "no value given for '" + out.key + "'");
    return false;
  }
  return true;
}

void apply_overrides(toml::table& scene, const std::vector<Override>& overrides, Diagnostics& diag) {
  for (const auto& o : overrides) {
    if (o.unset) unset_one(scene, o, diag);
  }
  for (const auto& o : overrides) {
    if (!o.unset) apply_one(scene, o, diag);
  }
}

}  // namespace pdsim
