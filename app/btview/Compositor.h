#pragma once
/// @file Compositor.h
/// @brief A view or a layout of views to one image: tiles, orientation letters, captions and
/// the PNG metadata. Used by the window's screenshots and by batch mode alike, so both write
/// the same picture and the same text chunks.

#include "ViewConfig.h"

#include "render/Camera.h"

#include <QColor>
#include <QImage>
#include <QRect>
#include <QSize>
#include <QString>

#include <map>
#include <vector>

namespace btview {

/// @brief One view's part of a composed image: its rendered image (the tile's size) and what
/// it shows.
struct ComposedView {
  QImage image;
  btv::Camera camera;
  ViewConfig config;
};

/// @brief Lays out and annotates rendered views.
///
/// Usage:
/// @code
///   std::vector<ComposedView> views;
///   for (int i = 0; i < n; ++i) {
///     const QRect t = Compositor::tile(i, n, size);
///     views.push_back({render(i, t.size()), camera(i), config(i)});
///   }
///   QImage png = Compositor::compose(size, background, views);
///   SceneRender::setMetadata(png, Compositor::metadata(scanName, views, active));
/// @endcode
class Compositor {
public:
  /// Where view `index` of a layout of `views` (1; 2 side by side; 4 in 2x2) lies in an image
  /// of `size`. The tiles cover the image without overlap.
  static QRect tile(int index, int views, QSize size);
  /// The image of `size`: each view in its tile, with the orientation letters and, in a
  /// layout, its caption (the filter, or the marching-cubes reference).
  static QImage compose(QSize size, const QColor &background,
                        const std::vector<ComposedView> &views);
  /// The caption of a view in a layout.
  static QString caption(const ViewConfig &config);
  /// The PNG text: the scan and view `active` (filter, isovalues, camera), and for a layout
  /// "Layout" (1x2, 2x2) and "Filters" (each view's, in order).
  static std::map<QString, QString> metadata(const QString &scan,
                                             const std::vector<ComposedView> &views, int active);
};

} // namespace btview
