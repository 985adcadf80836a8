// A renderer that takes another's outputs for the passes that compute the same: how the viewer's
// second pipeline uses the first's G-buffer.
#include "test_pipelines.hpp"
#include "test_support.hpp"

#include "gl/readback.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace aolab::test {
namespace {

// A's G-buffer writes depth and normals, B's depth alone: B's outputs are some of A's.
const std::string kSao = "  - {name: ao, plugin: sao, inputs: {depth: gbuffer.depth}}\n";

Texture output_of(const Renderer& renderer, const std::string& pass, const std::string& slot) {
  for (const Renderer::Output& output : renderer.outputs())
    if (output.pass == pass && output.slot == slot) return output.texture;
  return {};
}

double newest_wall_ms(Renderer& renderer, const std::string& pass) {
  const std::vector<PassTimings>& passes = renderer.timings().passes;
  const auto found = std::find_if(passes.begin(), passes.end(), [&](const PassTimings& p) { return p.name == pass; });
  return found->wall_ms.back();
}

// A frame of A, then one of B taking what it can of A's.
void render_sharing(PipelineRun& a, PipelineRun& b) {
  a.renderer().render_frame();
  b.renderer().render_frame(&a.renderer());
}

TEST(SharedPasses, BDrawsNoGBufferOfItsOwnAndRendersTheSameImage) {
  auto a = make_run(kDefaultSceneGBuffer + kAlchemyPass);
  auto b = make_run(kDefaultSceneGBuffer + kSao);
  b->render(1);
  const Image alone = b->read("ao", "ao");
  const Texture own_depth = output_of(b->renderer(), "gbuffer", "depth");
  const float marker = -7.0f;  // no depth the G-buffer writes
  glClearTexImage(own_depth.id, 0, GL_RED, GL_FLOAT, &marker);

  render_sharing(*a, *b);
  EXPECT_EQ(b->renderer().shared_passes(), std::vector<std::string>{"gbuffer"});
  EXPECT_EQ(output_of(b->renderer(), "gbuffer", "depth").id, output_of(a->renderer(), "gbuffer", "depth").id)
      << "B's depth output is A's";
  EXPECT_EQ(channel_stats(read_texture(own_depth)).max, marker) << "B's own G-buffer was not drawn";
  EXPECT_EQ(newest_wall_ms(b->renderer(), "gbuffer"), 0.0);
  EXPECT_GT(newest_wall_ms(a->renderer(), "gbuffer"), 0.0);
  EXPECT_GT(newest_wall_ms(b->renderer(), "ao"), 0.0) << "B's own AO pass runs";
  EXPECT_EQ(b->read("ao", "ao").pixels, alone.pixels) << "on A's G-buffer B renders what it renders on its own";
}

TEST(SharedPasses, APassThatComputesSomethingElseDrawsItsOwn) {
  auto a = make_run(kDefaultSceneGBuffer + kAlchemyPass);
  auto b = make_run(kDefaultSceneGBuffer + kSao);
  b->render(1);
  const Image alone = b->read("ao", "ao");
  auto not_rendered = make_run(kDefaultSceneGBuffer + kAlchemyPass);
  b->renderer().render_frame(&not_rendered->renderer());
  EXPECT_TRUE(b->renderer().shared_passes().empty()) << "a renderer that has drawn no frame has nothing to share";

  ParamValues separation = b->config().passes[0].params;
  separation.values[separation.index_of("min_separation")] = {0.5};
  b->set_params("gbuffer", separation);
  render_sharing(*a, *b);
  EXPECT_TRUE(b->renderer().shared_passes().empty()) << "another G-buffer parameter";
  EXPECT_GT(newest_wall_ms(b->renderer(), "gbuffer"), 0.0);
  EXPECT_EQ(b->read("ao", "ao").pixels, alone.pixels) << "B's own G-buffer again";
  b->set_params("gbuffer", a->config().passes[0].params);
  render_sharing(*a, *b);
  EXPECT_EQ(b->renderer().shared_passes(), std::vector<std::string>{"gbuffer"}) << "the same parameters again";

  CameraConfig moved = b->config().camera;
  moved.eye.x += 0.5f;
  b->set_camera(moved);
  render_sharing(*a, *b);
  EXPECT_TRUE(b->renderer().shared_passes().empty()) << "another camera";

  b->set_camera(a->config().camera);
  render_sharing(*b, *a);
  EXPECT_TRUE(a->renderer().shared_passes().empty()) << "B's G-buffer writes no normals for A's alchemy";
}

// Each rebuilt A is a renderer B has not seen, though it may lie where a freed one lay: B's AO pass
// reads the new G-buffer.
TEST(SharedPasses, BFollowsARebuiltA) {
  auto a = make_run(kDefaultSceneGBuffer + kAlchemyPass);
  auto b = make_run(kDefaultSceneGBuffer + kSao);
  b->render(1);
  const Image alone = b->read("ao", "ao");
  render_sharing(*a, *b);
  for (int rebuild = 0; rebuild < 3; ++rebuild) {
    a->reconfigure(plugins(), a->config());
    render_sharing(*a, *b);
    EXPECT_EQ(b->renderer().shared_passes(), std::vector<std::string>{"gbuffer"}) << rebuild;
    EXPECT_EQ(b->read("ao", "ao").pixels, alone.pixels) << rebuild;
  }
}

}  // namespace
}  // namespace aolab::test
