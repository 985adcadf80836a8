#include "gl/egl_devices.hpp"

#include "gl/hardware.hpp"

#include <cstdio>

namespace aolab {
namespace {

template <typename Function>
Function egl_extension_function(const char* name) {
  const auto function = reinterpret_cast<Function>(eglGetProcAddress(name));
  if (!function) throw EglFailure(std::string(name) + " is missing: the EGL library has no device enumeration");
  return function;
}

std::string device_string(PFNEGLQUERYDEVICESTRINGEXTPROC query, EGLDeviceEXT device, EGLint name) {
  const char* text = query(device, name);
  eglGetError();  // a device without the string is no failure
  return text ? text : "";
}

std::string device_name(PFNEGLQUERYDEVICESTRINGEXTPROC query, EGLDeviceEXT device, const std::string& extensions) {
  if (!is_hardware_egl_device(extensions)) return "software";
  if (extensions.find("EGL_EXT_device_drm") != std::string::npos)
    if (std::string file = device_string(query, device, EGL_DRM_DEVICE_FILE_EXT); !file.empty()) return file;
  return "hardware";
}

}  // namespace

void throw_egl_failure(const std::string& call) { throw EglFailure(call + ": " + egl_error_name(eglGetError())); }

std::string egl_error_name(EGLint error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%04x", static_cast<unsigned>(error));
      return hex;
    }
  }
}

std::vector<EglDevice> egl_devices() {
  const auto query_devices = egl_extension_function<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  const auto query_string = egl_extension_function<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  EGLint count = 0;
  if (!query_devices(0, nullptr, &count)) throw_egl_failure("eglQueryDevicesEXT");
  std::vector<EGLDeviceEXT> handles(static_cast<std::size_t>(count));
  if (count > 0 && !query_devices(count, handles.data(), &count)) throw_egl_failure("eglQueryDevicesEXT");
  std::vector<EglDevice> devices;
  for (EGLint i = 0; i < count; ++i) {
    const EGLDeviceEXT handle = handles[static_cast<std::size_t>(i)];
    const std::string extensions = device_string(query_string, handle, EGL_EXTENSIONS);
    devices.push_back({i, handle, device_name(query_string, handle, extensions), is_hardware_egl_device(extensions)});
  }
  return devices;
}

std::string describe(const EglDevice& device) { return std::to_string(device.index) + " (" + device.name + ")"; }

std::string device_list(const std::vector<EglDevice>& devices) {
  if (devices.empty()) return "no devices";
  std::string list;
  for (const EglDevice& device : devices) list += (device.index ? ", " : "") + describe(device);
  return list;
}

}  // namespace aolab
