#include "pipeline/config_edits.hpp"

#include "pipeline/input_wiring.hpp"

#include <sstream>

namespace aolab {
namespace {

const PassConfig* find_pass(const PipelineConfig& config, const std::string& name) {
  const int index = config.pass_index(name);
  return index < 0 ? nullptr : &config.passes[static_cast<std::size_t>(index)];
}

std::string listed(const std::vector<double>& values) {
  std::ostringstream text;
  for (std::size_t i = 0; i < values.size(); ++i) text << (i ? ", " : "") << values[i];
  return values.size() == 1 ? text.str() : "[" + text.str() + "]";
}

bool same_camera(const CameraConfig& a, const CameraConfig& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.fov_y_deg == b.fov_y_deg && a.near == b.near &&
         a.far == b.far && a.jitter_px == b.jitter_px;
}

bool same_base(const std::optional<BaseConfig>& a, const std::optional<BaseConfig>& b) {
  if (!a || !b) return !a && !b;
  return a->plugin == b->plugin && a->params.values == b->params.values;
}

bool same_pass(const PassConfig& a, const PassConfig& b) {
  if (a.plugin != b.plugin || a.params.values != b.params.values || !same_base(a.base, b.base) ||
      a.foveation != b.foveation || a.scale.factor != b.scale.factor || a.inputs.size() != b.inputs.size())
    return false;
  for (std::size_t i = 0; i < a.inputs.size(); ++i)
    if (a.inputs[i].slot != b.inputs[i].slot || a.inputs[i].pass != b.inputs[i].pass ||
        a.inputs[i].output != b.inputs[i].output)
      return false;
  return true;
}

// Each value `edited` changed from `loaded` goes into `reread`, where the file kept loaded's value.
void carry_params(const ParamValues& loaded, const ParamValues& edited, ParamValues& reread, const std::string& prefix,
                  std::vector<std::string>& dropped) {
  for (std::uint32_t i = 0; i < reread.plugin->param_count; ++i) {
    const std::string id = reread.plugin->params[i].id;
    if (!loaded.has(id) || !edited.has(id)) continue;
    const std::vector<double>& before = loaded.values[static_cast<std::size_t>(loaded.index_of(id))];
    const std::vector<double>& mine = edited.values[static_cast<std::size_t>(edited.index_of(id))];
    if (mine == before) continue;
    if (reread.values[i] == before)
      reread.values[i] = mine;
    else
      dropped.push_back(prefix + id + " (the file now says " + listed(reread.values[i]) + ")");
  }
}

void carry_pass(const PassConfig& loaded, const PassConfig& edited, PassConfig& reread,
                std::vector<std::string>& dropped) {
  const bool switched = edited.plugin != loaded.plugin || (edited.base && loaded.base && edited.base->plugin != loaded.base->plugin);
  if (switched) {
    if (same_pass(reread, loaded))
      reread = edited;
    else
      dropped.push_back(reread.name + ": the switch to " + edited.plugin + " (the file changed the pass)");
    return;
  }
  if (reread.plugin != loaded.plugin) {
    if (!same_pass(edited, loaded)) dropped.push_back(reread.name + ": its edits (the file now runs " + reread.plugin + ")");
    return;
  }
  carry_params(loaded.params, edited.params, reread.params, reread.name + ".", dropped);
  if (reread.base && loaded.base && edited.base && reread.base->plugin == loaded.base->plugin)
    carry_params(loaded.base->params, edited.base->params, reread.base->params, reread.name + ".base.", dropped);
}

}  // namespace

CarriedEdits carry_edits(const PipelineConfig& loaded, const PipelineConfig& edited, PipelineConfig reread) {
  CarriedEdits carried;
  std::vector<std::string>& dropped = carried.dropped;
  for (PassConfig& pass : reread.passes) {
    const PassConfig* before = find_pass(loaded, pass.name);
    const PassConfig* mine = find_pass(edited, pass.name);
    if (before && mine) carry_pass(*before, *mine, pass, dropped);
  }
  if (!same_camera(edited.camera, loaded.camera)) {
    if (same_camera(reread.camera, loaded.camera))
      reread.camera = edited.camera;
    else
      dropped.push_back("camera (the file moved it)");
  }
  if (edited.width != loaded.width || edited.height != loaded.height) {
    if (reread.width == loaded.width && reread.height == loaded.height) {
      reread.width = edited.width;
      reread.height = edited.height;
    } else {
      dropped.push_back("output size (the file now says " + std::to_string(reread.width) + "x" +
                        std::to_string(reread.height) + ")");
    }
  }
  if (edited.scene != loaded.scene) {
    if (reread.scene == loaded.scene)
      reread.scene = edited.scene;
    else
      dropped.push_back("scene (the file now says " + reread.scene + ")");
  }
  check_wiring(reread);
  carried.config = std::move(reread);
  return carried;
}

}  // namespace aolab
