// Draws one image into the viewer's window: a pass output, the reference, or the signed error of
// the AO against the reference, each in the colours that suit it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "pipeline/renderer.hpp"
#include "shader/program_cache.hpp"

namespace aolab {

enum class DisplayMode { Color, Visibility, Depth, Normal, TwoChannel, SignedError, Difference };
inline constexpr int kDisplayModeCount = 7;

// What the viewer can show: "final", every computed pass output, the images passes inspect, then
// the reference and the error.
struct DisplayChoice {
  std::string label;  // "final", "ao.ao", "ao/level2", "reference", "error"
  Texture texture;    // for inspected images, the reference and the error: filled in when shown
  DisplayMode mode;
  bool inspected = false;  // one of Renderer::inspectable()
};
std::vector<DisplayChoice> display_choices(const Renderer& renderer);
inline constexpr const char* kReferenceChoice = "reference";
inline constexpr const char* kErrorChoice = "error";

// A float image as a GL texture (1 channel: R32F), for images computed on the CPU.
class UploadedImage {
 public:
  UploadedImage() = default;
  ~UploadedImage();
  UploadedImage(const UploadedImage&) = delete;
  UploadedImage& operator=(const UploadedImage&) = delete;
  void upload(const Image& image);  // 1-channel images only
  Texture texture() const { return texture_; }

 private:
  Texture texture_;
};

// What the SignedError and Difference modes compare the image with (the reference, B's image), and
// the fraction of its size on each side that is guard band.
struct SecondImage {
  Texture texture;
  glm::vec2 band{0.0f};
};

class OutputDisplay {
 public:
  explicit OutputDisplay(ProgramCache& programs);
  ~OutputDisplay();
  OutputDisplay(const OutputDisplay&) = delete;
  OutputDisplay& operator=(const OutputDisplay&) = delete;

  // Into the default framebuffer (within the scissor box, when the test is on), filling a viewport
  // of `width` x `height` pixels with the image less `image_band` (a fraction of its size) on each
  // side: the guard band. SignedError shows the image less `second` (the reference), Difference the
  // image less `second` (as grey values: the mean of the colour channels), both in the same
  // diverging colours. A colour image is blitted, the cheapest draw there is; the other modes each
  // run a program of their own.
  void draw(const DisplayChoice& choice, const Camera& camera, int width, int height, glm::vec2 image_band,
            const SecondImage& second = {});

 private:
  void blit(const Texture& image, int width, int height, glm::vec2 image_band);
  void draw_mapped(const DisplayChoice& choice, const Camera& camera, int width, int height, glm::vec2 image_band,
                   const SecondImage& second);

  ProgramCache& programs_;
  std::array<ProgramId, kDisplayModeCount> mapped_{};  // the program of each mode but Color
  GLuint vertex_array_ = 0;
  GLuint read_framebuffer_ = 0;  // the blitted image attached
};

}  // namespace aolab
