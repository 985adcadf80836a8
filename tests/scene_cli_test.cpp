// The command line's scene features, run as a user would: `aolab scenes`, --scene with a file,
// --view, and bad scene files.
#include "io/json.hpp"
#include "scene/scene_loader.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <sstream>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

const std::string kConfig = AOLAB_SOURCE_DIR "/configs/alchemy.yaml";
const std::string kSmallRun = " --size 32x18 --frames 1 --warmup 0 --out ";

// The words of the listing's line for `scene`.
std::vector<std::string> listing_line(const std::string& output, const std::string& scene) {
  const std::size_t start = output.find("\n" + scene + " ");
  if (start == std::string::npos) return {};
  std::istringstream line(output.substr(start + 1, output.find('\n', start + 1) - start - 1));
  return {std::istream_iterator<std::string>(line), std::istream_iterator<std::string>()};
}

TEST(ScenesCli, ListsEveryBuiltinSceneWithTrianglesBoundsAndViews) {
  const CommandResult result = run_cli("scenes");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(listing_line(result.output, "corner"),
            (std::vector<std::string>{"corner", "4", "[-50,", "0,", "0]", "to", "[50,", "50,", "50]", "front,", "oblique", "-"}));
  EXPECT_EQ(listing_line(result.output, "forge")[1], "10266");
  EXPECT_EQ(listing_line(result.output, "creature")[1], "15826");
  EXPECT_EQ(listing_line(result.output, "village")[1], "26126");
  EXPECT_EQ(listing_line(result.output, "village").back(), "street_walk");
}

TEST(ScenesCli, JsonListsNameTrianglesBoundsAndViews) {
  const CommandResult result = run_cli("scenes --json");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Json scenes = parse_json(result.output);
  const auto corner = std::find_if(scenes.begin(), scenes.end(), [](const Json& scene) { return scene.at("name") == "corner"; });
  ASSERT_NE(corner, scenes.end()) << result.output;
  EXPECT_EQ(corner->at("triangles"), 4);
  EXPECT_EQ(corner->at("bounds").at("min"), Json::parse("[-50, 0, 0]"));
  EXPECT_EQ(corner->at("bounds").at("max"), Json::parse("[50, 50, 50]"));
  const Json& views = corner->at("views");
  const auto oblique = std::find_if(views.begin(), views.end(), [](const Json& view) { return view.at("name") == "oblique"; });
  ASSERT_NE(oblique, views.end()) << *corner;
  EXPECT_EQ(oblique->at("eye"), Json::parse("[3, 2, 4]"));
}

TEST(ScenesCli, ExportsABuiltinSceneAsGlbThatRunsAsAScene) {
  const fs::path glb = temp_dir() / "corner.glb";
  const CommandResult exported = run_cli("scenes --export corner " + glb.string());
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  EXPECT_NE(exported.output.find("wrote " + glb.string() + ": 4 triangles in 2 meshes"), std::string::npos);
  const CommandResult run = run_cli("run " + kConfig + " --scene " + glb.string() +
                                    " --set camera.eye=[0,2,5] --set camera.target=[0,0,0] --set camera.fov_y_deg=50" +
                                    kSmallRun + (temp_dir() / "out").string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST(ScenesCli, GeneratesAboutTheTrianglesAskedTheSameEachTime) {
  // 64 tori of s x s/2 and a floor of 2: 10000 asks s = 12.5, rounded to the even 12.
  const fs::path first = temp_dir() / "first.glb", second = temp_dir() / "second.glb";
  const CommandResult generated = run_cli("scenes --generate 10000 " + first.string());
  ASSERT_EQ(generated.exit_code, 0) << generated.output;
  EXPECT_NE(generated.output.find("wrote " + first.string() + ": 9218 triangles in 2 meshes"), std::string::npos)
      << generated.output;
  ASSERT_EQ(run_cli("scenes --generate 10000 " + second.string()).exit_code, 0);
  const Scene one = load_scene(first.string()), other = load_scene(second.string());
  EXPECT_EQ(one.triangle_count(), 9218u);
  ASSERT_EQ(one.meshes.size(), 2u);
  ASSERT_EQ(other.meshes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(one.meshes[i].positions, other.meshes[i].positions);
    EXPECT_EQ(one.meshes[i].indices, other.meshes[i].indices);
  }
  const CommandResult smallest = run_cli("scenes --generate 2306 " + second.string());
  EXPECT_NE(smallest.output.find(": 2306 triangles in 2 meshes"), std::string::npos) << smallest.output;
}

TEST(ScenesCli, GenerateRefusesBadCountsAndFiles) {
  const std::string glb = (temp_dir() / "x.glb").string();
  for (const char* count : {"2305", "16000001", "1e6", "-5"}) {
    const CommandResult result = run_cli("scenes --generate " + std::string(count) + " " + glb);
    EXPECT_EQ(result.exit_code, 2) << count;
    EXPECT_NE(result.output.find("--generate expects an integer from 2306 to 16000000, got '" + std::string(count) + "'"),
              std::string::npos)
        << result.output;
  }
  const CommandResult gltf = run_cli("scenes --generate 5000 " + (temp_dir() / "x.gltf").string());
  EXPECT_EQ(gltf.exit_code, 2);
  EXPECT_NE(gltf.output.find("--generate writes binary glTF: give a FILE.glb, got '"), std::string::npos) << gltf.output;
  const CommandResult folder = run_cli("scenes --generate 5000 /proc/x.glb");
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_NE(folder.output.find("cannot write '/proc/x.glb'"), std::string::npos) << folder.output;
  EXPECT_FALSE(fs::exists(glb));
}

TEST(ScenesCli, RunFromAView) {
  const fs::path out = temp_dir() / "out";
  const CommandResult result = run_cli("run " + kConfig + " --scene forge --view anvil --dump" + kSmallRun + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::exists(out / "final.png"));
}

TEST(ScenesCli, UnknownViewExitsWithCodeTwo) {
  const CommandResult result = run_cli("run " + kConfig + " --scene forge --view anvill" + kSmallRun + (temp_dir() / "o").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("--view anvill: error: unknown view 'anvill' of scene 'forge' (did you mean "
                               "'anvil'?); its views are front, anvil"),
            std::string::npos)
      << result.output;
}

TEST(ScenesCli, BadGltfExitsWithCodeTwoNamingTheFile) {
  const fs::path file = write_file(temp_dir() / "broken.gltf", "{\"asset\": ");
  const CommandResult result = run_cli("run " + kConfig + " --scene " + file.string() + kSmallRun + (temp_dir() / "o").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find(file.string() + ": error: cannot read glTF: "), std::string::npos) << result.output;
}

TEST(ScenesCli, BadSceneFileExitsWithCodeTwoAtTheLine) {
  const fs::path file = write_file(temp_dir() / "bad.yaml", "instances:\n  - {shape: cube, size: [1, 1, 1]}\n");
  const CommandResult result = run_cli("scenes --export " + file.string() + " " + (temp_dir() / "x.glb").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find(file.string() + ":2:13: error: unknown shape 'cube'"), std::string::npos) << result.output;
}

TEST(ScenesCli, BadArgumentsAreUsageErrors) {
  EXPECT_EQ(run_cli("scenes --xml").exit_code, 2);
  const CommandResult unknown = run_cli("scenes --export atlantis out.glb");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("unknown scene 'atlantis'"), std::string::npos) << unknown.output;
}

}  // namespace
}  // namespace aolab::test
