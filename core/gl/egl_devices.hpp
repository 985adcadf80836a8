// The EGL devices of EGL_EXT_device_enumeration, and EGL's errors by name.
#pragma once

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace aolab {

// One EGL call that failed, with EGL's error: "eglInitialize: EGL_NOT_INITIALIZED". Backend code
// catches it to try the next device or platform.
struct EglFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
[[noreturn]] void throw_egl_failure(const std::string& call);
std::string egl_error_name(EGLint error);  // "EGL_BAD_MATCH"

struct EglDevice {
  int index = 0;
  EGLDeviceEXT handle = nullptr;
  std::string name;  // the DRM device file, or "software"
  bool hardware = false;
};

// Throws EglFailure when the EGL library offers no device enumeration.
std::vector<EglDevice> egl_devices();
std::string describe(const EglDevice& device);               // "0 (/dev/dri/card0)"
std::string device_list(const std::vector<EglDevice>& devices);  // "0 (software), 1 (/dev/dri/card1)"

}  // namespace aolab
