#include "cli/commands.hpp"
#include "cli/command_line.hpp"
#include "cli/usage_error.hpp"
#include "image/image.hpp"
#include "metrics/error_metrics.hpp"
#include "metrics/image_difference.hpp"
#include "metrics/metric_table.hpp"
#include "metrics/metrics_json.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

namespace aolab {

namespace {

namespace fs = std::filesystem;

struct CompareArgs {
  fs::path reference;
  fs::path estimate;
  std::optional<fs::path> mask;
  std::optional<fs::path> depth;
  bool json = false;
};

void declare_compare_options(CLI::App& command, CompareArgs& args) {
  add_path(command, "reference", "A.pfm", args.reference, "the reference: visibility, sky -1")->required();
  add_path(command, "estimate", "B.pfm", args.estimate, "the estimate, of A's size")->required();
  add_path(command, "--mask", "M.pfm", args.mask, "compares only where M is nonzero as well");
  add_path(command, "--depth", "D.pfm", args.depth, "the depth the silhouette region needs (default: depth.pfm beside A)");
  command.add_flag("--json", args.json, "prints the numbers as JSON");
}

// Any file that cannot be used is one line naming it, exit code 2.
Image read_input(const fs::path& file) {
  if (!fs::exists(file)) throw UsageError(file.string() + ": no such file");
  try {
    return read_pfm(file);
  } catch (const std::runtime_error& error) {
    throw UsageError(error.what());
  }
}

std::string size_text(const Image& image) { return std::to_string(image.width) + "x" + std::to_string(image.height); }

void require_same_size(const fs::path& file, const Image& image, const fs::path& reference_file, const Image& reference) {
  if (image.width != reference.width || image.height != reference.height)
    throw UsageError(reference_file.string() + " is " + size_text(reference) + ", " + file.string() + " is " +
                     size_text(image) + ": sizes must match");
}

Image read_single_channel(const fs::path& file, const fs::path& reference_file, const Image& reference) {
  Image image = read_input(file);
  require_same_size(file, image, reference_file, reference);
  if (image.channels != 1)
    throw UsageError(file.string() + " has " + std::to_string(image.channels) +
                     " channels: masks and depth images have 1");
  return image;
}

// `aolab reference` writes DIR/reference.pfm beside DIR/depth.pfm.
std::optional<fs::path> depth_beside(const fs::path& reference) {
  const fs::path beside = reference.parent_path() / "depth.pfm";
  if (fs::exists(beside) && !fs::equivalent(beside, reference)) return beside;
  return std::nullopt;
}

void print_title(const CompareArgs& args) {
  std::printf("reference %s, estimate %s\n", args.reference.c_str(), args.estimate.c_str());
}

void print_comparison(const CompareArgs& args, const AoComparison& comparison) {
  const MetricColumns columns = every_metric_column(9, 6);
  print_title(args);
  std::printf("%-11s %9s%s\n", "region", "pixels", metric_header(columns).c_str());
  const auto print_row = [&](const std::string& region, const ErrorStats& stats) {
    std::printf("%-11s %9zu%s\n", region.c_str(), stats.pixels, metric_cells(columns, stats).c_str());
  };
  print_row("all", comparison.all);
  for (const RegionStats& region : comparison.regions) print_row(region.region, region.stats);
}

void print_json(const CompareArgs& args, const Image& reference, const char* key, Json metrics) {
  std::cout << json_text({{"reference", args.reference.string()},
                          {"estimate", args.estimate.string()},
                          {"width", reference.width},
                          {"height", reference.height},
                          {key, std::move(metrics)}});
}

int compare_ao_images(const CompareArgs& args, const Image& reference, const Image& estimate) {
  const Image geometry = args.mask ? read_single_channel(*args.mask, args.reference, reference) : geometry_mask(reference);
  const std::optional<fs::path> depth_file = args.depth ? args.depth : depth_beside(args.reference);
  if (!args.depth && depth_file)
    std::cerr << "aolab: silhouette band from " << depth_file->string() << ", found beside " << args.reference.string() << "\n";
  std::optional<Image> depth;
  if (depth_file) depth = read_single_channel(*depth_file, args.reference, reference);
  const AoComparison comparison = compare_ao(reference, estimate, geometry, depth ? &*depth : nullptr);
  if (args.json) print_json(args, reference, "ao", comparison_json(comparison));
  else print_comparison(args, comparison);
  return 0;
}

int compare_colour_images(const CompareArgs& args, const Image& reference, const Image& estimate) {
  if (args.mask || args.depth) throw UsageError("--mask and --depth apply to 1-channel AO images, not colour images");
  const DifferentPixels difference = different_pixels(reference, estimate);
  if (args.json) {
    print_json(args, reference, "different_pixels", different_pixels_json(difference));
    return 0;
  }
  print_title(args);
  std::printf("pixels different (of %d): ignore nothing %.4f %%, ignore less %.4f %%\n", reference.width * reference.height,
              difference.ignore_nothing_percent, difference.ignore_less_percent);
  return 0;
}

int compare_command(const CompareArgs& parsed) {
  const Image reference = read_input(parsed.reference);
  const Image estimate = read_input(parsed.estimate);
  require_same_size(parsed.estimate, estimate, parsed.reference, reference);
  if (estimate.channels != reference.channels)
    throw UsageError(parsed.reference.string() + " has " + std::to_string(reference.channels) + " channel(s), " +
                     parsed.estimate.string() + " has " + std::to_string(estimate.channels) +
                     ": channel counts must match");
  if (reference.channels == 1) return compare_ao_images(parsed, reference, estimate);
  return compare_colour_images(parsed, reference, estimate);
}

}  // namespace

Command declare_compare(CLI::App& aolab) {
  return declare_command<CompareArgs>(
      aolab, "compare",
      "Compares an AO estimate B with the reference A: RMSE, MAE, bias, p99, SSIM and a linear fit, by region. Over "
      "A's geometry pixels (A marks sky -1): all of them and the border, open floor and silhouette regions (the "
      "silhouette needs depth). Colour (3-channel) images give the percent of pixels different instead, ignoring nothing and ignoring "
      "less (Resemble.js-style).",
      declare_compare_options, compare_command);
}

}  // namespace aolab
