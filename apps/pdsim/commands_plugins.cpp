// `pdsim plugins [NAME]`: what is loaded, and one plugin's parameters;
// `pdsim keys`: the framework's own scene sections, in the same layout.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/scene/scene_schema.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim::cli {

namespace {

void print_schema(const Schema& schema, const std::string& indent);

// The variant-selecting key (`shape`, `type`) first, then the common keys,
// then, for built-in variants (shapes, boundary types), each variant's own
// keys: a key that exists only for `type = "traction"` is listed under it.
void print_discriminator(const Discriminator& d, const std::string& indent) {
  std::string dflt = d.default_variant ? "default \"" + *d.default_variant + "\"" : "required";
  std::printf("%s%-26s %-16s %-12s %s\n", indent.c_str(), d.key.c_str(), "string", "-", dflt.c_str());
  std::string allowed;
  if (!d.plugin_kind.empty()) {
    allowed = "a registered " + d.plugin_kind + " plugin (pdsim plugins NAME for its keys)";
  } else {
    for (const auto& [name, variant] : d.variants) allowed += (allowed.empty() ? "one of: " : ", ") + name;
  }
  std::printf("%s%-26s allowed: %s\n", indent.c_str(), "", allowed.c_str());
  if (!d.doc.empty()) std::printf("%s%-26s %s\n", indent.c_str(), "", d.doc.c_str());
}

void print_variants(const Discriminator& d, const std::string& indent) {
  for (const auto& [name, variant] : d.variants) {
    if (variant.params().empty()) continue;
    std::printf("%s%s = \"%s\":\n", indent.c_str(), d.key.c_str(), name.c_str());
    print_schema(variant, indent + "    ");
  }
}

void print_schema(const Schema& schema, const std::string& indent) {
  const auto& disc = schema.discriminator();
  if (disc) print_discriminator(*disc, indent);
  for (const auto& p : schema.params()) {
    std::string dflt = p.required ? "required" : p.has_default() ? "default " + p.default_string() : "optional";
    std::printf("%s%-26s %-16s %-12s %s\n", indent.c_str(), p.name.c_str(), param_type_name(p.type),
                p.unit.empty() ? "-" : p.unit.c_str(), dflt.c_str());
    const std::string range = p.range_string();
    if (!range.empty()) std::printf("%s%-26s allowed: %s\n", indent.c_str(), "", range.c_str());
    if (!p.doc.empty()) std::printf("%s%-26s %s\n", indent.c_str(), "", p.doc.c_str());
    if (p.nested) print_schema(*p.nested, indent + "    ");
  }
  if (disc) print_variants(*disc, indent);
}

// Where `name` occurs among the framework's keys: as a key, a variant-selecting
// key or a built-in variant ("traction" is both a boundary type and a key).
void find_framework_name(const Schema& schema, const std::string& prefix, const std::string& name,
                         std::vector<std::string>& found) {
  const auto& disc = schema.discriminator();
  if (disc) {
    if (disc->key == name) found.push_back(prefix + disc->key);
    for (const auto& [variant_name, variant] : disc->variants) {
      if (variant_name == name) found.push_back(prefix + disc->key + " = \"" + variant_name + "\"");
      find_framework_name(variant, prefix, name, found);
    }
  }
  for (const auto& p : schema.params()) {
    if (p.name == name) found.push_back(prefix + p.name);
    if (p.nested) find_framework_name(*p.nested, prefix + p.name + ".", name, found);
  }
}

}  // namespace

int command_plugins(const Registry& registry, const Options& o) {
  if (o.args.empty()) {
    std::printf("%-19s %-18s %-36s %s\n", "KIND", "NAME", "LIBRARY", "DESCRIPTION");
    for (const auto* p : registry.all()) {
      const std::string lib = p->library ? p->library_path.filename().string() : "<built-in>";
      std::printf("%-19s %-18s %-36s %s\n", kind_name(p->descriptor.kind), p->descriptor.name.c_str(), lib.c_str(),
                  p->descriptor.description.c_str());
    }
    return kExitOk;
  }
  const std::string name = o.args.front();
  const auto found = registry.find_any(name);
  if (found.empty()) {
    std::vector<std::string> places;
    find_framework_name(scene_schema(), "", name, places);
    std::sort(places.begin(), places.end());
    places.erase(std::unique(places.begin(), places.end()), places.end());
    if (!places.empty()) {
      std::printf("'%s' is not a plugin: it belongs to the framework's own scene keys, as\n", name.c_str());
      for (const auto& place : places) std::printf("  %s\n", place.c_str());
      std::printf("Their types, units, defaults and meanings: pdsim keys\n");
      return kExitOk;
    }
    std::vector<std::string> names;
    for (const auto* p : registry.all()) names.push_back(p->descriptor.name);
    std::string msg = "no plugin named '" + name + "'";
    const std::string near = closest_match(name, names);
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    throw PluginError(msg + "; see pdsim plugins");
  }
  for (const auto* p : found) {
    std::printf("%s plugin '%s' (%s)\n  %s\n\n", kind_name(p->descriptor.kind), p->descriptor.name.c_str(),
                registry.describe_library(*p).c_str(), p->descriptor.description.c_str());
    if (p->descriptor.schema.params().empty()) {
      std::printf("  no parameters\n\n");
      continue;
    }
    std::printf("  %-26s %-16s %-12s %s\n", "KEY", "TYPE", "UNIT", "DEFAULT");
    print_schema(p->descriptor.schema, "  ");
    std::printf("\n");
  }
  return kExitOk;
}

int command_keys() {
  std::printf(
      "Scene keys of the framework (the sections that select a plugin by `type` take that\n"
      "plugin's parameters as well: pdsim plugins NAME)\n\n");
  std::printf("  %-26s %-16s %-12s %s\n", "KEY", "TYPE", "UNIT", "DEFAULT");
  print_schema(scene_schema(), "  ");
  return kExitOk;
}

}  // namespace pdsim::cli
