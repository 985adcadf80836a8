#include "tune/view_sets.hpp"

namespace aolab {

const std::vector<SceneView>& tuning_views() {
  static const std::vector<SceneView> views = {
      {"default", std::nullopt}, {"forge", "front"}, {"creature", "three_quarter"}, {"village", "street"}};
  return views;
}

const std::vector<SceneView>& validation_views() {
  static const std::vector<SceneView> views = {
      {"forge", "anvil"}, {"creature", "back"}, {"village", "aerial"}, {"bunny", "profile"}};
  return views;
}

}  // namespace aolab
