// btvol slice: one axial, coronal or sagittal slice of a scan in patient orientation, windowed
// to grey, with the exact contours of isosurfaces on it, to a PNG.
#include "Common.h"
#include "Png.h"

#include "core/Region.h"
#include "filters/FilterLibrary.h"
#include "scene/IsoSpec.h"
#include "scene/Pipeline.h"
#include "scene/ScanStats.h"
#include "scene/Slice.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

namespace btvol {

namespace {

struct SliceCli {
  ScanInput scan;
  FilterInput filter;
  std::string axis = "axial";
  int index = -1; ///< -1: the middle slice
  std::string output;
  std::string window; ///< "W/L" or a preset's name; empty: the scan's first preset
  std::vector<std::string> iso;
  std::string show = "scan";
  int zoom = 1;
  bool stats = false;
};

/// The contours' colours for surfaces given without one: distinct on grey.
constexpr std::array<std::array<std::uint8_t, 3>, 4> kPalette{
    {{255, 140, 64}, {255, 235, 64}, {64, 220, 255}, {255, 64, 200}}};

/// Draws the segment a → b (pixel coordinates) one pixel wide into `rgba`.
void drawSegment(std::vector<std::uint8_t> &rgba, int width, int height, const Eigen::Vector2d &a,
                 const Eigen::Vector2d &b, const std::array<std::uint8_t, 3> &color) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() * 3.0)));
  for (int s = 0; s <= steps; ++s) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(s) / steps);
    const long x = std::lround(p.x()), y = std::lround(p.y());
    if (x < 0 || y < 0 || x >= width || y >= height)
      continue;
    std::uint8_t *px =
        &rgba[(static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)) * 4];
    px[0] = color[0], px[1] = color[1], px[2] = color[2], px[3] = 255;
  }
}

/// The samples the BT volume needs to be exact on the plane of `g`: the plane's lattice
/// bounding box and the filter's support, within the scan.
btv::Region slabFor(const btv::ScalarVolume &scan, const btv::SliceGeometry &g,
                    const btv::BTVolume &filter) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector3d l = btv::patientToLattice(
        scan.placement, g.patient((c & 1) ? g.width - 1 : 0, (c & 2) ? g.height - 1 : 0));
    lo = lo.cwiseMin(l);
    hi = hi.cwiseMax(l);
  }
  btv::Region r;
  for (int a = 0; a < 3; ++a) {
    const int support =
        std::max(-filter.latticeOffset()[a], filter.latticeOffset()[a] + filter.dims()[a]) + 1;
    r.lo[a] = std::clamp(static_cast<int>(std::floor(lo[a])) - support, 0, scan.dims[a] - 1);
    r.hi[a] = std::clamp(static_cast<int>(std::ceil(hi[a])) + support, 0, scan.dims[a] - 1);
    // At least two samples along every axis (cropScan's rule).
    if (r.hi[a] == r.lo[a]) {
      if (r.hi[a] + 1 < scan.dims[a])
        ++r.hi[a];
      else
        --r.lo[a];
    }
  }
  return r;
}

} // namespace

void addSlice(CLI::App &app, Action &action) {
  auto o = std::make_shared<SliceCli>();
  auto *cmd = app.add_subcommand(
      "slice", "Write one axial, coronal or sagittal slice of a scan, in patient orientation, "
               "with the exact contours of isosurfaces, to a PNG");
  addScanInput(cmd, o->scan);
  cmd->add_option("--axis", o->axis, "axial|coronal|sagittal")
      ->check(CLI::IsMember({"axial", "coronal", "sagittal"}))
      ->capture_default_str();
  cmd->add_option("--index", o->index, "The slice, from 0 (default: the middle one)");
  cmd->add_option("-o,--output", o->output, "Output PNG")->required();
  cmd->add_option("--window", o->window,
                  "WIDTH/LEVEL (such as 400/40) or a preset: series, abdomen, brain, bone, lung "
                  "(CT), histogram (others); default: the first the scan offers");
  cmd->add_option("--iso", o->iso,
                  "An isosurface whose contour is drawn: VALUE[:COLOR] (repeatable)");
  cmd->add_option("--show", o->show,
                  "What the slice shows: scan (its samples) or filter (the "
                  "BT reconstruction with --filter)")
      ->check(CLI::IsMember({"scan", "filter"}))
      ->capture_default_str();
  cmd->add_option("--zoom", o->zoom, "Pixels per pixel of the scan's finest spacing")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  addFilterInput(cmd, o->filter, ", for the contours and --show filter");
  cmd->add_flag("--stats", o->stats, "Print the slice's geometry, window and contours");
  cmd->callback([o, &action] {
    action = [o]() -> int {
      using namespace btv;
      using Clock = std::chrono::steady_clock;
      auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
      const SliceAxis axis = parseSliceAxis(o->axis).value_or(SliceAxis::Axial);
      std::vector<IsoSpec> isos;
      for (const std::string &s : o->iso) {
        auto spec = parseIsoSpec(s);
        if (!spec)
          return fail("slice: --iso: " + spec.error().message, 2);
        if (!spec->color.empty() && !parseColor(spec->color))
          return fail("slice: --iso: unknown colour '" + spec->color + "'", 2);
        isos.push_back(spec.value());
      }
      auto lo = loadOptions(o->scan);
      if (!lo)
        return fail("slice: " + lo.error().message, 2);
      const FilterSpec spec = o->filter.spec();
      auto filter = FilterLibrary::get(spec.filter, spec.partition, spec.continuity);
      if (!filter)
        return fail("slice: " + filter.error().message);

      const auto t0 = Clock::now();
      auto scan = loadScan(o->scan.input, lo.value());
      if (!scan)
        return fail(scan.error().message);
      printWarnings(scan.value());
      const ScanStats stats = ScanStats::compute(scan.value());
      const std::vector<WindowPreset> presets = windowPresets(scan.value(), stats);
      const auto chosen = chooseWindow(presets, o->window);
      if (!chosen)
        return fail("slice: --window: " + chosen.error().message, 2);
      const Window window = chosen.value();
      const std::string windowName = o->window.empty() ? presets.front().name : o->window;
      const SliceGeometry first = SliceGeometry::of(scan->dims, scan->placement, axis, 0);
      if (o->index >= first.count)
        return fail("slice: --index " + std::to_string(o->index) + " is beyond the " +
                        std::to_string(first.count) + " " + o->axis + " slices of " + o->scan.input,
                    2);
      SliceGeometry g = SliceGeometry::of(scan->dims, scan->placement, axis,
                                          o->index < 0 ? first.count / 2 : o->index);
      if (o->zoom > 1) {
        g.width = (g.width - 1) * o->zoom + 1;
        g.height = (g.height - 1) * o->zoom + 1;
        g.right /= o->zoom;
        g.down /= o->zoom;
        g.pixelMm /= o->zoom;
      }
      const auto t1 = Clock::now();

      // The BT volume, exact on the plane: the slab of samples within the filter's support.
      std::optional<BTVolume> volume;
      if (!isos.empty() || o->show == "filter") {
        const Region slab = slabFor(scan.value(), g, *filter.value());
        auto part = slab.isWhole(scan->dims) ? Result<ScalarVolume>(scan.value())
                                             : cropScan(scan.value(), slab);
        if (!part)
          return fail(part.error().message);
        Pipeline::Options po;
        po.source = o->scan.input;
        auto v = Pipeline::convert(part.value(), spec, po);
        if (!v)
          return fail(v.error().message);
        volume = std::move(v.value());
      }
      const auto t2 = Clock::now();
      const std::vector<float> reconstruction =
          volume ? sliceReconstruction(*volume, g) : std::vector<float>{};
      const std::vector<float> values =
          o->show == "filter" ? reconstruction : sliceSamples(scan.value(), g);
      const std::vector<std::uint8_t> grey = windowed(values, window);
      std::vector<std::uint8_t> rgba(grey.size() * 4);
      for (std::size_t i = 0; i < grey.size(); ++i) {
        rgba[i * 4] = rgba[i * 4 + 1] = rgba[i * 4 + 2] = grey[i];
        rgba[i * 4 + 3] = 255;
      }
      const auto t3 = Clock::now();
      std::vector<std::string> contourLines;
      for (std::size_t s = 0; s < isos.size(); ++s) {
        const std::vector<ContourSegment> segments =
            contours(*volume, g, isos[s].value, &reconstruction);
        const std::array<std::uint8_t, 3> color =
            isos[s].color.empty() ? kPalette[s % kPalette.size()] : *parseColor(isos[s].color);
        double worst = 0.0;
        for (const ContourSegment &c : segments) {
          drawSegment(rgba, g.width, g.height, c.a, c.b, color);
          for (const Eigen::Vector3d &p : {c.patientA, c.patientB}) {
            const BTVolume::Sample at = volume->sample(patientToVoxel(*volume, p));
            if (at.gradient.norm() > 0.0)
              worst = std::max(worst, std::abs(at.value - isos[s].value) / at.gradient.norm());
          }
        }
        char line[160];
        std::snprintf(line, sizeof line,
                      "contour:  %g: %zu segments, max |f - iso| / |grad| %.3g voxel",
                      static_cast<double>(isos[s].value), segments.size(), worst);
        contourLines.push_back(line);
      }
      const auto t4 = Clock::now();

      const auto letter = [](char c) { return std::string(1, c); };
      const std::string letters = "left " + letter(g.letters[0]) + ", right " +
                                  letter(g.letters[1]) + ", top " + letter(g.letters[2]) +
                                  ", bottom " + letter(g.letters[3]);
      std::map<std::string, std::string> text{
          {"Software", std::string("BTView ") + BTV_VERSION + " (btvol slice)"},
          {"Source", o->scan.input},
          {"Slice", o->axis + " " + std::to_string(g.index) + " of " + std::to_string(g.count)},
          {"Orientation", letters + (g.assumed ? " (assumed: the file gives none)" : "")},
          {"Window", std::to_string(window.width) + "/" + std::to_string(window.level)},
          {"Shows", o->show == "filter" ? "filter " + spec.id() : "scan"}};
      if (!isos.empty()) {
        std::string v;
        for (const IsoSpec &s : isos)
          v += (v.empty() ? "" : ", ") + std::to_string(s.value);
        text["Isovalues"] = v;
        text["Filter"] = spec.id();
      }
      if (auto s = writePng(o->output, g.width, g.height, rgba.data(), text, "slice"); !s)
        return fail(s.error().message);
      if (o->stats) {
        std::printf("slice:    %s %d of %d\n", o->axis.c_str(), g.index, g.count);
        std::printf("position: %.3f mm along %c\n", g.position(),
                    axis == SliceAxis::Axial ? 'S' : (axis == SliceAxis::Coronal ? 'P' : 'L'));
        std::printf("size:     %d x %d pixels of %.4g mm\n", g.width, g.height, g.pixelMm);
        std::printf("letters:  %s (%s)\n", letters.c_str(), g.assumed ? "assumed" : "known");
        std::printf("window:   %g/%g (%s)\n", window.width, window.level, windowName.c_str());
        std::printf("shows:    %s\n", text["Shows"].c_str());
        for (const std::string &l : contourLines)
          std::printf("%s\n", l.c_str());
        std::printf("time:     read %.3f s, convert %.3f s, slice %.3f s, contours %.3f s\n",
                    sec(t0, t1), sec(t1, t2), sec(t2, t3), sec(t3, t4));
      }
      return 0;
    };
  });
}

} // namespace btvol
