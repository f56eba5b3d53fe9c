#pragma once
/// @file Compositor.h
/// @brief A view or a layout of views to one image: the tiles, the patient-orientation letters
/// and axis triad, the captions and the PNG metadata. Used by the workstation's screenshots, its
/// on-screen overlay and batch mode alike, so all of them write the same picture and text.
///
/// Qt-free: text and lines are drawn through a Canvas, which each program implements with the
/// font rendering it has (the workstation with QPainter).
///
/// Usage:
/// @code
///   std::vector<btv::ComposedView> views;
///   for (int i = 0; i < n; ++i) {
///     const btv::PixelRect t = btv::Compositor::tile(i, n, width, height);
///     views.push_back({render(i, t.width, t.height), state(i), caption(i)});
///   }
///   btv::RgbaImage out = btv::Compositor::compose(width, height, {0, 0, 0, 255}, views);
///   MyCanvas canvas(out);
///   btv::Compositor::annotate(canvas, width, height, views);
///   auto text = btv::Compositor::metadata("chest", views, 0, "BTView 1.0");
/// @endcode

#include "scene/ViewState.h"

#include <glm/vec2.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace btv {

/// @brief An 8-bit RGBA image, rows top-down.
struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

/// @brief 8-bit RGBA pixels that another object owns (an RgbaImage, a QImage), rows top-down and
/// `stride` bytes apart: a layout is composed from its views' images without copying them first.
struct RgbaView {
  const std::uint8_t *rgba = nullptr;
  int width = 0, height = 0;
  std::size_t stride = 0; ///< bytes from one row to the next
  /// The pixels of `image`, which must outlive the view.
  static RgbaView of(const RgbaImage &image) {
    return {image.rgba.data(), image.width, image.height,
            static_cast<std::size_t>(image.width) * 4};
  }
  static RgbaView of(const RgbaImage &&) = delete; // a temporary would be gone
};

/// @brief How a Canvas places text in its rectangle.
enum class TextAlign { TopLeft, TopCentre, Left, Right, Centre };

/// @brief The font of a piece of text: its pixel size and weight.
struct TextStyle {
  int pixelSize = 12;
  bool bold = false;
};

/// @brief Draws antialiased text and lines onto an image. Implemented by each program with its
/// own font rendering; coordinates are pixels from the top left.
class Canvas {
public:
  virtual ~Canvas() = default;
  /// Draws UTF-8 `text` in the rectangle (x, y, w, h), aligned as asked, in colour `rgb` (0..255).
  virtual void text(double x, double y, double w, double h, TextAlign align,
                    const std::string &text, const TextStyle &style,
                    const std::array<int, 3> &rgb) = 0;
  /// Draws a line from `a` to `b`, `width` pixels wide.
  virtual void line(const glm::dvec2 &a, const glm::dvec2 &b, double width,
                    const std::array<int, 3> &rgb) = 0;
  /// The advance of `text` in `style`, in pixels.
  [[nodiscard]] virtual int textWidth(const std::string &text, const TextStyle &style) const = 0;
  /// The height of one line of `style`, in pixels.
  [[nodiscard]] virtual int lineHeight(const TextStyle &style) const = 0;
};

/// @brief Which patient directions an image shows. Everything comes from the camera in LPS
/// patient space, and the scan's placement (from IPP/IOP for DICOM) already puts the volume in
/// the patient's own frame, so the letters are right for supine and prone scans alike: a prone
/// patient's anterior side faces the table, and "A" is drawn there.
class OrientationMarker {
public:
  /// The patient directions at the image's edges, e.g. anterior view: left "R", right "L",
  /// top "S", bottom "I". Oblique directions get two letters, the dominant first ("SA").
  struct Letters {
    std::string left, right, top, bottom;
  };
  static Letters edgeLetters(const Camera &camera);
  /// Letters for a patient-space direction: dominant component first, a second letter when the
  /// next component is more than tan(30°) of it.
  static std::string letters(const glm::dvec3 &lps);
  /// Draws the triad in the bottom-left corner of `area` and the edge letters; the top letter
  /// goes below the first `topMargin` pixels (kept for a caption). `scale` enlarges letters,
  /// triad and lines beyond their on-screen sizes (exported images: exportScale()).
  /// `assumed`: the scan's orientation is a guess (Placement::assumed); its letters are then
  /// grey with a question mark ("S?"), never the known letters' yellow.
  static void paint(Canvas &canvas, const PixelRect &area, const Camera &camera, int topMargin = 0,
                    double scale = 1.0, bool assumed = false);
  /// The scale of the marker on an exported image of width x height: 1 up to window sizes,
  /// growing with the image beyond (a 4096² screenshot gets letters five times as large as on
  /// screen).
  static double exportScale(int width, int height);
};

/// @brief One view's part of a composed image: its rendered image (the tile's size), what it
/// shows, and its caption in a layout (translated by the program).
struct ComposedView {
  RgbaView image; ///< the rendered view, the tile's size (its owner outlives the composing)
  ViewState view;
  std::string caption;
  /// The scan's orientation is a guess (Placement::assumed): its letters are marked so.
  bool orientationAssumed = false;
};

/// @brief Lays out, annotates and describes rendered views.
class Compositor {
public:
  /// Where view `index` of a layout of `views` (1; 2 side by side; 4 in 2x2) lies in an image
  /// of width x height. The tiles cover the image without overlap.
  static PixelRect tile(int index, int views, int width, int height);
  /// Each view's image in its tile, on `background` (RGBA, 0..255) where a tile is short.
  static RgbaImage compose(int width, int height, const std::array<std::uint8_t, 4> &background,
                           const std::vector<ComposedView> &views);
  /// compose() into `out`, width x height pixels `stride` bytes a row (a QImage's bits, say):
  /// the one copy of the views' pixels.
  static void composeInto(std::uint8_t *out, int width, int height, std::size_t stride,
                          const std::array<std::uint8_t, 4> &background,
                          const std::vector<ComposedView> &views);
  /// Draws each tile's orientation letters and, in a layout, its caption.
  static void annotate(Canvas &canvas, int width, int height,
                       const std::vector<ComposedView> &views);
  /// The pixel size of a tile's caption (and of the letters' margin above it).
  static TextStyle captionStyle(const PixelRect &tile);

  /// The PNG text of one view: "Scan", "Filter" (or the marching-cubes "Reference"),
  /// "Partition", "Continuity", "Isovalues", "Shading", "Camera", "Software".
  static std::map<std::string, std::string> metadata(const std::string &scan, const ViewState &view,
                                                     const std::string &software);
  /// The PNG text: the scan and view `active`, and for a layout "Layout" (1x2, 2x2) and
  /// "Filters" (each view's, in order).
  static std::map<std::string, std::string> metadata(const std::string &scan,
                                                     const std::vector<ComposedView> &views,
                                                     int active, const std::string &software);
  /// "target=(x,y,z) forward=(..) up=(..) halfHeight=.. zoom=.. projection=ortho".
  static std::string describeCamera(const Camera &camera);
  /// "-500:#eb9c7d:0.3 300:#f2eedf:1" for the visible surfaces.
  static std::string describeSurfaces(const ViewSettings &settings);
  /// "#rrggbb" for a colour of 0..1 channels.
  static std::string colorName(const glm::vec3 &color);
};

} // namespace btv
