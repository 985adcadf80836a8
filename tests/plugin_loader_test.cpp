#include "io/install_layout.hpp"
#include "io/private_folder.hpp"
#include "plugin/declaration_check.hpp"
#include "plugin/plugin_loader.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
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
  const std::array mode_alone{mode};  // outlives the descriptor that points into it
  PluginDescriptor foveating_a_mode = declaring(mode_alone, {});
  foveating_a_mode.foveated_count = "mode";
  EXPECT_EQ(declaration_problem(foveating_a_mode), "foveated_count names 'mode', which is no int parameter of role cost");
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

// Lines of /proc/self/maps that map a file whose path contains `part`.
int mapped_lines(const std::string& part) {
  std::ifstream maps("/proc/self/maps");
  int lines = 0;
  for (std::string line; std::getline(maps, line);) lines += contains(line, part);
  return lines;
}

// As a linker replaces a rebuilt library: a new file renamed over the old.
void rebuild(const fs::path& library, int version) {
  const fs::path built = fs::path(version == 1 ? AOLAB_TEST_PLUGIN_DIR : AOLAB_TEST_PLUGIN_V2_DIR) / "aolab_tint.so";
  fs::copy_file(built, library.string() + ".new", fs::copy_options::overwrite_existing);
  fs::rename(library.string() + ".new", library);
}

std::vector<fs::path> reload_copies_in_shared_temp() {
  std::vector<fs::path> found;
  for (const fs::directory_entry& item : fs::directory_iterator(fs::temp_directory_path()))
    if (item.path().filename().string().starts_with("aolab_reload_")) found.push_back(item.path());
  return found;
}

// Links another user could plant at the names reloads used to copy to are written through by nothing.
TEST(PluginReload, CopiesOnlyIntoAPrivateFolderAndLeavesAPlantedLinkAlone) {
  const fs::path folder = temp_dir();
  const fs::path library = folder / "aolab_tint.so";
  const fs::path target = write_file(folder / "target", "the other user's file");
  std::vector<fs::path> links;
  for (int n = 0; n < 8; ++n) {
    links.push_back(fs::temp_directory_path() /
                    ("aolab_reload_" + std::to_string(getpid()) + "_" + std::to_string(n) + "_aolab_tint.so"));
    fs::create_symlink(target, links.back());
  }
  rebuild(library, 1);
  PluginRegistry registry;
  LoadReport report;
  load_plugin(library, registry, report);
  for (int version : {2, 1, 2, 1}) {
    rebuild(library, version);
    EXPECT_TRUE(reload_plugin(library, registry, report));
  }
  EXPECT_EQ(report.problems, std::vector<std::string>{});
  EXPECT_STREQ(registry.find("tint")->version, "1.0");
  std::ifstream written(target);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(written), {}), "the other user's file");
  for (const fs::path& link : links) {
    EXPECT_TRUE(fs::is_symlink(link)) << link;
    fs::remove(link);
  }
  EXPECT_EQ(reload_copies_in_shared_temp(), std::vector<fs::path>{});
  EXPECT_EQ(fs::status(private_folder()).permissions(), fs::perms::owner_all);
  EXPECT_TRUE(fs::is_empty(private_folder()));  // each copy is removed once opened
}

// 1,000 rebuilds, every other one while a pass of the previous library is alive: each replaced
// library is closed once released, so the mappings stay those of at most two libraries.
TEST(PluginReload, AReplacedLibraryIsClosedOnceNoPassOfItIsAlive) {
  const fs::path library = temp_dir() / "aolab_tint.so";
  rebuild(library, 1);
  PluginRegistry registry;
  LoadReport report;
  load_plugin(library, registry, report);
  const int one_library = mapped_lines(library.string());
  ASSERT_GT(one_library, 0);
  PluginLibrary pass_of_the_first = registry.library_of(*registry.find("tint"));
  rebuild(library, 2);
  ASSERT_TRUE(reload_plugin(library, registry, report));
  EXPECT_EQ(mapped_lines(library.string()), one_library);  // a pass of it is alive
  pass_of_the_first.reset();
  EXPECT_EQ(mapped_lines(library.string()), 0);

  const std::string copies = private_folder().string();
  int most_mapped = 0;
  for (int i = 0; i < 1000; ++i) {
    PluginLibrary alive = i % 2 ? registry.library_of(*registry.find("tint")) : nullptr;
    rebuild(library, 1 + i % 2);
    ASSERT_TRUE(reload_plugin(library, registry, report)) << i;
    most_mapped = std::max(most_mapped, mapped_lines(copies));
  }
  EXPECT_EQ(report.problems, std::vector<std::string>{});
  EXPECT_LE(most_mapped, 2 * one_library);
  EXPECT_LE(mapped_lines(copies), one_library);
  EXPECT_EQ(reload_copies_in_shared_temp(), std::vector<fs::path>{});
  std::printf("1000 reloads: at most %d mapped lines of reload copies (%d per library), %d after\n", most_mapped,
              one_library, mapped_lines(copies));
}

// Nothing in a built plugin (GCC's STB_GNU_UNIQUE symbols, for one) keeps glibc from unloading it.
// Copies, since the test process may hold the build's plugins open already.
TEST(PluginReload, EveryBuiltPluginIsUnmappedWithItsLastHolder) {
  const fs::path folder = temp_dir();
  for (const fs::directory_entry& item : fs::directory_iterator(AOLAB_BUILD_PLUGIN_DIR))
    if (item.path().extension() == ".so") fs::copy_file(item.path(), folder / item.path().filename());
  auto registry = std::make_unique<PluginRegistry>();
  LoadReport report;
  load_plugins({folder}, *registry, report);
  EXPECT_EQ(report.problems, std::vector<std::string>{});
  std::vector<fs::path> files;
  for (const PluginRegistry::Entry& entry : registry->entries()) {
    files.push_back(entry.file);
    EXPECT_GT(mapped_lines(entry.file.string()), 0) << entry.file;
  }
  ASSERT_GE(files.size(), 10u);
  registry.reset();
  for (const fs::path& file : files) EXPECT_EQ(mapped_lines(file.string()), 0) << file;
}

// `check` writes its pipelines into the private folder, which is gone once the command exits.
TEST(PrivateFolder, IsMadeInTheTempFolderAndRemovedAtExit) {
  const fs::path temp = temp_dir();
  const CommandResult check = run_command("TMPDIR=" + temp.string() + " " + AOLAB_CLI + " check alchemy 2>&1");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_TRUE(contains(check.output, "alchemy")) << check.output;
  EXPECT_TRUE(fs::is_empty(temp));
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
