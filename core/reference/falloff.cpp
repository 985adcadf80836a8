#include "reference/reference_ao.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace aolab {

namespace {

constexpr std::array kFalloffs{Falloff::None, Falloff::Linear, Falloff::Quadratic, Falloff::Smooth};

}  // namespace

std::string_view falloff_name(Falloff falloff) {
  switch (falloff) {
    case Falloff::None: return "none";
    case Falloff::Linear: return "linear";
    case Falloff::Quadratic: return "quadratic";
    case Falloff::Smooth: return "smooth";
  }
  return "none";
}

Falloff parse_falloff(std::string_view name) {
  for (Falloff falloff : kFalloffs)
    if (falloff_name(falloff) == name) return falloff;
  throw std::invalid_argument("unknown falloff '" + std::string(name) + "' (expected none, linear, quadratic or smooth)");
}

float falloff_weight(Falloff falloff, float x) {
  switch (falloff) {
    case Falloff::None: return 1.0f;
    case Falloff::Linear: return 1.0f - x;
    case Falloff::Quadratic: return 1.0f - x * x;
    case Falloff::Smooth: return (1.0f - x * x) * (1.0f - x * x) * (1.0f - x * x);
  }
  return 1.0f;
}

}  // namespace aolab
