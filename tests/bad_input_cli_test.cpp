// Bad input through the command line, as fuzzing found it (issue 16): each gets one clear line
// naming the file or option and exit code 2, before any long work, and loses nothing already made.
#include "bench/folder_lock.hpp"
#include "io/config_error.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

const std::string kConfig = AOLAB_SOURCE_DIR "/configs/alchemy.yaml";
const std::string kSmallRun = " --size 32x18 --frames 1 --warmup 0";
const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int line_count(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

TEST(BadInput, ObjFaceIndexOutOfRangeNamesFileAndLine) {
  const fs::path obj = write_file(temp_dir() / "bad.obj", kTriangle + "f 1 2 -5\n");
  const CommandResult result = run_cli("scenes --export " + obj.string() + " " + (temp_dir() / "x.glb").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output, obj.string() + ":4: error: face refers to vertex -5, but only 3 precede the face\n");
  const fs::path huge = write_file(temp_dir() / "huge.obj", kTriangle + "f 1 2 2147483648\n");
  const CommandResult crashed = run_cli("run " + kConfig + kSmallRun + " --scene " + huge.string());
  EXPECT_EQ(crashed.exit_code, 2);
  EXPECT_TRUE(contains(crashed.output, huge.string() + ":4: error: face refers to vertex 2147483648, but the file has 3"))
      << crashed.output;
}

// Issue 24: MSSAO hands its inputs down to its base, so alchemy's `normal: gbuffer` requires the
// wrapper's normal input; validation says so at the pass's line before anything renders.
TEST(BadInput, MssaoOverAlchemyWithOnlyDepthWiredFailsValidation) {
  const fs::path config = write_file(temp_dir() / "mssao.yaml",
                                     "output: {width: 32, height: 18}\n"
                                     "camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50}\n"
                                     "passes:\n"
                                     "  - {name: gbuffer, plugin: gbuffer}\n"
                                     "  - {name: ao, plugin: mssao, base: {plugin: alchemy, params: {radius: 1}},\n"
                                     "     inputs: {depth: gbuffer.depth}}\n");
  const CommandResult result = run_cli("run " + config.string() + kSmallRun);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(contains(result.output, config.string() + ":5:5: error: base plugin 'alchemy' of pass 'ao' reads input "
                                      "'normal' (rgba16f), required by ao.base.normal = gbuffer, which ao.inputs must wire"))
      << result.output;
  EXPECT_EQ(line_count(result.output), 1) << result.output;
  const CommandResult depth_normals = run_cli("run " + config.string() + kSmallRun +
                                              " --set ao.base.params.normal=depth --out " + (temp_dir() / "out").string());
  EXPECT_EQ(depth_normals.exit_code, 0) << depth_normals.output;
}

TEST(BadInput, PfmHeaderLargerThanTheFileIsRefusedBeforeAllocating) {
  const fs::path pfm = write_file(temp_dir() / "huge.pfm", "Pf\n2147483647 2147483647\n-1.0\n0123456789abcdef");
  const CommandResult result = run_cli("compare " + pfm.string() + " " + pfm.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output, "aolab: " + pfm.string() +
                               ": truncated PFM data: the header's 2147483647x2147483647 pixels need more than the 16 "
                               "bytes the file has\n");
}

TEST(BadInput, SceneExportThatCannotWriteFailsBeforeLoading) {
  const fs::path folder = temp_dir();
  const CommandResult directory = run_cli("scenes --export corner " + folder.string());
  EXPECT_EQ(directory.exit_code, 2);
  EXPECT_EQ(directory.output, "aolab: cannot write '" + folder.string() + "': is a directory\n");
  const CommandResult proc = run_cli("scenes --export corner /proc/x.glb");
  EXPECT_EQ(proc.exit_code, 2);
  EXPECT_TRUE(contains(proc.output, "aolab: cannot write '/proc/x.glb': ")) << proc.output;
  EXPECT_FALSE(contains(proc.output, "wrote")) << proc.output;
}

TEST(BadInput, ASecondBenchIntoALockedFolderIsRefused) {
  setenv("AOLAB_CACHE_DIR", temp_dir().c_str(), 1);
  const fs::path sweep = write_file(
      temp_dir() / "tiny.yaml", "name: tiny\nframes: 1\nwarmup: 0\nreference: {rays: 8}\ntechniques: {alchemy: " + kConfig +
                                    "}\nseries: [{name: one, scenes: {corner: [front]}, sizes: [16x9]}]\n");
  const fs::path out = temp_dir() / "bench";
  fs::create_directories(out);
  const FolderLock held(out);  // as a first run would hold it
  const CommandResult result = run_cli("bench " + sweep.string() + " --no-report --out " + out.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output, (out / ".lock").string() + ": error: another 'aolab bench' (pid " +
                               std::to_string(getpid()) +
                               ") is writing to this folder: wait for it to finish, or give another --out\n");
  EXPECT_FALSE(fs::exists(out / "results.jsonl"));
  unsetenv("AOLAB_CACHE_DIR");
}

TEST(BadInput, AnUnwritableCacheWarnsAndStillWritesTheReference) {
  const fs::path not_a_folder = write_file(temp_dir() / "cache", "a file");
  setenv("AOLAB_CACHE_DIR", not_a_folder.c_str(), 1);
  const fs::path out = temp_dir() / "out";
  const CommandResult result = run_cli("reference " + kConfig + " --size 16x9 --rays 4 --out " + out.string());
  unsetenv("AOLAB_CACHE_DIR");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(contains(result.output, "aolab: warning: the reference cache " + (not_a_folder / "reference").string() +
                                          " cannot be written (Not a directory): tracing without it"))
      << result.output;
  EXPECT_TRUE(fs::exists(out / "reference.pfm"));
}

TEST(BadInput, AnUnwritableOutIsAnErrorBeforeRendering) {
  const fs::path file = write_file(temp_dir() / "afile", "");
  const CommandResult run = run_cli("run " + kConfig + kSmallRun + " --out " + (file / "sub").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.output, "aolab: --out '" + (file / "sub").string() + "': cannot write there: Not a directory\n");
  const CommandResult reference = run_cli("reference " + kConfig + " --size 16x9 --out " + file.string());
  EXPECT_EQ(reference.exit_code, 2);
  EXPECT_EQ(reference.output, "aolab: --out '" + file.string() + "': cannot write there: Not a directory\n");
  const CommandResult bench = run_cli("bench " AOLAB_SOURCE_DIR "/configs/bench/quick.yaml --out ''");
  EXPECT_EQ(bench.exit_code, 2);
  EXPECT_EQ(bench.output, "aolab: --out '': cannot write there: the path is empty\n");
}

TEST(BadInput, CountsAndSweepGridsHaveUpperBounds) {
  const CommandResult rays = run_cli("reference " + kConfig + " --rays 2147483647");
  EXPECT_EQ(rays.exit_code, 2);
  EXPECT_EQ(rays.output, "aolab: --rays expects an integer from 1 to 1048576, got '2147483647'\n");
  const CommandResult frames = run_cli("run " + kConfig + " --frames 2147483647");
  EXPECT_EQ(frames.exit_code, 2);
  EXPECT_EQ(frames.output, "aolab: --frames expects an integer from 1 to 100000, got '2147483647'\n");
  const fs::path sweep = write_file(temp_dir() / "big.yaml", "techniques: {alchemy: " + kConfig +
                                                                 "}\nseries: [{name: big, scenes: {corner: [front]}, "
                                                                 "sizes: [16x9],\n  grid: {ao.radius: {from: 1, to: 1000, step: 1}, "
                                                                 "ao.samples: {from: 1, to: 1000, step: 1}}}]\n");
  const CommandResult grid = run_cli("bench " + sweep.string() + " --out " + (temp_dir() / "b").string());
  EXPECT_EQ(grid.exit_code, 2);
  EXPECT_EQ(grid.output, sweep.string() +
                             ":3:9: error: series 'big' has 1000000 combinations (1 techniques x 1 scene views x 1 sizes x "
                             "1000000 grid points); a series may have at most 10000\n");
}

TEST(BadInput, ErrorsPointAtWhatTheUserTyped) {
  const CommandResult nested = run_cli("run " + kConfig + " --set ao.smaples.x=4");
  EXPECT_EQ(nested.exit_code, 2);
  EXPECT_EQ(nested.output, "--set ao.smaples.x=4: error: unknown parameter 'ao.smaples' of plugin 'alchemy' (did you mean 'samples'?)\n");
  const CommandResult size = run_cli("run " + kConfig + " --size 64x0");
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_TRUE(size.output.starts_with("--size 64x0: error: output.height")) << size.output;
  const CommandResult scene = run_cli("run " + kConfig + " --scene nowhere.obj");
  EXPECT_EQ(scene.exit_code, 2);
  EXPECT_TRUE(scene.output.starts_with("--scene nowhere.obj: error: scene file 'nowhere.obj' not found")) << scene.output;
  const CommandResult view = run_cli("run " + kConfig + " --scene corner --view 'front, eye: [0,0,0]'");
  EXPECT_EQ(view.exit_code, 2);
  EXPECT_TRUE(view.output.starts_with("--view front, eye: [0,0,0]: error: unknown view 'front, eye: [0,0,0]'"))
      << view.output;
  const CommandResult swallowed = run_cli("run " + kConfig + " --out --dump");
  EXPECT_EQ(swallowed.exit_code, 2);
  EXPECT_EQ(swallowed.output, "aolab: --out expects a value, got the option '--dump'\n");
}

TEST(BadInput, ASweepGridKeyBelowAParameterPointsAtTheSweepLine) {
  const fs::path sweep = write_file(temp_dir() / "nested.yaml", "techniques: {alchemy: " + kConfig +
                                                                    "}\nseries: [{name: s, scenes: {corner: [front]}, "
                                                                    "sizes: [16x9],\n  grid: {ao.smaples.x: [4]}}]\n");
  const CommandResult result = run_cli("bench " + sweep.string() + " --out " + (temp_dir() / "b").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(result.output.starts_with(sweep.string() + ":3:25: error: technique 'alchemy': unknown parameter 'ao.smaples'"))
      << result.output;
}

TEST(BadInput, TheFirstFrameRecordsNoImpossibleGlTime) {
  const fs::path out = temp_dir() / "out";
  const CommandResult result = run_cli("run " + kConfig + kSmallRun + " --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string timings = read_text(out / "timings.json");
  const std::size_t gbuffer = timings.find("\"name\": \"gbuffer\"");
  ASSERT_NE(gbuffer, std::string::npos) << timings;
  const std::size_t wall_at = timings.find("\"wall_ms_median\": ", gbuffer) + 18;
  const std::size_t gl_at = timings.find("\"gl_ms_median\": ", gbuffer) + 16;
  const double wall = std::stod(timings.substr(wall_at));
  if (timings.compare(gl_at, 4, "null") != 0) {
    EXPECT_LE(std::stod(timings.substr(gl_at)), 2 * wall + 1) << timings;
  }
}

TEST(BadInput, ScenesWithoutTrianglesAreRefused) {
  const fs::path points = write_file(temp_dir() / "points.obj", kTriangle + "p 1 2 3\n");
  const CommandResult obj = run_cli("run " + kConfig + kSmallRun + " --scene " + points.string());
  EXPECT_EQ(obj.exit_code, 2);
  EXPECT_TRUE(contains(obj.output, points.string() + ": error: the scene has no triangles to render\n")) << obj.output;
  EXPECT_FALSE(contains(obj.output, "GL_INVALID_VALUE")) << obj.output;
  const fs::path gltf = write_file(temp_dir() / "empty.gltf", R"({"asset": {"version": "2.0"}})");
  const CommandResult empty = run_cli("run " + kConfig + kSmallRun + " --scene " + gltf.string());
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_EQ(empty.output, gltf.string() + ": error: the scene has no triangles to render\n");
}

TEST(BadInput, NamesAndMessagesWithAnyBytes) {
  const fs::path obj = write_file(temp_dir() / "latin1.obj", "o caf\xE9\n" + kTriangle + "f 1 2 3\n");
  const fs::path glb = temp_dir() / "latin1.glb";
  const CommandResult exported = run_cli("scenes --export " + obj.string() + " " + glb.string());
  EXPECT_EQ(exported.exit_code, 0) << exported.output;
  EXPECT_TRUE(contains(read_text(glb), "caf\xEF\xBF\xBD"));
  const fs::path config = write_file(temp_dir() / "key.yaml", read_text(kConfig) + "\"bad\\nkey\\x01\": 1\n");
  const CommandResult key = run_cli("run " + config.string());
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_EQ(line_count(key.output), 1) << key.output;
  EXPECT_TRUE(contains(key.output, "unknown key 'bad\\nkey\\x01'")) << key.output;
  const fs::path deep = write_file(temp_dir() / "deep.yaml", std::string(3000, '[') + std::string(3000, ']') + "\n");
  const CommandResult nested = run_cli("run " + deep.string());
  EXPECT_EQ(nested.exit_code, 2);
  EXPECT_TRUE(nested.output.starts_with(deep.string() + ":")) << nested.output;
  EXPECT_TRUE(contains(nested.output, ": error: YAML nested too deeply (500 levels)\n")) << nested.output;
  const CommandResult radius = run_cli("reference " + kConfig + " --radius inf");
  EXPECT_EQ(radius.exit_code, 2);
  EXPECT_EQ(radius.output, "aolab: --radius expects a finite number > 0, got 'inf'\n");
  const fs::path folder = temp_dir() / "folder.obj";
  fs::create_directories(folder);
  const CommandResult directory = run_cli("run " + kConfig + " --scene " + folder.string());
  EXPECT_EQ(directory.exit_code, 2);
  EXPECT_TRUE(contains(directory.output, "cannot be read: " + folder.string() + " is a directory, not a file"))
      << directory.output;
}

TEST(BadInput, AGltfBufferNamingAFifoIsRefusedNotRead) {
  const fs::path folder = temp_dir();
  ASSERT_EQ(mkfifo((folder / "pipe.bin").c_str(), 0600), 0);
  const fs::path gltf = write_file(folder / "fifo.gltf",
                                   R"({"asset": {"version": "2.0"}, "buffers": [{"uri": "pipe.bin", "byteLength": 36}]})");
  const CommandResult result = run_cli("scenes --export " + gltf.string() + " " + (folder / "x.glb").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(contains(result.output, gltf.string() + ": error: cannot read glTF: ")) << result.output;
  EXPECT_TRUE(contains(result.output, "is not a regular file (a FIFO, socket or device)")) << result.output;
}

TEST(WrongCommand, ASweepGivenToRunAndAPipelineGivenToBenchSayWhatTheyAre) {
  const std::string sweep = AOLAB_SOURCE_DIR "/configs/bench/quick.yaml";
  const CommandResult run = run_cli("run " + sweep);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.output, sweep + ":3:1: error: this is a sweep file (it has 'series:'), not a pipeline: run it with "
                        "`aolab bench " + sweep + "`\n");
  const CommandResult bench = run_cli("bench " + kConfig);
  EXPECT_EQ(bench.exit_code, 2);
  EXPECT_EQ(bench.output, kConfig + ":5:1: error: this is a pipeline (it has 'passes:'), not a sweep file: render it "
                          "with `aolab run " + kConfig + "`, or name it under a sweep's 'techniques:'\n");
}

}  // namespace
}  // namespace aolab::test
