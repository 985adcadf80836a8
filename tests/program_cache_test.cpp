#include "gl/context.hpp"
#include "shader/program_cache.hpp"
#include "shader/shader_search_path.hpp"
#include "shader/shader_source.hpp"

#include <glad/gl.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <optional>

namespace aolab {
namespace {

namespace fs = std::filesystem;

using Rgba = std::array<int, 4>;
constexpr Rgba kRed{255, 0, 0, 255};
constexpr Rgba kGreen{0, 255, 0, 255};
constexpr Rgba kBlue{0, 0, 255, 255};

constexpr const char* kFullscreenVertex = R"(#version 450 core
void main() {
  vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

constexpr const char* kShadeFragment = R"(#version 450 core
#include "lib/color.glsl"
out vec4 color;
void main() { color = shade(); }
)";

std::string color_library(const char* return_line) {
  return std::string("// the colour every pixel gets\nvec4 shade() {\n") + return_line + "\n}\n";
}

testing::AssertionResult starts_with(const std::string& text, const std::string& prefix) {
  if (text.starts_with(prefix)) return testing::AssertionSuccess();
  return testing::AssertionFailure() << "'" << text << "' does not start with '" << prefix << "'";
}

// A fresh folder of shader files per test.
class ShaderFolder : public testing::Test {
 protected:
  void SetUp() override {
    const std::string name = testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ = fs::absolute(fs::temp_directory_path() / ("aolab_" + name + "_" + std::to_string(getpid())))
                .lexically_normal();
    fs::remove_all(root_);
    fs::create_directories(root_ / "lib");
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path write(const std::string& relative, const std::string& text) const {
    std::ofstream(root_ / relative, std::ios::binary | std::ios::trunc) << text;
    return root_ / relative;
  }

  ShaderSearchPath search_path() const { return ShaderSearchPath({root_}); }

  fs::path root_;
};

// A 4x4 RGBA8 framebuffer that one full-screen triangle covers.
class TinyTarget {
 public:
  TinyTarget() {
    glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
    glTextureStorage2D(texture_, 1, GL_RGBA8, kSize, kSize);
    glCreateFramebuffers(1, &framebuffer_);
    glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, texture_, 0);
    glCreateVertexArrays(1, &vertex_array_);
  }
  ~TinyTarget() {
    glDeleteVertexArrays(1, &vertex_array_);
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &texture_);
  }
  TinyTarget(const TinyTarget&) = delete;
  TinyTarget& operator=(const TinyTarget&) = delete;

  // The colour of the first pixel; every pixel is expected to have it.
  Rgba draw(GLuint program) const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, kSize, kSize);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindVertexArray(vertex_array_);
    glUseProgram(program);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    std::array<std::array<GLubyte, 4>, kSize * kSize> pixels{};
    glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    EXPECT_TRUE(std::all_of(pixels.begin(), pixels.end(), [&](const auto& pixel) { return pixel == pixels[0]; }));
    return {pixels[0][0], pixels[0][1], pixels[0][2], pixels[0][3]};
  }

 private:
  static constexpr int kSize = 4;
  GLuint texture_ = 0;
  GLuint framebuffer_ = 0;
  GLuint vertex_array_ = 0;
};

class ProgramCacheTest : public ShaderFolder {
 protected:
  static void SetUpTestSuite() { context_ = create_osmesa_context(); }
  static void TearDownTestSuite() { context_.reset(); }

  void SetUp() override {
    ShaderFolder::SetUp();
    context_->make_current();
    write("fullscreen.vert", kFullscreenVertex);
  }

  static inline std::unique_ptr<GlContext> context_;
};

TEST_F(ProgramCacheTest, EditedIncludeIsRebuiltAndBrokenOneKeepsLastGoodProgram) {
  write("main.frag", kShadeFragment);
  const fs::path library = write("lib/color.glsl", color_library("  return vec4(1.0, 0.0, 0.0, 1.0);"));
  ProgramCache cache(search_path());
  const TinyTarget target;
  const ProgramId id = cache.get("fullscreen.vert", "main.frag");
  EXPECT_EQ(target.draw(cache.gl_program(id)), kRed);
  EXPECT_TRUE(cache.reload_changed().rebuilt.empty());

  // Same size and modification time: only the content tells the edit apart.
  const fs::file_time_type written = fs::last_write_time(library);
  write("lib/color.glsl", color_library("  return vec4(0.0, 1.0, 0.0, 1.0);"));
  fs::last_write_time(library, written);
  ProgramCache::ReloadResult edited = cache.reload_changed();
  EXPECT_EQ(edited.rebuilt, std::vector<ProgramId>{id});
  EXPECT_TRUE(edited.errors.empty());
  EXPECT_EQ(target.draw(cache.gl_program(id)), kGreen);

  const GLuint last_good = cache.gl_program(id);
  write("lib/color.glsl", color_library("  return vec4(0.0, 0.0, 1.0, 1.0) +;"));
  ProgramCache::ReloadResult broken = cache.reload_changed();
  EXPECT_TRUE(broken.rebuilt.empty());
  ASSERT_EQ(broken.errors.size(), 1u);
  EXPECT_TRUE(starts_with(broken.errors[0], library.string() + ":3: ")) << broken.errors[0];
  EXPECT_EQ(cache.gl_program(id), last_good);
  EXPECT_EQ(target.draw(cache.gl_program(id)), kGreen);
  EXPECT_TRUE(cache.reload_changed().errors.empty()) << "an unchanged broken file is reported once";

  write("lib/color.glsl", color_library("  return vec4(0.0, 0.0, 1.0, 1.0);"));
  EXPECT_EQ(cache.reload_changed().rebuilt, std::vector<ProgramId>{id});
  EXPECT_EQ(target.draw(cache.gl_program(id)), kBlue);
}

TEST_F(ProgramCacheTest, SameArgumentsGiveSameProgram) {
  write("main.frag", kShadeFragment);
  write("lib/color.glsl", color_library("  return vec4(1.0, 0.0, 0.0, 1.0);"));
  ProgramCache cache(search_path());
  const ProgramId id = cache.get("fullscreen.vert", "main.frag");
  EXPECT_NE(id, 0u);
  EXPECT_EQ(cache.get("fullscreen.vert", "main.frag"), id);
}

TEST_F(ProgramCacheTest, DefinesReachTheShader) {
  write("main.frag", kShadeFragment);
  write("lib/color.glsl", R"(vec4 shade() {
#ifdef GREEN
  return vec4(0.0, 1.0, 0.0, 1.0);
#else
  return vec4(1.0, 0.0, 0.0, 1.0);
#endif
}
)");
  ProgramCache cache(search_path());
  const TinyTarget target;
  const ProgramId plain = cache.get("fullscreen.vert", "main.frag");
  const ProgramId green = cache.get("fullscreen.vert", "main.frag", {"GREEN"});
  EXPECT_NE(plain, green);
  EXPECT_EQ(target.draw(cache.gl_program(plain)), kRed);
  EXPECT_EQ(target.draw(cache.gl_program(green)), kGreen);
}

TEST_F(ProgramCacheTest, FileIncludedTwiceIsReadOnceAndListed) {
  write("main.frag", R"(#version 450 core
#include "lib/color.glsl"
#include "lib/brighter.glsl"
out vec4 color;
void main() { color = brighter(); }
)");
  write("lib/color.glsl", color_library("  return vec4(0.5, 0.0, 0.0, 1.0);"));
  write("lib/brighter.glsl", "#include \"color.glsl\"\nvec4 brighter() { return shade() * 2.0; }\n");
  ProgramCache cache(search_path());
  const TinyTarget target;
  const ProgramId id = cache.get("fullscreen.vert", "main.frag");
  EXPECT_EQ(target.draw(cache.gl_program(id)), kRed);
  const std::vector<fs::path> expected{root_ / "fullscreen.vert", root_ / "main.frag", root_ / "lib/color.glsl",
                                       root_ / "lib/brighter.glsl"};
  EXPECT_EQ(cache.files(id), expected);
}

TEST_F(ProgramCacheTest, ErrorAfterIncludeNamesLineOfIncludingFile) {
  const fs::path main = write("main.frag", R"(#version 450 core
#include "lib/color.glsl"
out vec4 color;
void main() {
  color = undefined_colour;
}
)");
  write("lib/color.glsl", color_library("  return vec4(1.0, 0.0, 0.0, 1.0);"));
  ProgramCache cache(search_path());
  try {
    cache.get("fullscreen.vert", "main.frag");
    FAIL() << "compiled a shader with an undefined name";
  } catch (const ShaderError& error) {
    EXPECT_TRUE(starts_with(error.what(), main.string() + ":5: ")) << error.what();
  }
}

TEST_F(ProgramCacheTest, MissingIncludeNamesIncludingFileAndLine) {
  const fs::path main = write("main.frag", "#version 450 core\n\n#include \"lib/missing.glsl\"\n");
  ProgramCache cache(search_path());
  try {
    cache.get("fullscreen.vert", "main.frag");
    FAIL() << "a missing include went unnoticed";
  } catch (const ShaderError& error) {
    EXPECT_EQ(error.what(), main.string() + ":3: cannot find include 'lib/missing.glsl'");
  }
}

TEST_F(ProgramCacheTest, UniformLocationsFollowTheProgram) {
  write("main.frag", "#version 450 core\nuniform vec4 u_tint;\nout vec4 color;\nvoid main() { color = u_tint; }\n");
  ProgramCache cache(search_path());
  const TinyTarget target;
  const ProgramId id = cache.get("fullscreen.vert", "main.frag");
  const int tint = cache.uniform_location(id, "u_tint");
  EXPECT_EQ(tint, glGetUniformLocation(cache.gl_program(id), "u_tint"));
  EXPECT_EQ(cache.uniform_location(id, "u_unused"), -1);
  glProgramUniform4f(cache.gl_program(id), tint, 0.0f, 0.0f, 1.0f, 1.0f);
  EXPECT_EQ(target.draw(cache.gl_program(id)), kBlue);
}

using ShaderSourceTest = ShaderFolder;

TEST_F(ShaderSourceTest, VersionStaysFirstThenDefinesThenLineDirectives) {
  const fs::path main = write("main.frag", "// comment\n#version 450 core\n#include \"lib/a.glsl\"\nvoid main() {}\n");
  write("lib/a.glsl", "float a() { return 1.0; }\n");
  const std::vector<std::string> defines{"FAST", "TAPS 8"};
  const ShaderSource source = expand_shader(main, search_path(), defines);
  EXPECT_EQ(source.text,
            "#version 450 core\n"
            "#define FAST\n"
            "#define TAPS 8\n"
            "#line 1 0\n"
            "// comment\n"
            "\n"
            "#line 1 1\n"
            "float a() { return 1.0; }\n"
            "#line 4 0\n"
            "void main() {}\n");
  ASSERT_EQ(source.files.size(), 2u);
  EXPECT_EQ(source.files[0].path, main);
  EXPECT_EQ(source.files[1].path, root_ / "lib/a.glsl");
}

TEST_F(ShaderSourceTest, IncludeCycleNamesTheChain) {
  const fs::path a = write("lib/a.glsl", "#include \"b.glsl\"\n");
  const fs::path b = write("lib/b.glsl", "\n#include \"a.glsl\"\n");
  try {
    expand_shader(a, search_path());
    FAIL() << "an include cycle went unnoticed";
  } catch (const ShaderError& error) {
    EXPECT_EQ(error.what(), b.string() + ":2: include cycle: " + a.string() + " -> " + b.string() + " -> " + a.string());
  }
}

TEST(ShaderLog, NvidiaAndMesaLinesMapToFiles) {
  const ShaderSource source{"", {{"/shaders/main.frag", 0}, {"/shaders/lib/color.glsl", 0}}};
  EXPECT_EQ(source.map_log("1(3) : error C1008: undefined variable \"x\""),
            "/shaders/lib/color.glsl:3: error C1008: undefined variable \"x\"");
  EXPECT_EQ(source.map_log("0:12(5): error: `x' undeclared\n0:2(1): warning: unused"),
            "/shaders/main.frag:12: error: `x' undeclared\n/shaders/main.frag:2: warning: unused");
  EXPECT_EQ(source.map_log("7(3) : error C0000: no such string"), "7(3) : error C0000: no such string");
}

using ShaderSearchPathTest = ShaderFolder;

TEST_F(ShaderSearchPathTest, FirstRootHoldingTheFileWins) {
  fs::create_directories(root_ / "first");
  fs::create_directories(root_ / "second/common");
  write("second/common/x.glsl", "");
  const ShaderSearchPath paths({root_ / "first", root_ / "second"});
  EXPECT_EQ(paths.resolve("common/x.glsl"), root_ / "second/common/x.glsl");
  fs::create_directories(root_ / "first/common");
  write("first/common/x.glsl", "");
  EXPECT_EQ(paths.resolve("common/x.glsl"), root_ / "first/common/x.glsl");
}

TEST_F(ShaderSearchPathTest, MissingFileNamesEveryRoot) {
  const ShaderSearchPath paths({root_ / "first", root_ / "second"});
  try {
    paths.resolve("nope.glsl");
    FAIL() << "resolved a file that does not exist";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(error.what(), "shader 'nope.glsl' not found in: " + (root_ / "first").string() + ", " +
                                (root_ / "second").string());
  }
}

// Other tests of the same process may rely on AOLAB_SHADER_PATH: it is put back as it was.
TEST(ShaderSearchPathStandard, EnvironmentRootsComeFirst) {
  const char* previous = std::getenv("AOLAB_SHADER_PATH");
  const std::optional<std::string> saved = previous ? std::optional<std::string>(previous) : std::nullopt;
  setenv("AOLAB_SHADER_PATH", "/one:/two", 1);
  const ShaderSearchPath paths = ShaderSearchPath::standard();
  if (saved)
    setenv("AOLAB_SHADER_PATH", saved->c_str(), 1);
  else
    unsetenv("AOLAB_SHADER_PATH");
  ASSERT_GE(paths.roots().size(), 2u);
  EXPECT_EQ(paths.roots()[0], "/one");
  EXPECT_EQ(paths.roots()[1], "/two");
}

}  // namespace
}  // namespace aolab
