#include "reference/reference_ao.hpp"

#include "metrics/error_metrics.hpp"
#include "reference/hemisphere_samples.hpp"
#include "reference/ray_scene.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace aolab {

namespace {

constexpr int kPacket = 16;  // rays per Embree packet

struct SurfacePoint {
  glm::vec3 position;
  glm::vec3 normal;  // geometric, facing the camera
  float depth;
};

// Pixel centre to world: the view ray scaled to the rasterized linear depth; the normal is that of
// the triangle the same ray hits first (the one the rasterizer drew there).
class PixelGeometry {
 public:
  PixelGeometry(const Camera& camera, int width, int height)
      : inverse_projection_(glm::inverse(camera.projection)),
        inverse_view_(glm::inverse(camera.view)),
        width_(width),
        height_(height) {}

  glm::vec3 eye() const { return glm::vec3(inverse_view_[3]); }

  SurfacePoint point(const RayScene& rays, int x, int y, float depth) const {
    const glm::vec2 ndc{(x + 0.5f) / width_ * 2.0f - 1.0f, (y + 0.5f) / height_ * 2.0f - 1.0f};
    const glm::vec4 far_point = inverse_projection_ * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 view_direction = glm::vec3(far_point) / far_point.w;
    const glm::vec3 view_position = view_direction * (depth / -view_direction.z);
    const glm::vec3 position = glm::vec3(inverse_view_ * glm::vec4(view_position, 1.0f));
    const glm::vec3 direction = glm::normalize(position - eye());
    glm::vec3 normal = -direction;  // when the ray misses the rasterized triangle by a rounding error
    if (const auto hit = rays.hit_normal(eye(), direction, 2.0f * glm::length(position - eye()))) normal = *hit;
    return {position, glm::dot(normal, direction) > 0.0f ? -normal : normal, depth};
  }

 private:
  glm::mat4 inverse_projection_;
  glm::mat4 inverse_view_;
  float width_;
  float height_;
};

float falloff_weight(Falloff falloff, float x) {
  switch (falloff) {
    case Falloff::None: return 1.0f;
    case Falloff::Linear: return 1.0f - x;
    case Falloff::Quadratic: return 1.0f - x * x;
    case Falloff::Smooth: return (1.0f - x * x) * (1.0f - x * x) * (1.0f - x * x);
  }
  return 1.0f;
}

// Far enough above the surface that the depth buffer's rounding cannot put the origin below it.
float surface_offset(float depth) { return 1e-4f + 2e-4f * depth; }

class PixelTracer {
 public:
  PixelTracer(const RayScene& rays, const ReferenceSettings& settings)
      : rays_(rays), settings_(settings), samples_(settings.rays) {
    rtcInitIntersectContext(&context_);
  }

  float visibility(const SurfacePoint& surface, glm::vec2 rotation) {
    const glm::mat3 frame = tangent_frame(surface.normal);
    const glm::vec3 origin = surface.position + surface.normal * surface_offset(surface.depth);
    double occlusion = 0;
    for (int first = 0; first < samples_.count(); first += kPacket) {
      const int count = std::min(kPacket, samples_.count() - first);
      fill_packet(origin, frame, rotation, first, count);
      occlusion += settings_.falloff == Falloff::None ? occluded_in_packet(count) : obscured_in_packet(count);
    }
    return static_cast<float>(1.0 - occlusion / samples_.count());
  }

 private:
  void fill_packet(glm::vec3 origin, const glm::mat3& frame, glm::vec2 rotation, int first, int count) {
    RTCRay16& ray = packet_.ray;
    for (int lane = 0; lane < kPacket; ++lane) {
      valid_[lane] = lane < count ? -1 : 0;
      if (lane >= count) continue;
      const glm::vec3 direction = frame * samples_.direction(first + lane, rotation);
      ray.org_x[lane] = origin.x, ray.org_y[lane] = origin.y, ray.org_z[lane] = origin.z;
      ray.dir_x[lane] = direction.x, ray.dir_y[lane] = direction.y, ray.dir_z[lane] = direction.z;
      ray.tnear[lane] = 0.0f;
      ray.tfar[lane] = settings_.radius;
      ray.time[lane] = 0.0f;
      ray.mask[lane] = 0xffffffffu;
      ray.id[lane] = static_cast<unsigned>(lane);
      ray.flags[lane] = 0;
      packet_.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    }
  }

  double occluded_in_packet(int count) {
    rtcOccluded16(valid_, rays_.handle(), &context_, &packet_.ray);
    int blocked = 0;
    for (int lane = 0; lane < count; ++lane) blocked += packet_.ray.tfar[lane] < 0.0f;
    return blocked;
  }

  double obscured_in_packet(int count) {
    rtcIntersect16(valid_, rays_.handle(), &context_, &packet_);
    double sum = 0;
    for (int lane = 0; lane < count; ++lane)
      if (packet_.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID)
        sum += falloff_weight(settings_.falloff, packet_.ray.tfar[lane] / settings_.radius);
    return sum;
  }

  const RayScene& rays_;
  const ReferenceSettings& settings_;
  HemisphereSamples samples_;
  RTCIntersectContext context_;
  alignas(64) RTCRayHit16 packet_;
  alignas(64) int valid_[kPacket];
};

// Rows go to the workers one at a time; the calling thread reports progress until every worker
// has stopped (out of rows, or after the first error, which stops the others too; a progress
// callback that throws is such an error).
class RowScheduler {
 public:
  explicit RowScheduler(int rows) : rows_(rows) {}

  int next_row() { return next_.fetch_add(1); }
  void finish_row() {
    std::lock_guard lock(mutex_);
    ++done_;
    changed_.notify_one();
  }
  void fail(std::exception_ptr error) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = error;
    next_ = rows_;
    changed_.notify_one();
  }
  void wait(const ReferenceProgress& progress, int workers) {
    std::unique_lock lock(mutex_);
    while (stopped_ < workers) {
      changed_.wait_for(lock, std::chrono::milliseconds(250));
      if (!progress) continue;
      try {
        progress(done_, rows_);
      } catch (...) {  // the caller cancels: the workers stop after their current row
        if (!error_) error_ = std::current_exception();
        next_ = rows_;
      }
    }
  }
  void worker_stopped() {
    std::lock_guard lock(mutex_);
    ++stopped_;
    changed_.notify_one();
  }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  const int rows_;
  std::atomic<int> next_{0};
  std::mutex mutex_;
  std::condition_variable changed_;
  int done_ = 0;
  int stopped_ = 0;
  std::exception_ptr error_;
};

bool is_sky(float depth, const Camera& camera) { return !(depth < camera.far * 0.9999f); }

}  // namespace

Image trace_reference(const Scene& scene, const Camera& camera, const Image& depth, const ReferenceSettings& settings,
                      const ReferenceProgress& progress) {
  const RayScene rays(scene);
  const PixelGeometry geometry(camera, depth.width, depth.height);
  Image visibility{depth.width, depth.height, 1, std::vector<float>(depth.pixels.size(), kNoGeometry)};

  RowScheduler rows(depth.height);
  auto work = [&] {
    try {
      PixelTracer tracer(rays, settings);
      for (int y = rows.next_row(); y < depth.height; y = rows.next_row()) {
        for (int x = 0; x < depth.width; ++x) {
          const float z = depth.at(x, y);
          if (is_sky(z, camera)) continue;
          visibility.at(x, y) = tracer.visibility(geometry.point(rays, x, y, z), pixel_rotation(x, y));
        }
        rows.finish_row();
      }
    } catch (...) {
      rows.fail(std::current_exception());
    }
    rows.worker_stopped();
  };
  const int workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::jthread> threads;
  for (int i = 0; i < workers; ++i) threads.emplace_back(work);
  rows.wait(progress, workers);
  threads.clear();
  rows.rethrow();
  if (progress) progress(depth.height, depth.height);
  return visibility;
}

}  // namespace aolab
