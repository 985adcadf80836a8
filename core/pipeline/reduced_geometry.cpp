#include "pipeline/reduced_geometry.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace aolab {
namespace {

std::vector<std::string> normal_define(bool with_normals) {
  if (with_normals) return {"WITH_NORMALS"};
  return {};
}

std::vector<std::string> upsample_defines(bool with_normals, bool one_channel) {
  std::vector<std::string> list = normal_define(with_normals);
  if (one_channel) list.emplace_back("ONE_CHANNEL");
  return list;
}

bool has_one_channel(Format format) { return format == Format::R32F || format == Format::R16F; }

std::vector<std::string> downsample_defines(float scale, bool with_normals) {
  std::vector<std::string> list = normal_define(with_normals);
  list.push_back("FACTOR " + std::to_string(std::lround(1.0f / scale)));
  return list;
}

}  // namespace

int reduced_size(int size, float scale) { return static_cast<int>(std::ceil(static_cast<double>(size) * scale)); }

ReducedGeometry::ReducedGeometry(Host& host, float scale, Texture full_depth, Texture full_normal)
    : host_(host), full_depth_(full_depth), full_normal_(full_normal),
      depth_(host.acquire(Format::R32F, reduced_size(full_depth.width, scale), reduced_size(full_depth.height, scale))),
      downsample_(host.program("common/reduce_geometry.frag", downsample_defines(scale, static_cast<bool>(full_normal)))) {
  if (full_normal_) normal_ = host.acquire(Format::RGBA16F, depth_.width, depth_.height);
  for (bool one_channel : {false, true})
    upsample_[one_channel] =
        host.program("common/joint_bilateral_upsample.frag", upsample_defines(static_cast<bool>(full_normal), one_channel));
}

void ReducedGeometry::downsample(const Frame& frame) {
  DrawArgs args{.textures = {{"full_depth", full_depth_}, {"full_normal", full_normal_}}, .targets = {depth_}};
  if (normal_) args.targets.push_back(normal_);
  host_.fullscreen(frame, downsample_, args);
}

void ReducedGeometry::upsample(const Frame& frame, const Texture& reduced, const Texture& full) {
  host_.fullscreen(frame, upsample_[has_one_channel(reduced.format)],
                   {.textures = {{"low_image", reduced},
                                 {"low_depth", depth_},
                                 {"low_normal", normal_},
                                 {"full_depth", full_depth_},
                                 {"full_normal", full_normal_}},
                    .targets = {full}});
}

}  // namespace aolab
