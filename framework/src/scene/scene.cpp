#include "pdsim/scene/scene.hpp"

#include <sstream>

#include "pdsim/core/errors.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/scene/input_file.hpp"
#include "pdsim/scene/overrides.hpp"
#include "pdsim/scene/scene_checks.hpp"
#include "pdsim/scene/scene_schema.hpp"
#include "pdsim/scene/toml_text.hpp"
#include "pdsim/scene/validate.hpp"

namespace pdsim {

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides, const Registry& registry) {
  return load_scene_text(read_input_file(path, "scene file"), path, overrides, registry);
}

Scene load_scene_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                      const Registry& registry) {
  Scene scene;
  scene.file_ = name;
  scene.parsed_ = parse_toml_text(text, name);

  Diagnostics diag;
  std::vector<Override> parsed_overrides;
  for (const auto& o : overrides) {
    Override ov;
    if (parse_override(o, ov, diag)) parsed_overrides.push_back(ov);
  }
  apply_overrides(scene.parsed_, parsed_overrides, diag);
  scene.resolved_ = validate_table(scene.parsed_, scene_schema(), "", name, registry, diag);
  diag.throw_if_errors();

  scene.finish(registry);
  return scene;
}

void Scene::finish(const Registry& registry) {
  context_ = make_scene_context(root(), file_);
  Diagnostics diag;
  specs_ = check_scene(root(), context_, registry, diag);
  diag.throw_if_errors();
  warnings_ = diag.warnings();
}

std::string Scene::resolved_text() const {
  std::ostringstream os;
  os << "# Resolved scene: " << file_ << " with defaults and overrides applied.\n";
  os << toml::toml_formatter(resolved_) << "\n";
  return os.str();
}

}  // namespace pdsim
