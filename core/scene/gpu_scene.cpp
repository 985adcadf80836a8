#include "scene/gpu_scene.hpp"

namespace aolab {

GpuScene::GpuScene(const Scene& scene) {
  std::vector<glm::vec3> positions, normals;
  std::vector<std::uint32_t> indices;
  for (const Mesh& mesh : scene.meshes) {
    const auto base = static_cast<std::uint32_t>(positions.size());
    draws_.push_back({static_cast<GLsizei>(mesh.indices.size()), static_cast<GLsizeiptr>(indices.size()), mesh.albedo});
    positions.insert(positions.end(), mesh.positions.begin(), mesh.positions.end());
    normals.insert(normals.end(), mesh.normals.begin(), mesh.normals.end());
    for (std::uint32_t index : mesh.indices) indices.push_back(base + index);
  }
  glCreateBuffers(3, buffers_);
  glNamedBufferStorage(buffers_[0], static_cast<GLsizeiptr>(positions.size() * sizeof(glm::vec3)), positions.data(), 0);
  glNamedBufferStorage(buffers_[1], static_cast<GLsizeiptr>(normals.size() * sizeof(glm::vec3)), normals.data(), 0);
  glNamedBufferStorage(buffers_[2], static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(), 0);

  glCreateVertexArrays(1, &vertex_array_);
  for (GLuint attribute : {0u, 1u}) {
    glVertexArrayVertexBuffer(vertex_array_, attribute, buffers_[attribute], 0, sizeof(glm::vec3));
    glVertexArrayAttribFormat(vertex_array_, attribute, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vertex_array_, attribute, attribute);
    glEnableVertexArrayAttrib(vertex_array_, attribute);
  }
  glVertexArrayElementBuffer(vertex_array_, buffers_[2]);
}

GpuScene::~GpuScene() {
  glDeleteVertexArrays(1, &vertex_array_);
  glDeleteBuffers(3, buffers_);
}

void GpuScene::draw(GLint albedo_location) const {
  glBindVertexArray(vertex_array_);
  for (const Draw& draw : draws_) {
    if (albedo_location >= 0) glUniform3fv(albedo_location, 1, &draw.albedo.x);
    glDrawElements(GL_TRIANGLES, draw.index_count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(draw.first_index * sizeof(std::uint32_t)));
  }
}

}  // namespace aolab
