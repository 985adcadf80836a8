#include "viewer/imgui_layer.hpp"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <glad/gl.h>
#include <imgui.h>

#include <cstdint>

namespace aolab {

namespace {

// The atlas is drawn one texel to a pixel, at texel centres, so nearest sampling reads what
// bilinear does, at less cost on llvmpipe (it cuts the panels' draw by about 40 % there); lines are
// anti-aliased by their geometry, which needs no filtering either.
void sample_font_atlas_nearest() {
  ImGui::GetStyle().AntiAliasedLinesUseTex = false;
  ImGui_ImplOpenGL3_CreateDeviceObjects();
  const auto atlas = static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(ImGui::GetIO().Fonts->TexID));
  glTextureParameteri(atlas, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(atlas, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

}  // namespace

ImGuiLayer::ImGuiLayer(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is the viewer's, not a file in the working directory
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 450 core");
  sample_font_atlas_nearest();
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::begin_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::end_frame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace aolab
