// `pdsim plugins [NAME]`: what is loaded, and one plugin's parameters;
// `pdsim keys`: the framework's own scene sections, in the same layout.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/scene/scene_schema.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim::cli {

namespace {

void print_schema(const Schema& schema, const std::string& indent) {
  for (const auto& p : schema.params()) {
    std::string dflt = p.required ? "required" : p.has_default() ? "default " + p.default_string() : "optional";
    std::printf("%s%-26s %-16s %-12s %s\n", indent.c_str(), p.name.c_str(), param_type_name(p.type),
                p.unit.empty() ? "-" : p.unit.c_str(), dflt.c_str());
    const std::string range = p.range_string();
    if (!range.empty()) std::printf("%s%-26s allowed: %s\n", indent.c_str(), "", range.c_str());
    if (!p.doc.empty()) std::printf("%s%-26s %s\n", indent.c_str(), "", p.doc.c_str());
    if (p.nested) print_schema(*p.nested, indent + "    ");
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
  std::printf("Scene keys of the framework (the sections that select a plugin by `type` take that\n"
              "plugin's parameters as well: pdsim plugins NAME)\n\n");
  std::printf("  %-26s %-16s %-12s %s\n", "KEY", "TYPE", "UNIT", "DEFAULT");
  print_schema(scene_schema(), "  ");
  return kExitOk;
}

}  // namespace pdsim::cli
