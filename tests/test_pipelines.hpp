// The pipelines and camera views the tests share: a G-buffer and one AO pass, and the views of the
// analytic and built-in scenes that the techniques' tests look through.
#pragma once

#include <string>

namespace aolab::test {

inline const std::string kGBufferInputs = "{depth: gbuffer.depth, normal: gbuffer.normal}";

// A G-buffer and one AO pass named `ao` of `plugin` with `params` (YAML), at 96x72 by default.
inline std::string ao_pipeline(const std::string& plugin, const std::string& scene, const std::string& camera,
                               const std::string& params = "{}", int width = 96, int height = 72,
                               const std::string& inputs = kGBufferInputs) {
  return "output: {width: " + std::to_string(width) + ", height: " + std::to_string(height) + "}\nscene: " + scene +
         "\ncamera: " + camera + "\npasses:\n  - {name: gbuffer, plugin: gbuffer}\n  - {name: ao, plugin: " + plugin +
         ", params: " + params + ", inputs: " + inputs + "}\n";
}

// The default scene at 80x48 from its config camera, up to its G-buffer: the renderer's tests add
// their passes after it.
inline const std::string kDefaultSceneGBuffer =
    "output: {width: 80, height: 48}\n"
    "scene: default\n"
    "camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50}\n"
    "passes:\n"
    "  - {name: gbuffer, plugin: gbuffer}\n";
inline const std::string kAlchemyPass =
    "  - {name: ao, plugin: alchemy, inputs: {depth: gbuffer.depth, normal: gbuffer.normal}}\n";

// The reference's views of the analytic scenes (tests/reference_test.cpp).
inline const std::string kCornerView = "{eye: [0, 2.2, 2.6], target: [0, 0, 0.9], fov_y_deg: 60}";
inline const std::string kSphereView = "{eye: [0, 4, 3], target: [0, 0.5, 0], fov_y_deg: 60}";
inline const std::string kTopDown = "{eye: [0, 6, 0], target: [0, 0, 0], up: [0, 0, -1], fov_y_deg: 60}";
inline const std::string kOblique = "{eye: [0, 3, 8], target: [0, 0, 2], fov_y_deg: 60}";
// The corner from the front, low; the box from the front and from a corner; the study scenes with sky.
inline const std::string kCornerFront = "{eye: [0, 1.5, 4], target: [0, 0.5, 0], fov_y_deg: 50}";
inline const std::string kBoxView = "{eye: [0, 2.5, 4], target: [0, 0.3, 0], fov_y_deg: 50}";
inline const std::string kBoxCorner = "{eye: [2.5, 1.8, 3], target: [0, 0.4, 0], fov_y_deg: 50}";
inline const std::string kWithSky = "{eye: [5.5, 1.5, 6.5], target: [0, 1.5, 0], fov_y_deg: 60}";

}  // namespace aolab::test
