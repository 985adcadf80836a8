// A scene's meshes in GPU buffers: one vertex array, one draw per mesh.
#pragma once

#include "scene/scene.hpp"

#include <glad/gl.h>

#include <vector>

namespace aolab {

class GpuScene {
 public:
  explicit GpuScene(const Scene& scene);
  GpuScene(const GpuScene&) = delete;
  GpuScene& operator=(const GpuScene&) = delete;
  ~GpuScene();

  // Draws each mesh after setting `albedo_location` (skipped when -1) to its albedo.
  void draw(GLint albedo_location) const;

 private:
  struct Draw {
    GLsizei index_count;
    GLsizeiptr first_index;
    glm::vec3 albedo;
  };
  GLuint vertex_array_ = 0;
  GLuint buffers_[3] = {};  // positions, normals, indices
  std::vector<Draw> draws_;
};

}  // namespace aolab
