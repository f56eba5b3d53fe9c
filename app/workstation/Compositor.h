#pragma once
/// @file Compositor.h
/// @brief The workstation's front end of btv::Compositor (engine/scene): QImage in and out, and
/// a btv::Canvas that draws the letters and captions with QPainter. The window's screenshots,
/// its views' overlay and batch mode all go through it, so they write the same picture and the
/// same text chunks.

#include "ViewConfig.h"

#include "scene/Compositor.h"

#include <QColor>
#include <QFont>
#include <QImage>
#include <QPainter>
#include <QRect>
#include <QSize>
#include <QString>

#include <map>
#include <vector>

namespace btview {

/// @brief A btv::Canvas on a QPainter: the painter's font at the asked pixel size and weight,
/// antialiased.
class QtCanvas final : public btv::Canvas {
public:
  explicit QtCanvas(QPainter &painter);
  ~QtCanvas() override;
  QtCanvas(const QtCanvas &) = delete;
  QtCanvas &operator=(const QtCanvas &) = delete;

  void text(double x, double y, double w, double h, btv::TextAlign align, const std::string &text,
            const btv::TextStyle &style, const std::array<int, 3> &rgb) override;
  void line(const glm::dvec2 &a, const glm::dvec2 &b, double width,
            const std::array<int, 3> &rgb) override;
  [[nodiscard]] int textWidth(const std::string &text, const btv::TextStyle &style) const override;
  [[nodiscard]] int lineHeight(const btv::TextStyle &style) const override;

private:
  [[nodiscard]] QFont font(const btv::TextStyle &style) const;
  QPainter &m_painter;
  QFont m_base;
};

/// @brief One view's part of a composed image: its rendered image (the tile's size) and what
/// it shows.
struct ComposedView {
  QImage image;
  btv::Camera camera;
  ViewConfig config;
  bool orientationAssumed = false; ///< btv::ComposedView::orientationAssumed
};

/// @brief Lays out and annotates rendered views (btv::Compositor, with Qt images and text).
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
  /// Where view `index` of a layout of `views` lies in an image of `size` (btv::Compositor::tile).
  static QRect tile(int index, int views, QSize size);
  /// The image of `size`: each view in its tile, with the orientation letters and, in a
  /// layout, its caption (the filter, or the marching-cubes reference).
  /// Without `annotate`, the views' images alone.
  static QImage compose(QSize size, const QColor &background,
                        const std::vector<ComposedView> &views, bool annotate = true);
  /// The caption of a view in a layout, translated.
  static QString caption(const ViewConfig &config);
  /// The PNG text of one view (btv::Compositor::metadata).
  static std::map<QString, QString> metadata(const QString &scan, const ViewConfig &config,
                                             const btv::Camera &camera);
  /// The PNG text: the scan and view `active` (filter, isovalues, camera), and for a layout
  /// "Layout" (1x2, 2x2) and "Filters" (each view's, in order).
  /// "Software" names the backend that drew the BT views (`cpu`: the CPU ray caster).
  static std::map<QString, QString> metadata(const QString &scan,
                                             const std::vector<ComposedView> &views, int active,
                                             bool cpu = false);
  /// "BTView <version>", the PNG's "Software", with " (CPU ray caster)" where it drew (as
  /// `btvol render` writes it).
  static std::string software(bool cpu = false);
};

} // namespace btview
