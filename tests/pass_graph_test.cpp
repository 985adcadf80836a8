// Which passes and outputs of a pipeline run, and in what order.
#include "pipeline/pass_graph.hpp"

#include <gtest/gtest.h>

#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace aolab {
namespace {

constexpr SlotInfo kGbufferOutputs[] = {
    {"depth", Format::R32F, 1.0f, false, ""},
    {"normal", Format::RGBA16F, 1.0f, false, ""},
    {"albedo", Format::RGBA8, 1.0f, false, ""},
    {"color", Format::RGBA8, 1.0f, false, ""},
};
constexpr SlotInfo kDepthInput[] = {{"depth", Format::R32F, 1.0f, false, ""}};
constexpr SlotInfo kDepthAndNormal[] = {
    {"depth", Format::R32F, 1.0f, false, ""},
    {"normal", Format::RGBA16F, 1.0f, false, ""},
};
constexpr SlotInfo kAoSlot[] = {{"ao", Format::R16F, 1.0f, false, ""}};
constexpr SlotInfo kBlendInputs[] = {
    {"ao", Format::R16F, 1.0f, false, ""},
    {"color", Format::RGBA8, 1.0f, false, ""},
};
constexpr SlotInfo kColorOutput[] = {{"color", Format::RGBA16F, 1.0f, false, ""}};
constexpr SlotInfo kTwoAoInputs[] = {
    {"first", Format::R16F, 1.0f, false, ""},
    {"second", Format::R16F, 1.0f, false, ""},
};

constexpr PluginDescriptor describe(const char* id, std::span<const SlotInfo> inputs,
                                    std::span<const SlotInfo> outputs) {
  return {
      .abi_version = kAbiVersion,
      .id = id,
      .version = "1.0",
      .summary = "test plugin",
      .params = nullptr,
      .param_count = 0,
      .inputs = inputs.data(),
      .input_count = static_cast<std::uint32_t>(inputs.size()),
      .outputs = outputs.data(),
      .output_count = static_cast<std::uint32_t>(outputs.size()),
      .base_technique = false,
      .create = nullptr,
      .destroy = nullptr,
  };
}

const PluginDescriptor kGbuffer = describe("gbuffer", {}, kGbufferOutputs);
const PluginDescriptor kDepthOnlyAo = describe("crytek", kDepthInput, kAoSlot);
const PluginDescriptor kNormalAo = describe("alchemy", kDepthAndNormal, kAoSlot);
const PluginDescriptor kBlur = describe("blur", kAoSlot, kAoSlot);
const PluginDescriptor kBlend = describe("blend", kBlendInputs, kColorOutput);
const PluginDescriptor kCombine = describe("combine", kTwoAoInputs, kAoSlot);

// A pass whose inputs are given as {slot, "pass.output"}.
PassConfig pass(std::string name, const PluginDescriptor& plugin,
                const std::vector<std::pair<std::string, std::string>>& inputs = {}) {
  PassConfig result;
  result.name = std::move(name);
  result.plugin = plugin.id;
  result.descriptor = &plugin;
  result.params = ParamValues::defaults(plugin);
  for (const auto& [slot, source] : inputs) {
    const std::size_t dot = source.find('.');
    result.inputs.push_back({slot, source.substr(0, dot), source.substr(dot + 1), {}});
  }
  return result;
}

PipelineConfig pipeline(std::vector<PassConfig> passes) {
  PipelineConfig config;
  config.passes = std::move(passes);
  return config;
}

// The config names of the graph's passes, in graph order.
std::vector<std::string> order(const PassGraph& graph, const PipelineConfig& config) {
  std::vector<std::string> names;
  for (const PassGraph::Node& node : graph.nodes) names.push_back(config.passes[node.pass].name);
  return names;
}

PassGraph::Node node_of(const PassGraph& graph, const PipelineConfig& config, std::string_view name) {
  for (const PassGraph::Node& node : graph.nodes)
    if (config.passes[node.pass].name == name) return node;
  throw std::runtime_error("no node for pass " + std::string(name));
}

using Names = std::vector<std::string>;

TEST(PassGraph, KeepsEveryPassTheFinalOneNeedsInConfigOrder) {
  const PipelineConfig config = pipeline({
      pass("gbuffer", kGbuffer),
      pass("ao", kNormalAo, {{"depth", "gbuffer.depth"}, {"normal", "gbuffer.normal"}}),
      pass("blur", kBlur, {{"ao", "ao.ao"}}),
      pass("blend", kBlend, {{"ao", "blur.ao"}, {"color", "gbuffer.color"}}),
  });
  const PassGraph graph = build_pass_graph(config);
  EXPECT_EQ(order(graph, config), (Names{"gbuffer", "ao", "blur", "blend"}));
  EXPECT_EQ(graph.final_pass, 3);
}

TEST(PassGraph, NodeInputsPointAtTheProducingPass) {
  const PipelineConfig config = pipeline({
      pass("gbuffer", kGbuffer),
      pass("ao", kDepthOnlyAo, {{"depth", "gbuffer.depth"}}),
      pass("blend", kBlend, {{"ao", "ao.ao"}, {"color", "gbuffer.color"}}),
  });
  const PassGraph::Node blend = node_of(build_pass_graph(config), config, "blend");
  EXPECT_EQ(blend.pass, 2);
  ASSERT_EQ(blend.inputs.size(), 2u);
  EXPECT_EQ(blend.inputs[0].slot, "ao");
  EXPECT_EQ(blend.inputs[0].producer, 1);
  EXPECT_EQ(blend.inputs[0].output, "ao");
  EXPECT_EQ(blend.inputs[1].slot, "color");
  EXPECT_EQ(blend.inputs[1].producer, 0);
  EXPECT_EQ(blend.inputs[1].output, "color");
}

TEST(PassGraph, DropsPassesNothingReads) {
  const PipelineConfig config = pipeline({
      pass("gbuffer", kGbuffer),
      pass("unused_ao", kNormalAo, {{"depth", "gbuffer.depth"}, {"normal", "gbuffer.normal"}}),
      pass("unused_blur", kBlur, {{"ao", "unused_ao.ao"}}),  // read by nothing, so its producer goes too
      pass("ao", kDepthOnlyAo, {{"depth", "gbuffer.depth"}}),
      pass("blend", kBlend, {{"ao", "ao.ao"}, {"color", "gbuffer.color"}}),
  });
  const PassGraph graph = build_pass_graph(config);
  EXPECT_EQ(order(graph, config), (Names{"gbuffer", "ao", "blend"}));
  EXPECT_EQ(graph.position_of(3), 1u);
  EXPECT_THROW(graph.position_of(1), std::out_of_range);
}

TEST(PassGraph, OutputsNothingReadsAreUnused) {
  const PipelineConfig config = pipeline({
      pass("gbuffer", kGbuffer),
      pass("ao", kDepthOnlyAo, {{"depth", "gbuffer.depth"}}),
      pass("blend", kBlend, {{"ao", "ao.ao"}, {"color", "gbuffer.color"}}),
  });
  const PassGraph graph = build_pass_graph(config);
  EXPECT_EQ(node_of(graph, config, "gbuffer").used_outputs, (Names{"depth", "color"}));  // no normal, no albedo
  EXPECT_EQ(node_of(graph, config, "ao").used_outputs, (Names{"ao"}));
}

TEST(PassGraph, OutputsReadOnlyByDroppedPassesAreUnused) {
  const PipelineConfig config = pipeline({
      pass("gbuffer", kGbuffer),
      pass("unused_ao", kNormalAo, {{"depth", "gbuffer.depth"}, {"normal", "gbuffer.normal"}}),
      pass("ao", kDepthOnlyAo, {{"depth", "gbuffer.depth"}}),
      pass("blend", kBlend, {{"ao", "ao.ao"}, {"color", "gbuffer.color"}}),
  });
  EXPECT_EQ(node_of(build_pass_graph(config), config, "gbuffer").used_outputs, (Names{"depth", "color"}));
}

TEST(PassGraph, UsedOutputsFollowDeclarationOrder) {
  const PipelineConfig config = pipeline({
      pass("gbuffer", kGbuffer),
      pass("ao", kNormalAo, {{"normal", "gbuffer.normal"}, {"depth", "gbuffer.depth"}}),
      pass("final", kBlend, {{"ao", "ao.ao"}, {"color", "gbuffer.color"}}),
  });
  EXPECT_EQ(node_of(build_pass_graph(config), config, "gbuffer").used_outputs, (Names{"depth", "normal", "color"}));
}

TEST(PassGraph, FinalPassUsesAllItsOutputs) {
  const PipelineConfig config = pipeline({
      pass("ao", kDepthOnlyAo, {{"depth", "gbuffer.depth"}}),
      pass("gbuffer", kGbuffer),
  });
  const PassGraph graph = build_pass_graph(config);
  EXPECT_EQ(graph.final_pass, 1);
  EXPECT_EQ(order(graph, config), (Names{"gbuffer"}));
  EXPECT_EQ(graph.nodes[0].used_outputs, (Names{"depth", "normal", "albedo", "color"}));
}

TEST(PassGraph, ProducersRunBeforeConsumersListedEarlier) {
  const PipelineConfig config = pipeline({
      pass("blur", kBlur, {{"ao", "ao.ao"}}),
      pass("ao", kDepthOnlyAo, {{"depth", "gbuffer.depth"}}),
      pass("gbuffer", kGbuffer),
      pass("blend", kBlend, {{"ao", "blur.ao"}, {"color", "gbuffer.color"}}),
  });
  EXPECT_EQ(order(build_pass_graph(config), config), (Names{"gbuffer", "ao", "blur", "blend"}));
}

TEST(PassGraph, OnlyDependenciesChangeTheConfigOrder) {
  const PipelineConfig config = pipeline({
      pass("gbuffer", kGbuffer),
      pass("blur_a", kBlur, {{"ao", "ao_a.ao"}}),
      pass("ao_b", kDepthOnlyAo, {{"depth", "gbuffer.depth"}}),
      pass("ao_a", kNormalAo, {{"depth", "gbuffer.depth"}, {"normal", "gbuffer.normal"}}),
      pass("combine", kCombine, {{"first", "blur_a.ao"}, {"second", "ao_b.ao"}}),
      pass("blend", kBlend, {{"ao", "combine.ao"}, {"color", "gbuffer.color"}}),
  });
  EXPECT_EQ(order(build_pass_graph(config), config), (Names{"gbuffer", "ao_b", "ao_a", "blur_a", "combine", "blend"}));
}

TEST(PassGraph, EmptyConfigGivesAnEmptyGraph) {
  const PassGraph graph = build_pass_graph(PipelineConfig{});
  EXPECT_TRUE(graph.nodes.empty());
  EXPECT_EQ(graph.final_pass, -1);
}

}  // namespace
}  // namespace aolab
