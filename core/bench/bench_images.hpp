// The images a report's grids show, for one combination per technique, scene, view and size:
// DIR/images/<set>/<technique>.<pass>.png for each AO image, <technique>.<pass>.error.png (0.5 +
// (estimate - reference) / 2, so mid grey is exact and brighter is too bright) and the reference,
// reference.r<radius>.png, sky shown white.
#pragma once

#include "bench/combination.hpp"
#include "image/image.hpp"
#include "reference/run_reference.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace aolab {

struct SavedImages {
  std::string prefix;     // "images/forge-front-320x180/alchemy", relative to the folder
  std::string reference;  // "images/forge-front-320x180/reference.r1.png"
};

SavedImages save_images(const std::filesystem::path& folder, const Combination& combination, float radius,
                        const Image& reference, const std::vector<AoImage>& images);

}  // namespace aolab
