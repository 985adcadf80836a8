// The error metrics on synthetic images whose answers are known in closed form.
#include "bench/accuracy_cells.hpp"
#include "metrics/error_metrics.hpp"
#include "metrics/image_difference.hpp"
#include "metrics/metric_table.hpp"
#include "metrics/metrics_json.hpp"
#include "reference/run_accuracy.hpp"
#include "tune/tune_objective.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace aolab {
namespace {

constexpr double kExact = 1e-12;

Image image_of(int width, int height, const std::function<float(int, int)>& value) {
  Image image{width, height, 1, std::vector<float>(static_cast<std::size_t>(width) * height)};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) image.at(x, y) = value(x, y);
  return image;
}

// Deterministic values in [0, 0.75], multiples of 1/64 so that sums and offsets stay exact.
Image noise(int width, int height) {
  return image_of(width, height, [](int x, int y) {
    const unsigned hash = (static_cast<unsigned>(x) * 73856093u) ^ (static_cast<unsigned>(y) * 19349663u);
    return static_cast<float>((hash * 2654435761u >> 16) % 49) / 64.0f;
  });
}

Image shifted(const Image& image, float offset) {
  Image out = image;
  for (float& value : out.pixels) value += offset;
  return out;
}

AoComparison compare(const Image& reference, const Image& estimate, const Image* depth = nullptr) {
  return compare_ao(reference, estimate, geometry_mask(reference), depth);
}

const ErrorStats& region(const AoComparison& comparison, const std::string& name) {
  for (const RegionStats& r : comparison.regions)
    if (r.region == name) return r.stats;
  throw std::runtime_error("no region " + name);
}

void expect_same_stats(const ErrorStats& a, const ErrorStats& b) {
  EXPECT_EQ(a.pixels, b.pixels);
  ASSERT_EQ(a.values.size(), b.values.size());
  for (std::size_t i = 0; i < a.values.size(); ++i) EXPECT_DOUBLE_EQ(a[i], b[i]) << metrics()[i].id;
}

TEST(Metrics, IdenticalImagesHaveNoError) {
  const Image reference = noise(32, 24);
  const ErrorStats stats = compare(reference, reference).all;
  EXPECT_EQ(stats.pixels, 32u * 24u);
  EXPECT_EQ(stats[kRmse], 0);
  EXPECT_EQ(stats[kMae], 0);
  EXPECT_EQ(stats[kBias], 0);
  EXPECT_EQ(stats[kP99Abs], 0);
  EXPECT_NEAR(stats[kSsim], 1, kExact);
  EXPECT_NEAR(stats[kFitGain], 1, kExact);
  EXPECT_NEAR(stats[kFitOffset], 0, kExact);
  EXPECT_NEAR(stats[kFittedRmse], 0, kExact);
}

TEST(Metrics, ConstantOffsetIsPureBiasThatTheFitRemoves) {
  const Image reference = noise(32, 24);
  for (const float c : {0.125f, -0.25f}) {
    const ErrorStats stats = compare(reference, shifted(reference, c)).all;
    EXPECT_NEAR(stats[kBias], c, kExact);
    EXPECT_NEAR(stats[kRmse], std::abs(c), kExact);
    EXPECT_NEAR(stats[kMae], std::abs(c), kExact);
    EXPECT_NEAR(stats[kP99Abs], std::abs(c), kExact);
    EXPECT_NEAR(stats[kFitGain], 1, 1e-9);
    EXPECT_NEAR(stats[kFitOffset], -c, 1e-9);
    EXPECT_NEAR(stats[kFittedRmse], 0, 1e-9);
  }
}

TEST(Metrics, LinearFitRecoversGainAndOffset) {
  const Image reference = noise(32, 24);
  Image estimate = reference;
  for (float& value : estimate.pixels) value = 0.5f * value + 0.25f;  // reference = 2 estimate - 0.5
  const ErrorStats stats = compare(reference, estimate).all;
  EXPECT_NEAR(stats[kFitGain], 2, 1e-9);
  EXPECT_NEAR(stats[kFitOffset], -0.5, 1e-9);
  EXPECT_NEAR(stats[kFittedRmse], 0, 1e-9);
  EXPECT_GT(stats[kRmse], 0.05);
}

TEST(Metrics, ConstantEstimateFitsTheReferenceMean) {
  const Image reference = image_of(4, 1, [](int x, int) { return x < 2 ? 0.25f : 0.75f; });
  const ErrorStats stats = compare(reference, image_of(4, 1, [](int, int) { return 0.3f; })).all;
  EXPECT_EQ(stats[kFitGain], 0);
  EXPECT_NEAR(stats[kFitOffset], 0.5, kExact);
  EXPECT_NEAR(stats[kFittedRmse], 0.25, kExact);
}

TEST(Metrics, P99IsTheNearestRank) {
  // Errors 0.1, 0.2, ..., 1.0: the nearest rank ceil(0.99 * 10) = 10 gives 1.0 (interpolation would give 0.991).
  const Image ten = image_of(10, 1, [](int x, int) { return static_cast<float>(x + 1) / 10.0f; });
  EXPECT_NEAR(compare(image_of(10, 1, [](int, int) { return 0.0f; }), ten).all[kP99Abs], 1.0, 1e-7);
  // Errors k / 256, k = 1..200: rank ceil(0.99 * 200) = 198.
  const Image many = image_of(200, 1, [](int x, int) { return static_cast<float>(x + 1) / 256.0f; });
  EXPECT_EQ(compare(image_of(200, 1, [](int, int) { return 0.0f; }), many).all[kP99Abs], 198.0 / 256.0);
}

TEST(Metrics, SkyPixelsNeverEnterAMetric) {
  Image reference = noise(32, 24);
  for (int y = 16; y < 24; ++y)
    for (int x = 0; x < 32; ++x) reference.at(x, y) = kNoGeometry;
  const Image depth = image_of(32, 24, [](int x, int) { return x < 12 ? 2.0f : 5.0f; });
  Image calm = shifted(reference, 0.125f);
  Image wild = calm;
  for (int y = 16; y < 24; ++y)
    for (int x = 0; x < 32; ++x) {
      calm.at(x, y) = 0.0f;
      wild.at(x, y) = (x % 3 == 0) ? std::numeric_limits<float>::quiet_NaN() : (x % 3 == 1 ? 1e6f : -1e6f);
    }
  const Image everything = image_of(32, 24, [](int, int) { return 1.0f; });  // a mask that claims the sky too
  const AoComparison a = compare_ao(reference, calm, geometry_mask(reference), &depth);
  const AoComparison b = compare_ao(reference, wild, everything, &depth);
  EXPECT_EQ(a.all.pixels, 32u * 16u);
  EXPECT_EQ(b.all[kNonfinite], 0u);
  expect_same_stats(a.all, b.all);
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (std::size_t i = 0; i < a.regions.size(); ++i) expect_same_stats(a.regions[i].stats, b.regions[i].stats);
}

TEST(Metrics, NonFiniteEstimateIsAnErrorOfMinusOne) {
  const Image reference = image_of(10, 10, [](int, int) { return 0.5f; });
  Image estimate = reference;
  estimate.at(3, 4) = std::numeric_limits<float>::quiet_NaN();
  estimate.at(7, 1) = std::numeric_limits<float>::infinity();
  const ErrorStats stats = compare(reference, estimate).all;
  EXPECT_EQ(stats[kNonfinite], 2u);
  EXPECT_NEAR(stats[kMae], 0.02, kExact);
  EXPECT_NEAR(stats[kBias], -0.02, kExact);
  EXPECT_NEAR(stats[kRmse], std::sqrt(0.02), kExact);
  EXPECT_EQ(stats[kP99Abs], 1.0);  // rank 99 of 100: the second largest error
  EXPECT_TRUE(std::isfinite(stats[kSsim]));
}

TEST(Metrics, SsimOfConstantImagesIsTheLuminanceTerm) {
  const double c1 = 0.01 * 0.01;
  const ErrorStats stats =
      compare(image_of(16, 16, [](int, int) { return 0.5f; }), image_of(16, 16, [](int, int) { return 0.25f; })).all;
  EXPECT_NEAR(stats[kSsim], (2 * 0.5 * 0.25 + c1) / (0.5 * 0.5 + 0.25 * 0.25 + c1), 1e-9);
}

// SSIM written out directly: for each counted pixel, the 11x11 Gaussian window over counted pixels
// only, two-pass variances, then the mean over counted pixels.
double direct_masked_ssim(const Image& x, const Image& y, const Image& mask) {
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double sum = 0;
  int count = 0;
  for (int py = 0; py < x.height; ++py)
    for (int px = 0; px < x.width; ++px) {
      if (mask.at(px, py) == 0) continue;
      double w = 0, mx = 0, my = 0;
      auto each = [&](const std::function<void(double, double, double)>& f) {
        for (int dy = -5; dy <= 5; ++dy)
          for (int dx = -5; dx <= 5; ++dx) {
            const int qx = px + dx, qy = py + dy;
            if (qx < 0 || qy < 0 || qx >= x.width || qy >= x.height || mask.at(qx, qy) == 0) continue;
            f(std::exp(-(dx * dx + dy * dy) / (2 * 1.5 * 1.5)), x.at(qx, qy), y.at(qx, qy));
          }
      };
      each([&](double g, double a, double b) { w += g, mx += g * a, my += g * b; });
      mx /= w, my /= w;
      double vx = 0, vy = 0, cov = 0;
      each([&](double g, double a, double b) { vx += g * (a - mx) * (a - mx), vy += g * (b - my) * (b - my), cov += g * (a - mx) * (b - my); });
      vx /= w, vy /= w, cov /= w;
      sum += (2 * mx * my + c1) * (2 * cov + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
      ++count;
    }
  return sum / count;
}

TEST(Metrics, MaskedSsimMatchesTheDirectFormula) {
  Image reference = noise(17, 13);
  for (int y = 9; y < 13; ++y)
    for (int x = 0; x < 6; ++x) reference.at(x, y) = kNoGeometry;
  Image estimate = reference;
  for (float& value : estimate.pixels) value = value == kNoGeometry ? 3.0f : 0.5f * value + 0.25f;
  const double ssim = compare(reference, estimate).all[kSsim];
  EXPECT_LT(ssim, 0.9);
  EXPECT_NEAR(ssim, direct_masked_ssim(reference, estimate, geometry_mask(reference)), 1e-9);
}

TEST(MetricsRegions, BorderBandIsTheOuterFivePercent) {
  // 40x20: round(0.05 * 40) = 2 columns each side, round(0.05 * 20) = 1 row top and bottom.
  const AoComparison comparison = compare(noise(40, 20), noise(40, 20));
  EXPECT_EQ(region(comparison, "border").pixels, 40u * 20u - 36u * 18u);
}

TEST(MetricsRegions, SilhouetteBandSurroundsADepthStep) {
  const Image reference = noise(20, 10);
  // A step between columns 9 and 10; the gentle slope along y is no discontinuity.
  const Image depth = image_of(20, 10, [](int x, int y) { return (x < 10 ? 1.0f : 2.0f) + 0.01f * y; });
  const AoComparison comparison = compare(reference, reference, &depth);
  ASSERT_EQ(comparison.regions.front().region, "silhouette");
  EXPECT_EQ(region(comparison, "silhouette").pixels, 6u * 10u);  // columns 7 to 12: 9 and 10, 2 either side
  EXPECT_EQ(compare(reference, reference).regions.size(), 2u);   // no depth, no silhouette region
}

TEST(MetricsRegions, SkyBordersAreSilhouettes) {
  Image reference = noise(9, 9);
  reference.at(4, 4) = kNoGeometry;
  const Image depth = image_of(9, 9, [](int, int) { return 3.0f; });
  const CompareOptions one_pixel{1, 0.1f, 0.05f};
  const AoComparison comparison = compare_ao(reference, reference, geometry_mask(reference), &depth, one_pixel);
  // The sky pixel's four neighbours, widened by 1: a 5x5 square less its corners and the sky pixel.
  EXPECT_EQ(region(comparison, "silhouette").pixels, 25u - 4u - 1u);
}

TEST(MetricsRegions, OpenFloorIsWhereTheReferenceIsOne) {
  const Image reference = image_of(10, 4, [](int x, int) { return x < 3 ? 1.0f : 0.5f; });
  EXPECT_EQ(region(compare(reference, reference), "open_floor").pixels, 12u);
}

TEST(MetricsRegions, AnEmptyRegionIsListedWithNoPixels) {
  const Image reference = image_of(8, 8, [](int, int) { return 0.5f; });
  const ErrorStats open = region(compare(reference, shifted(reference, 0.25f)), "open_floor");
  EXPECT_EQ(open.pixels, 0u);
  expect_same_stats(open, ErrorStats{});
}

TEST(Metrics, MismatchedImagesThrow) {
  const Image reference = noise(8, 8);
  EXPECT_THROW(compare(reference, noise(8, 7)), std::invalid_argument);
  Image colour{8, 8, 3, std::vector<float>(8 * 8 * 3)};
  EXPECT_THROW(compare(reference, colour), std::invalid_argument);
}

TEST(Metrics, JsonNamesEveryRegionAndStatistic) {
  const Image reference = noise(20, 20);
  const std::string text = json_text(comparison_json(compare(reference, shifted(reference, 0.25f))));
  for (const char* expected : {"\"all\": {", "\"border\": {", "\"open_floor\": {", "\"pixels\": 400", "\"rmse\": 0.25",
                               "\"bias\": 0.25", "\"fit_offset\": -0.25", "\"ssim\": ", "\"nonfinite\": 0"})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << " in\n" << text;
}

// A metric declared here reaches every output that lists statistics with no other edit: the run's
// accuracy table, compare's table and its JSON (timings.json's too), a bench row's cells, the
// declarations the chart scripts read and tune's --metric choices.
TEST(Metrics, ADeclaredMetricReachesEveryOutput) {
  const std::size_t largest = declare_metric({"test_largest_abs", "largest |estimate - reference|", Better::Lower, 0, 1, 0,
                                              true, false, [](const ErrorSamples& samples) {
                                                double largest_error = 0;
                                                for (std::size_t i = 0; i < samples.reference.size(); ++i)
                                                  largest_error = std::max(largest_error,
                                                                           std::abs(samples.estimate[i] - samples.reference[i]));
                                                return largest_error;
                                              }});
  const Image reference = noise(20, 20);
  Image estimate = shifted(reference, 0.25f);
  estimate.at(3, 4) += 0.5f;
  const AoComparison comparison = compare(reference, estimate);
  EXPECT_NEAR(comparison.all[largest], 0.75, 1e-6);

  std::ostringstream table;
  print_accuracy_table(table, RunAccuracy{{32, 1.0f}, false, {{"ao", "ao", comparison, {}}}, {}, {}, {}});
  EXPECT_NE(table.str().find("test_largest_abs"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("0.7500"), std::string::npos) << table.str();
  EXPECT_NE(metric_header(every_metric_column(9, 6)).find("test_largest_abs"), std::string::npos);
  EXPECT_NE(metric_cells(every_metric_column(9, 6), comparison.all).find("0.750000"), std::string::npos);

  EXPECT_NEAR(comparison_json(comparison).at("all").at("test_largest_abs").get<double>(), 0.75, 1e-6);
  EXPECT_NEAR(comparison_json(comparison).at("border").at("test_largest_abs").get<double>(), 0.25, 1e-6);

  ResultRow row;
  add_comparison(row, "err.blur", comparison);
  EXPECT_EQ(row.text("err.blur.test_largest_abs"), "0.75");
  EXPECT_EQ(row.text("err.blur.border.test_largest_abs"), "0.25");

  const Json declared = metric_declarations_json().at(largest);  // what the chart scripts read
  EXPECT_EQ(declared.at("id"), "test_largest_abs");
  EXPECT_EQ(declared.at("better"), "lower");
  EXPECT_EQ(declared.at("max").get<double>(), 1.0);
  EXPECT_TRUE(metric_declarations_json().at(kFitGain).at("max").is_null());  // unbounded
  EXPECT_EQ(metric_declarations_json().at(kSsim).at("better"), "higher");

  EXPECT_EQ(parse_ranking_metric("test_largest_abs"), largest);
  EXPECT_DOUBLE_EQ(metric_error(comparison.all, largest), comparison.all[largest]);
  EXPECT_THROW(parse_ranking_metric("fit_gain"), std::invalid_argument);  // describes, does not rank
}

Image grey(int width, int height, int level) {
  return Image{width, height, 3, std::vector<float>(static_cast<std::size_t>(width) * height * 3, level / 255.0f)};
}

TEST(MetricsDifferentPixels, OneChangedPixelInNIsOneInNPercent) {
  const Image a = grey(10, 10, 128);
  for (const int change : {16, 40, -16}) {
    Image b = a;
    b.at(3, 7, 1) = (128 + change) / 255.0f;
    const DifferentPixels difference = different_pixels(a, b);
    EXPECT_DOUBLE_EQ(difference.ignore_nothing_percent, 1.0) << change;
    EXPECT_DOUBLE_EQ(difference.ignore_less_percent, 1.0) << change;
  }
}

TEST(MetricsDifferentPixels, IgnoreLessToleratesChangesBelowSixteenLevels) {
  const Image a = grey(10, 10, 128);
  for (const int change : {1, 5, 15}) {
    Image b = a;
    b.at(0, 0, 2) = (128 + change) / 255.0f;
    const DifferentPixels difference = different_pixels(a, b);
    EXPECT_DOUBLE_EQ(difference.ignore_nothing_percent, 1.0) << change;
    EXPECT_EQ(difference.ignore_less_percent, 0.0) << change;
  }
  const DifferentPixels same = different_pixels(a, a);
  EXPECT_EQ(same.ignore_nothing_percent, 0.0);
  EXPECT_EQ(same.ignore_less_percent, 0.0);
}

TEST(MetricsDifferentPixels, ComparesEightBitValuesAndAlpha) {
  const Image a = grey(5, 4, 100);
  Image below_one_level = a;
  below_one_level.at(1, 1, 0) += 0.4f / 255.0f;  // still 100 in 8 bits
  EXPECT_EQ(different_pixels(a, below_one_level).ignore_nothing_percent, 0.0);
  Image opaque{5, 4, 4, std::vector<float>(5 * 4 * 4, 100 / 255.0f)};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) opaque.at(x, y, 3) = 1.0f;
  EXPECT_EQ(different_pixels(a, opaque).ignore_nothing_percent, 0.0);  // 3 channels read as opaque
  Image translucent = opaque;
  translucent.at(2, 2, 3) = 0.5f;
  EXPECT_DOUBLE_EQ(different_pixels(opaque, translucent).ignore_less_percent, 5.0);
}

TEST(MetricsDifferentPixels, RejectsGreyOrMismatchedImages) {
  EXPECT_THROW(different_pixels(grey(4, 4, 0), grey(4, 5, 0)), std::invalid_argument);
  EXPECT_THROW(different_pixels(grey(4, 4, 0), noise(4, 4)), std::invalid_argument);
}

}  // namespace
}  // namespace aolab
