#pragma once
/// @file ImageCompare.h
/// @brief Image baselines for the renderer tests: RGBA8 PNG read/write (libpng's simplified API)
/// and a comparison with stated thresholds that saves the actual and a diff image on failure.

#include <cstdint>
#include <string>
#include <vector>

namespace btv::test {

struct Rgba8 {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels; ///< rows from the top
};

bool readPng(const std::string &path, Rgba8 &out, std::string &error);
bool writePng(const std::string &path, const Rgba8 &image, std::string &error);

/// @brief How far an image may be from its baseline. The per-pixel difference is the largest
/// channel difference (0..255). The image fails when the mean difference exceeds `mean`, or when
/// more than `outlierFraction` of the pixels differ by more than `max`.
struct Thresholds {
  double mean = 0.0;
  int max = 0;
  double outlierFraction = 0.0;
};

struct Comparison {
  bool passed = false;
  double mean = 0.0;
  int max = 0;
  double outliers = 0.0; ///< fraction of pixels above Thresholds::max
  std::string message;   ///< what failed and where the actual and diff images were saved
};

/// Compares `actual` with the baseline `tests/gl/baselines/NAME.png`. On failure, writes
/// NAME.actual.png and NAME.diff.png (differences scaled ×4, red) to `failureDir`. With the
/// environment variable BTV_UPDATE_BASELINES=1 it writes the baseline instead and passes.
Comparison compareWithBaseline(const std::string &name, const Rgba8 &actual, const Thresholds &t,
                               const std::string &baselineDir, const std::string &failureDir);

} // namespace btv::test
