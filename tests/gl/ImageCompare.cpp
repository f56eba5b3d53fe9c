#include "ImageCompare.h"

#include <png.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace btv::test {

bool readPng(const std::string &path, Rgba8 &out, std::string &error) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&img, path.c_str()) == 0) {
    error = path + ": " + img.message;
    return false;
  }
  img.format = PNG_FORMAT_RGBA;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.pixels.resize(PNG_IMAGE_SIZE(img));
  if (png_image_finish_read(&img, nullptr, out.pixels.data(), 0, nullptr) == 0) {
    error = path + ": " + img.message;
    png_image_free(&img);
    return false;
  }
  return true;
}

bool writePng(const std::string &path, const Rgba8 &image, std::string &error) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(image.width);
  img.height = static_cast<png_uint_32>(image.height);
  img.format = PNG_FORMAT_RGBA;
  if (png_image_write_to_file(&img, path.c_str(), 0, image.pixels.data(), 0, nullptr) == 0) {
    error = path + ": " + img.message;
    return false;
  }
  return true;
}

Comparison compareWithBaseline(const std::string &name, const Rgba8 &actual, const Thresholds &t,
                               const std::string &baselineDir, const std::string &failureDir) {
  Comparison c;
  const std::string baseline = baselineDir + "/" + name + ".png";
  std::string err;
  const char *update = std::getenv("BTV_UPDATE_BASELINES");
  if (update != nullptr && std::string(update) == "1") {
    c.passed = writePng(baseline, actual, err);
    c.message = c.passed ? "wrote baseline " + baseline : err;
    return c;
  }
  Rgba8 expected;
  std::filesystem::create_directories(failureDir);
  const std::string actualPath = failureDir + "/" + name + ".actual.png";
  if (!readPng(baseline, expected, err)) {
    writePng(actualPath, actual, err);
    c.message = "no baseline " + baseline + " (" + err + "); actual image saved as " + actualPath +
                "; run with BTV_UPDATE_BASELINES=1 to create it";
    return c;
  }
  if (expected.width != actual.width || expected.height != actual.height) {
    writePng(actualPath, actual, err);
    c.message = "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
                " differs from the baseline's " + std::to_string(expected.width) + "x" +
                std::to_string(expected.height) + "; actual saved as " + actualPath;
    return c;
  }
  const std::size_t n = static_cast<std::size_t>(actual.width) * actual.height;
  Rgba8 diff{actual.width, actual.height, std::vector<std::uint8_t>(n * 4, 0)};
  double sum = 0.0;
  std::size_t above = 0;
  int firstX = -1, firstY = -1;
  for (std::size_t i = 0; i < n; ++i) {
    int d = 0;
    for (int ch = 0; ch < 4; ++ch)
      d = std::max(d, std::abs(int(actual.pixels[i * 4 + ch]) - int(expected.pixels[i * 4 + ch])));
    sum += d;
    c.max = std::max(c.max, d);
    if (d > t.max) {
      ++above;
      if (firstX < 0) {
        firstX = static_cast<int>(i % static_cast<std::size_t>(actual.width));
        firstY = static_cast<int>(i / static_cast<std::size_t>(actual.width));
      }
    }
    diff.pixels[i * 4] = static_cast<std::uint8_t>(std::min(255, 4 * d));
    diff.pixels[i * 4 + 3] = 255;
  }
  c.mean = sum / static_cast<double>(n);
  c.outliers = static_cast<double>(above) / static_cast<double>(n);
  c.passed = c.mean <= t.mean && c.outliers <= t.outlierFraction;
  std::ostringstream msg;
  msg << name << ": mean difference " << c.mean << " (threshold " << t.mean << "), "
      << 100.0 * c.outliers << "% of pixels above " << t.max << " (allowed "
      << 100.0 * t.outlierFraction << "%), largest " << c.max;
  if (!c.passed) {
    writePng(actualPath, actual, err);
    const std::string diffPath = failureDir + "/" + name + ".diff.png";
    writePng(diffPath, diff, err);
    if (firstX >= 0)
      msg << "; first pixel above the threshold at " << firstX << "," << firstY;
    msg << "; actual saved as " << actualPath << ", difference as " << diffPath;
  }
  c.message = msg.str();
  return c;
}

} // namespace btv::test
