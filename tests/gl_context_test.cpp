#include "gl/context.hpp"
#include "test_support.hpp"

#include <glad/gl.h>
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cstdio>

namespace aolab {
namespace {

void store_an_empty_buffer() {
  GLuint buffer = 0;
  glCreateBuffers(1, &buffer);
  glNamedBufferStorage(buffer, 0, nullptr, 0);
  glDeleteBuffers(1, &buffer);
}

TEST(GlContext, AGlErrorFailsTheTestThatCausedIt) {
  test::ensure_gl_context();
  EXPECT_NONFATAL_FAILURE(store_an_empty_buffer(), "GL error: GL_INVALID_VALUE in glNamedBufferStorage");
  // The error flag stays set after the callback; cleared here, it cannot reach the next test.
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(GlContext, OsmesaContextNamesBackendRendererAndVersion) {
  const std::unique_ptr<GlContext> context = create_osmesa_context();
  const std::string& renderer = context->renderer();
  const std::size_t separator = renderer.find(" / ");
  ASSERT_NE(separator, std::string::npos) << renderer;
  EXPECT_GT(separator, 0u) << "empty GL_RENDERER: " << renderer;
  int major = 0;
  int minor = 0;
  ASSERT_EQ(std::sscanf(renderer.c_str() + separator + 3, "%d.%d", &major, &minor), 2) << renderer;
  EXPECT_GE(major * 10 + minor, 45) << renderer;
}

TEST(GlContext, OsmesaContextIsCurrentCoreProfile) {
  const std::unique_ptr<GlContext> context = create_osmesa_context();
  context->make_current();
  GLint major = 0;
  GLint minor = 0;
  GLint profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 45);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace aolab
