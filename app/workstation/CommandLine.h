#pragma once
/// @file CommandLine.h
/// @brief btview's command line, parsed before any QApplication exists so that batch mode never
/// needs a display.

#include "FilterChoice.h"
#include "Measurement.h"
#include "SliceRender.h"
#include "ViewConfig.h"

#include "render/Renderer.h"
#include "scene/Slice.h"

#include <Eigen/Core>
#include <QCoreApplication>
#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace btview {

/// @brief The parsed arguments of `btview [PATH] [options]`.
///
/// Usage:
/// @code
///   CommandLine cl = CommandLine::parse(args);   // args without the program name
///   if (!cl.error.isEmpty()) { fputs(cl.error); return 2; }
///   if (cl.batch()) return BatchMode::run(cl);
/// @endcode
struct CommandLine {
  Q_DECLARE_TR_FUNCTIONS(btview::CommandLine)

public:
  QString path;             ///< scan to open; empty: none (GUI) or the bundled sample (batch)
  QString series;           ///< DICOM series (index or UID)
  QString orientation;      ///< --orientation (btv::LoadOptions::orientation)
  QString screenshot;       ///< batch mode: write this PNG and exit
  QString secondaryCapture; ///< batch mode: also this DICOM Secondary Capture of the picture
  QString send;             ///< batch mode: send the Secondary Capture to AET@HOST:PORT
  /// --backend: who draws the exact frames, "gl", "cpu" or "auto" (empty: auto, the CPU ray
  /// caster on a software renderer and the GPU otherwise).
  QString backend;
  QSize size{800, 600};
  btv::StandardView view = btv::StandardView::Anterior;
  double azimuth = 0.0, elevation = 0.0;
  double zoom = 1.0;                  ///< magnification of the standard framing
  std::optional<FilterChoice> filter; ///< --filter (and --partition/--continuity)
  std::vector<FilterChoice> filters;  ///< --filters a,b,c,d (one per view of the layout)
  /// A partition was named (--partition, or FILTER:PARTITION): it is kept; otherwise the
  /// planner may take a coarser one that fits.
  bool partitionGiven = false;
  /// Views (indices into `filters`) given as "mc": the marching-cubes reference.
  std::vector<int> marchingCubesViews;
  /// --layout: the id of a layout (btview::layouts(): "1", "1x2", "2x2", "mpr", "slice").
  QString layout = QStringLiteral("1");
  std::optional<Eigen::Vector3d> cursor; ///< --cursor X Y Z (LPS, mm)
  QString window;                        ///< --window W/L or a preset's name
  btv::Clipping clipping;                ///< --clip-box, --clip-plane
  QString session;                       ///< --session FILE.json
  /// Batch mode: the views' cameras (a session's), instead of the standard view's.
  std::vector<btv::Camera> cameras;
  /// Batch mode: the slice views, by the model's index (a session's; none: through the cursor
  /// or the middle ones).
  std::vector<SliceViewState> slices;
  /// Batch mode: the measurements drawn in the views (a session's).
  std::vector<Measurement> measurements;
  std::vector<Surface> surfaces; ///< --iso
  bool transparent = false, phong = false, perspective = false;
  bool overlay = true; ///< the orientation letters and captions (--no-overlay leaves them out)
  bool help = false, version = false;
  QString error; ///< non-empty when the arguments are wrong

  [[nodiscard]] bool batch() const { return !screenshot.isEmpty(); }
  static CommandLine parse(const QStringList &args);
  static QString usage();
  static std::optional<Surface> parseIso(const QString &text);
  static std::optional<btv::StandardView> parseView(const QString &text);
  static QString viewName(btv::StandardView view);
};

} // namespace btview
