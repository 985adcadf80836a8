#include "viewer/output_display.hpp"

#include "gl/texture_format.hpp"

#include <cmath>
#include <string>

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

OutputDisplay::OutputDisplay(ProgramCache& programs) : programs_(programs) {
  for (int mode = static_cast<int>(DisplayMode::Visibility); mode < kDisplayModeCount; ++mode)
    mapped_[static_cast<std::size_t>(mode)] =
        programs.get("common/fullscreen.vert", "viewer/display.frag", {"DISPLAY_MODE " + std::to_string(mode)});
  glCreateVertexArrays(1, &vertex_array_);
  glCreateFramebuffers(1, &read_framebuffer_);
}

OutputDisplay::~OutputDisplay() {
  glDeleteFramebuffers(1, &read_framebuffer_);
  glDeleteVertexArrays(1, &vertex_array_);
}

void OutputDisplay::draw(const DisplayChoice& choice, const Camera& camera, int width, int height, glm::vec2 image_band,
                         const SecondImage& second) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);  // where the panels are drawn next
  if (choice.texture.format == Format::RGBA32UI) return;  // packed data: no colours to show
  if (choice.mode == DisplayMode::Color)
    blit(choice.texture, width, height, image_band);
  else
    draw_mapped(choice, camera, width, height, image_band, second);
}

// Nearest texels at the pixel centres, as the programs' texel_of picks them.
void OutputDisplay::blit(const Texture& image, int width, int height, glm::vec2 image_band) {
  const int image_width = image.level_width(), image_height = image.level_height();
  const int band_x = static_cast<int>(std::lround(image_band.x * static_cast<float>(image_width)));
  const int band_y = static_cast<int>(std::lround(image_band.y * static_cast<float>(image_height)));
  glNamedFramebufferTexture(read_framebuffer_, GL_COLOR_ATTACHMENT0, image.id, image.level);
  glBlitNamedFramebuffer(read_framebuffer_, 0, band_x, band_y, image_width - band_x, image_height - band_y, 0, 0, width,
                         height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void OutputDisplay::draw_mapped(const DisplayChoice& choice, const Camera& camera, int width, int height,
                                glm::vec2 image_band, const SecondImage& second) {
  const ProgramId program = mapped_[static_cast<std::size_t>(choice.mode)];
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(programs_.gl_program(program));
  const auto location = [&](const char* name) { return programs_.uniform_location(program, name); };
  glBindTextureUnit(0, choice.texture.id);
  glUniform1i(location("u_image"), 0);
  glBindTextureUnit(1, second.texture.id);
  glUniform1i(location("u_second"), 1);
  glUniform2f(location("u_second_band"), second.band.x, second.band.y);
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
