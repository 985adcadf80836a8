#include "io/install_layout.hpp"
#include "plugin/declaration_check.hpp"
#include "plugin/plugin_loader.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <span>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

TEST(PluginLoader, RefusesAPluginBuiltForAnotherAbi) {
  PluginRegistry registry;
  LoadReport report;
  const fs::path file = fs::path(AOLAB_TEST_PLUGIN_DIR) / "aolab_wrong_abi.so";
  load_plugin(file, registry, report);
  ASSERT_EQ(report.problems.size(), 1u);
  EXPECT_EQ(report.problems[0], file.string() + ": plugin ABI version " + std::to_string(kAbiVersion + 98) +
                                    ", host ABI version " + std::to_string(kAbiVersion) +
                                    "; plugin skipped (rebuild it against this SDK)");
  EXPECT_TRUE(registry.entries().empty());
}

TEST(PluginLoader, FindsEveryBuiltPlugin) {
  PluginRegistry registry;
  LoadReport report;
  load_plugins({AOLAB_BUILD_PLUGIN_DIR}, registry, report);
  EXPECT_TRUE(report.problems.empty());
  for (const char* id : {"gbuffer", "alchemy", "blur", "blend"}) {
    const PluginDescriptor* plugin = registry.find(id);
    ASSERT_NE(plugin, nullptr) << id;
    EXPECT_EQ(plugin->abi_version, kAbiVersion);
  }
  EXPECT_TRUE(registry.find("alchemy")->base_technique);
  EXPECT_FALSE(registry.find("blur")->base_technique);
}

TEST(PluginLoader, EveryBuiltPluginsDeclarationHoldsWhatTheToolsRelyOn) {
  PluginRegistry registry;
  LoadReport report;
  load_plugins({AOLAB_BUILD_PLUGIN_DIR}, registry, report);
  for (const PluginRegistry::Entry& entry : registry.entries())
    EXPECT_EQ(declaration_problem(*entry.descriptor), std::nullopt) << entry.descriptor->id;
}

constexpr const char* kModes[] = {"plain", "edges"};

PluginDescriptor declaring(std::span<const ParamInfo> params, std::span<const SlotInfo> inputs) {
  return {.abi_version = kAbiVersion, .id = "bad", .version = "1", .summary = "",
          .params = params.data(), .param_count = static_cast<std::uint32_t>(params.size()),
          .inputs = inputs.data(), .input_count = static_cast<std::uint32_t>(inputs.size()),
          .outputs = nullptr, .output_count = 0, .base_technique = true, .create = nullptr, .destroy = nullptr};
}

TEST(PluginLoader, ADeclarationTheToolsCannotUseIsNamed) {
  const ParamInfo radius_px{"radius", "Radius", ParamType::Float, 4, 1, 16, "px", ParamRole::Radius, ""};
  const ParamInfo radius_m{"reach", "Reach", ParamType::Float, 1, 0.1, 10, "m", ParamRole::Radius, ""};
  const ParamInfo mode{"mode", "Mode", ParamType::Enum, 0, 0, 1, "", ParamRole::Quality, "", kModes, 2};
  EXPECT_EQ(declaration_problem(declaring(std::array{radius_px}, {})),
            "parameter 'radius' of role radius must be a float in metres (unit \"m\")");
  EXPECT_EQ(declaration_problem(declaring(std::array{radius_m, radius_m}, {})),
            "declares more than one parameter of role radius");
  const SlotInfo by_choice{"depth", Format::R32F, 1.0f, true, "", {"mode", "edges"}};
  EXPECT_EQ(declaration_problem(declaring(std::array{mode}, std::array{by_choice})), std::nullopt);
  const SlotInfo unknown_choice{"depth", Format::R32F, 1.0f, true, "", {"mode", "bilateral"}};
  EXPECT_EQ(declaration_problem(declaring(std::array{mode}, std::array{unknown_choice})),
            "input 'depth' is required when mode = bilateral, which is not one of its choices");
  const SlotInfo unknown_param{"depth", Format::R32F, 1.0f, true, "", {"filter", "edges"}};
  EXPECT_EQ(declaration_problem(declaring(std::array{mode}, std::array{unknown_param})),
            "input 'depth' is required when filter = edges, but the plugin declares no enum or bool parameter 'filter'");
  const SlotInfo required{"depth", Format::R32F, 1.0f, false, "", {"mode", "edges"}};
  EXPECT_EQ(declaration_problem(declaring(std::array{mode}, std::array{required})),
            "input 'depth' is required when mode = edges, but it is not optional");
}

TEST(PluginLoader, ADuplicateIdKeepsTheFirst) {
  PluginRegistry registry;
  LoadReport report;
  load_plugins({AOLAB_BUILD_PLUGIN_DIR, AOLAB_BUILD_PLUGIN_DIR}, registry, report);
  ASSERT_FALSE(report.problems.empty());
  EXPECT_NE(report.problems[0].find("already loaded from"), std::string::npos);
}

// A build-tree aolab never reads an install prefix, nor an installed one the build (install_test.sh).
TEST(PluginLoader, SearchPathIsEnvironmentThenBuildButNeverTheWorkingDirectory) {
  setenv("AOLAB_PLUGIN_PATH", "/opt/aolab-a:/opt/aolab-b", 1);
  const std::vector<fs::path> folders = plugin_search_path();
  unsetenv("AOLAB_PLUGIN_PATH");
  ASSERT_EQ(folders.size(), 3u);
  EXPECT_EQ(folders[0], "/opt/aolab-a");
  EXPECT_EQ(folders[1], "/opt/aolab-b");
  EXPECT_EQ(folders[2], AOLAB_BUILD_PLUGIN_DIR);
  for (const fs::path& folder : folders) {
    EXPECT_TRUE(folder.is_absolute()) << folder;
    EXPECT_NE(folder, fs::current_path());
  }
}

TEST(PluginLoader, ALibraryWithoutTheEntryPointIsReported) {
  PluginRegistry registry;
  LoadReport report;
  load_plugin("libyaml-cpp.so.0.7", registry, report);
  ASSERT_EQ(report.problems.size(), 1u);
  EXPECT_NE(report.problems[0].find("not an aolab plugin (no aolab_plugin_entry symbol)"), std::string::npos);
}

TEST(InstallLayout, ABuildTreeAolabReadsTheBuildAndSourceTrees) {
  const InstallLayout& layout = install_layout();
  EXPECT_EQ(layout.plugin_folder, fs::path(AOLAB_BUILD_PLUGIN_DIR));
  EXPECT_EQ(layout.source_tree, fs::path(AOLAB_SOURCE_DIR));
  EXPECT_EQ(layout.data_folder, fs::path(AOLAB_SOURCE_DIR));
  EXPECT_EQ(layout.core_library.filename(), "libaolab_core.so");
}

}  // namespace
}  // namespace aolab::test
