#pragma once
// A loaded scene: parsed, overridden, validated against the framework's and
// the plugins' schemas, and cross-checked.  Loading collects every problem
// and throws one InputError carrying all of them.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "pdsim/params/toml_params.hpp"
#include "pdsim/plugin/scene_context.hpp"
#include "pdsim/scene/boundary_spec.hpp"

namespace pdsim {

class Registry;

class Scene {
 public:
  Scene() = default;
  // The typed specs hold views into this scene's nested tables, which a
  // move keeps in place and a copy would not.
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  Scene(Scene&& other) noexcept = default;
  Scene& operator=(Scene&& other) noexcept = default;

  const std::string& file() const { return file_; }
  Params root() const { return params_from_toml(&resolved_, &parsed_, "", file_); }
  Params section(const std::string& name) const { return root().table(name); }
  bool has(const std::string& name) const { return resolved_.contains(name); }
  const SceneContext& context() const { return context_; }
  // [[boundary]] and [[damage.no_fail]], typed (scene/boundary_spec.hpp).
  const std::vector<BoundarySpec>& boundaries() const { return specs_.boundaries; }
  const std::vector<NoFailSpec>& no_fail_zones() const { return specs_.no_fail; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  const toml::table& resolved() const { return resolved_; }
  // The resolved scene as TOML text (resolved.toml).
  std::string resolved_text() const;

  friend Scene load_scene(const std::string&, const std::vector<std::string>&, const Registry&);
  friend Scene load_scene_text(const std::string&, const std::string&, const std::vector<std::string>&,
                               const Registry&);

 private:
  void finish(const Registry& registry);
  std::string file_;
  toml::table parsed_;
  toml::table resolved_;
  SceneContext context_;
  SceneSpecs specs_;
  std::vector<std::string> warnings_;
};

// Reads, overrides and validates a scene file.  Throws InputError.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides, const Registry& registry);
// The same from text (tests, fuzzing); `name` stands in for the file name.
Scene load_scene_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                      const Registry& registry);

}  // namespace pdsim
