#include "pipeline/reduced_geometry.hpp"

#include "gl/texture_format.hpp"

#include <cmath>

namespace aolab {
namespace {

bool has_one_channel(Format format) { return gl_format(format).channels == 1; }

std::vector<std::string> downsample_defines(float scale, bool with_normals) {
  std::vector<std::string> list = {"FACTOR " + std::to_string(std::lround(1.0f / scale))};
  if (with_normals) list.emplace_back("WITH_NORMALS");
  return list;
}

}  // namespace

int reduced_size(int size, float scale) { return static_cast<int>(std::ceil(static_cast<double>(size) * scale)); }

ReducedGeometry::ReducedGeometry(Host& host, float scale, Texture full_depth, Texture full_normal)
    : host_(host), full_depth_(full_depth), full_normal_(full_normal),
      depth_(host.acquire(Format::R32F, reduced_size(full_depth.width, scale), reduced_size(full_depth.height, scale))),
      downsample_(host.program("common/reduce_geometry.frag", downsample_defines(scale, static_cast<bool>(full_normal)))) {
  if (full_normal_) {
    normal_ = host.acquire(Format::RGBA16F, depth_.width, depth_.height);
    key_ = host.acquire(Format::R32UI, depth_.width, depth_.height);
  }
  for (bool one_channel : {false, true})
    upsample_[one_channel] = host.program("common/joint_bilateral_upsample.frag",
                                          upsample_defines(one_channel ? Format::R16F : Format::RGBA16F));
}

void ReducedGeometry::downsample(const Frame& frame) {
  DrawArgs args{.textures = {{"full_depth", full_depth_}, {"full_normal", full_normal_}}, .targets = {depth_}};
  if (normal_) args.targets.insert(args.targets.end(), {normal_, key_});
  host_.fullscreen(frame, downsample_, args);
}

void ReducedGeometry::upsample(const Frame& frame, const Texture& reduced, const Texture& full) {
  DrawArgs args{.textures = upsample_textures(), .targets = {full}};
  args.textures.push_back({"low_image", reduced});
  host_.fullscreen(frame, upsample_[has_one_channel(reduced.format)], args);
}

std::vector<std::string> ReducedGeometry::upsample_defines(Format format) const {
  std::vector<std::string> list = {"UPSAMPLED"};
  if (full_normal_) list.emplace_back("UPSAMPLE_NORMALS");
  if (has_one_channel(format)) list.emplace_back("UPSAMPLE_ONE_CHANNEL");
  return list;
}

std::vector<NamedTexture> ReducedGeometry::upsample_textures() const {
  if (full_normal_) return {{"upsample_depth", full_depth_}, {"upsample_normal", full_normal_}, {"upsample_key", key_}};
  return {{"upsample_depth", full_depth_}, {"upsample_low_depth", depth_}};
}

}  // namespace aolab
