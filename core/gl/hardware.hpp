// Whether a renderer is a GPU: where GL_TIME_ELAPSED measures the work (llvmpipe's misses its
// rasterizer threads) and where `--backend auto` prefers EGL. Decided from strings alone, so the
// decision is tested without a GPU.
#pragma once

#include <string_view>

namespace aolab {

// False for Mesa's software rasterizers (llvmpipe, softpipe, swrast, OpenSWR), also behind zink.
bool is_hardware_renderer(std::string_view gl_renderer);
// False for an EGL device that declares EGL_MESA_device_software (Mesa's llvmpipe device).
bool is_hardware_egl_device(std::string_view device_extensions);

// is_hardware_renderer of the current context's GL_RENDERER.
bool current_renderer_is_hardware();

}  // namespace aolab
