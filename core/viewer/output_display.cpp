#include "viewer/output_display.hpp"

#include "gl/texture_format.hpp"

namespace aolab {

namespace {

constexpr float kErrorRange = 0.5f;

DisplayMode mode_of(const Renderer::Output& output) {
  if (output.slot == "depth") return DisplayMode::Depth;
  if (output.slot == "normal") return DisplayMode::Normal;
  switch (gl_format(output.texture.format).channels) {
    case 1:
      return DisplayMode::Visibility;
    case 2:
      return DisplayMode::TwoChannel;
    default:
      return DisplayMode::Color;
  }
}

}  // namespace

std::vector<DisplayChoice> display_choices(const Renderer& renderer) {
  const Texture final_output = renderer.final_output();
  std::vector<DisplayChoice> choices{{"final", final_output, DisplayMode::Color}};
  for (const Renderer::Output& output : renderer.outputs()) {
    DisplayChoice choice{output.pass + "." + output.slot, output.texture, mode_of(output)};
    if (output.texture.id == final_output.id) choices.front().mode = choice.mode;
    choices.push_back(std::move(choice));
  }
  for (const std::string& label : renderer.inspectable()) choices.push_back({label, {}, DisplayMode::Visibility, true});
  choices.push_back({kReferenceChoice, {}, DisplayMode::Visibility});
  choices.push_back({kErrorChoice, {}, DisplayMode::SignedError});
  return choices;
}

UploadedImage::~UploadedImage() {
  if (texture_.id) glDeleteTextures(1, &texture_.id);
}

void UploadedImage::upload(const Image& image) {
  if (texture_.width != image.width || texture_.height != image.height) {
    if (texture_.id) glDeleteTextures(1, &texture_.id);
    glCreateTextures(GL_TEXTURE_2D, 1, &texture_.id);
    glTextureStorage2D(texture_.id, 1, GL_R32F, image.width, image.height);
    texture_ = {texture_.id, image.width, image.height, Format::R32F, 1, 0};
  }
  glTextureSubImage2D(texture_.id, 0, 0, 0, image.width, image.height, GL_RED, GL_FLOAT, image.pixels.data());
}

OutputDisplay::OutputDisplay(ProgramCache& programs)
    : programs_(programs), program_(programs.get("common/fullscreen.vert", "viewer/display.frag")) {
  glCreateVertexArrays(1, &vertex_array_);
}

OutputDisplay::~OutputDisplay() { glDeleteVertexArrays(1, &vertex_array_); }

void OutputDisplay::draw(const DisplayChoice& choice, const Camera& camera, int width, int height, glm::vec2 image_band,
                         const SecondImage& second) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(programs_.gl_program(program_));
  const auto location = [&](const char* name) { return programs_.uniform_location(program_, name); };
  glBindTextureUnit(0, choice.texture.id);
  glUniform1i(location("u_image"), 0);
  glBindTextureUnit(1, second.texture.id);
  glUniform1i(location("u_second"), 1);
  glUniform2f(location("u_second_band"), second.band.x, second.band.y);
  glUniform1i(location("u_mode"), static_cast<int>(choice.mode));
  glUniform1i(location("u_channels"), static_cast<int>(gl_format(choice.texture.format).channels));
  glUniform2f(location("u_viewport_size"), static_cast<float>(width), static_cast<float>(height));
  glUniform2f(location("u_image_band"), image_band.x, image_band.y);
  glUniform1f(location("u_near"), camera.near);
  glUniform1f(location("u_far"), camera.far);
  glUniform1f(location("u_error_range"), kErrorRange);
  glBindVertexArray(vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace aolab
