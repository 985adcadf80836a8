#include "io/install_layout.hpp"
#include "plugin/plugin_loader.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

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
