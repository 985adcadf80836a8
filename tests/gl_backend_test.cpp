// The GL backends without a GPU: the hardware decision from strings, the backend names, the timer
// ring, which clock comes first, and EGL on Mesa's surfaceless platform against OSMesa.
#include "bench/result_row.hpp"
#include "bench/row_cells.hpp"
#include "gl/context.hpp"
#include "gl/hardware.hpp"
#include "pipeline/timer_ring.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

const std::string kConfig = AOLAB_SOURCE_DIR "/configs/alchemy.yaml";
const std::string kTinyRun = " --size 64x36 --frames 1 --warmup 0";
// Mesa's llvmpipe through EGL whatever GPUs the machine has.
const std::string kSurfaceless = "EGL_PLATFORM=surfaceless ";

CommandResult run_cli_with(const std::string& environment, const std::string& arguments) {
  return run_command(environment + AOLAB_CLI + " " + arguments + " 2>&1");
}

TEST(GlBackend, SoftwareRasterizersAreNotHardware) {
  EXPECT_FALSE(is_hardware_renderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_FALSE(is_hardware_renderer("softpipe"));
  EXPECT_FALSE(is_hardware_renderer("Software Rasterizer"));
  EXPECT_FALSE(is_hardware_renderer("SWR (LLVM 6.0, 256 bits)"));
  EXPECT_FALSE(is_hardware_renderer("zink (llvmpipe (LLVM 15.0.6, 256 bits))"));
  EXPECT_FALSE(is_hardware_renderer(""));
  EXPECT_TRUE(is_hardware_renderer("NVIDIA GeForce GTX 970/PCIe/SSE2"));
  EXPECT_TRUE(is_hardware_renderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
  EXPECT_TRUE(is_hardware_renderer("AMD Radeon RX 6800 (navi21, LLVM 15.0.6, DRM 3.49, 6.1.0-13-amd64)"));
  EXPECT_TRUE(is_hardware_renderer("Mesa Intel(R) UHD Graphics 630 (CFL GT2)"));
}

TEST(GlBackend, MesasSoftwareEglDeviceIsNotHardware) {
  EXPECT_FALSE(is_hardware_egl_device("EGL_MESA_device_software EGL_EXT_device_drm_render_node"));
  EXPECT_TRUE(is_hardware_egl_device("EGL_EXT_device_drm EGL_EXT_device_drm_render_node"));
  EXPECT_TRUE(is_hardware_egl_device("EGL_NV_device_cuda EGL_EXT_device_drm EGL_EXT_device_query_name"));
}

TEST(GlBackend, BackendNamesRoundTrip) {
  for (Backend backend : {Backend::Auto, Backend::Osmesa, Backend::Egl, Backend::Glfw})
    EXPECT_EQ(backend_named(backend_name(backend)), backend);
  EXPECT_EQ(backend_named("vulkan"), std::nullopt);
}

// Ten frames through a ring of four, read at once, later, or only when a slot comes round again:
// every frame's time arrives once, in order.
TEST(TimerRing, EveryFrameIsReadOnceWhenEverItIsCollected) {
  ensure_gl_context();
  for (int collect_every : {1, 3, 100}) {
    TimerRing ring;
    std::vector<double> gl_ms;
    for (int frame = 0; frame < 10; ++frame) {
      ring.begin(gl_ms);
      glClearColor(0, 0, 0, 1);
      ring.end();
      ring.set_wall_ms(1e9);
      if ((frame + 1) % collect_every == 0) ring.collect(gl_ms, false);
    }
    ring.collect(gl_ms, true);
    EXPECT_EQ(gl_ms.size(), 10u) << "collected every " << collect_every << " frames";
    for (double ms : gl_ms) EXPECT_GE(ms, 0.0);
  }
}

TEST(TimerRing, AGlTimeLongerThanTheWallClockIsDropped) {
  ensure_gl_context();
  TimerRing ring;
  std::vector<double> gl_ms;
  ring.begin(gl_ms);
  ring.end();
  ring.set_wall_ms(-10.0);  // no GL time fits
  ring.collect(gl_ms, true);
  EXPECT_TRUE(gl_ms.empty());
}

TEST(TimingClock, GpuTimeComesFirstInTheBenchRowOnAGpu) {
  FrameTimings timings;
  timings.frame_ms = {10.0};
  timings.passes.push_back({"ao", "alchemy", {8.0, 9.0, 10.0}, {2.0, 3.0, 4.0}, {}});
  for (TimingClock clock : {TimingClock::Gpu, TimingClock::Wall}) {
    timings.clock = clock;
    ResultRow row;
    add_timing_cells(row, timings);
    EXPECT_EQ(row.text("clock"), clock == TimingClock::Gpu ? "gpu" : "wall");
    EXPECT_EQ(row.text("ao.primary_ms.median"), clock == TimingClock::Gpu ? "3" : "9");
    EXPECT_EQ(row.text("ao.wall_ms.median"), "9");
    EXPECT_EQ(row.text("ao.gl_ms.median"), "3");
  }
}

TEST(TimingClock, LlvmpipeRunsAreTimedByTheWallClock) {
  const fs::path out = temp_dir();
  const CommandResult result = run_cli("run " + kConfig + kTinyRun + " --backend osmesa --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(contains(result.output, "renderer: osmesa: llvmpipe")) << result.output;
  EXPECT_TRUE(contains(result.output, "wall ms        gl ms")) << result.output;
  std::ifstream json(out / "timings.json");
  const std::string text{std::istreambuf_iterator<char>(json), std::istreambuf_iterator<char>()};
  EXPECT_TRUE(contains(text, "\"clock\": \"wall\"")) << text;
}

double largest_difference(const Image& a, const Image& b) {
  EXPECT_EQ(a.pixels.size(), b.pixels.size());
  double largest = 0;
  for (std::size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i)
    largest = std::max(largest, static_cast<double>(std::abs(a.pixels[i] - b.pixels[i])));
  return largest;
}

TEST(EglBackend, SurfacelessRendersWhatOsmesaRenders) {
  const fs::path egl = temp_dir();
  const fs::path osmesa = temp_dir();
  const CommandResult egl_run =
      run_cli_with(kSurfaceless, "run " + kConfig + kTinyRun + " --dump --backend egl --out " + egl.string());
  ASSERT_EQ(egl_run.exit_code, 0) << egl_run.output;
  EXPECT_TRUE(contains(egl_run.output, "renderer: egl surfaceless: llvmpipe")) << egl_run.output;
  const CommandResult osmesa_run =
      run_cli("run " + kConfig + kTinyRun + " --dump --backend osmesa --out " + osmesa.string());
  ASSERT_EQ(osmesa_run.exit_code, 0) << osmesa_run.output;
  int compared = 0;
  for (const fs::directory_entry& file : fs::directory_iterator(osmesa)) {
    if (file.path().extension() != ".pfm") continue;
    EXPECT_LE(largest_difference(read_pfm(file.path()), read_pfm(egl / file.path().filename())), 1e-3)
        << file.path().filename();
    ++compared;
  }
  EXPECT_GE(compared, 3);
}

TEST(EglBackend, NoWorkingPlatformNamesWhatWasTried) {
  const CommandResult result = run_cli_with("__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json ",
                                            "run " + kConfig + kTinyRun + " --backend egl --out " + temp_dir().string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output,
            "aolab: EGL: no device or platform works; tried device platform: eglQueryDeviceStringEXT is missing: the "
            "EGL library has no device enumeration; surfaceless platform: eglGetPlatformDisplay: EGL_BAD_PARAMETER\n");
}

TEST(EglBackend, ADeviceBeyondTheListIsRefusedWithTheList) {
  const CommandResult result = run_cli("run " + kConfig + kTinyRun + " --device 1023 --out " + temp_dir().string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(result.output.starts_with("aolab: EGL: --device 1023 is not in the device list: 0 (")) << result.output;
  EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
}

TEST(EglBackend, AContextOlderThan45CoreNamesItsVersion) {
  const std::string old_gl = "MESA_GL_VERSION_OVERRIDE=4.1 ";
  const std::string run = "run " + kConfig + kTinyRun + " --out " + temp_dir().string();
  const CommandResult egl = run_cli_with(kSurfaceless + old_gl, run + " --backend egl");
  EXPECT_EQ(egl.exit_code, 2);
  EXPECT_TRUE(egl.output.starts_with(
      "aolab: EGL surfaceless: no OpenGL 4.5 core context; the context it gives is OpenGL 4.1 (Core Profile)"))
      << egl.output;
  const CommandResult osmesa = run_cli_with(old_gl, run + " --backend osmesa");
  EXPECT_EQ(osmesa.exit_code, 2);
  EXPECT_TRUE(osmesa.output.starts_with(
      "aolab: OSMesa: no OpenGL 4.5 core context; the context it gives is OpenGL 4.1 (Core Profile)"))
      << osmesa.output;
}

TEST(EglBackend, BackendOptionsThatCannotWorkAreUsageErrors) {
  const std::string run = "run " + kConfig + kTinyRun + " --out " + temp_dir().string();
  const CommandResult unknown = run_cli(run + " --backend vulkan");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.output, "aolab: --backend expects auto, osmesa, egl or glfw, got 'vulkan'\n");
  const CommandResult device = run_cli(run + " --backend osmesa --device 0");
  EXPECT_EQ(device.exit_code, 2);
  EXPECT_EQ(device.output, "aolab: --device picks an EGL device: it goes with --backend egl, not osmesa\n");
  const CommandResult no_display = run_cli_with("env -u DISPLAY -u WAYLAND_DISPLAY ", run + " --backend glfw");
  EXPECT_EQ(no_display.exit_code, 2);
  EXPECT_TRUE(no_display.output.starts_with("aolab: GLFW: cannot initialise: ")) << no_display.output;
  const CommandResult view = run_cli("view " + kConfig + " --backend egl");
  EXPECT_EQ(view.exit_code, 2);
  EXPECT_EQ(view.output, "aolab: 'view' renders in a window: it takes no --backend other than glfw, and no --device\n");
}

}  // namespace
}  // namespace aolab::test
