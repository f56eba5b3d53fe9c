#pragma once
/// @file SessionFile.h
/// @brief A saved session: everything that reproduces the views, as a documented JSON file
/// (docs/session.md): the scan (path, series and its UID, crop, assumed orientation), the
/// layout and camera linking, each view's filter, isosurfaces, lighting, clipping and camera,
/// the slice views, their window, and the cursor.

#include "Converter.h"
#include "Measurement.h"
#include "Session.h"
#include "SliceRender.h"
#include "ViewConfig.h"

#include "core/Result.h"
#include "render/Camera.h"

#include <Eigen/Core>
#include <QByteArray>
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace btview {

/// @brief One view of a session.
struct SessionView {
  ViewConfig config;
  btv::Camera camera;
  bool operator==(const SessionView &) const = default;
};

/// @brief The contents of a session file.
struct SessionFile {
  static constexpr int kVersion = 1;
  QString scanPath;                     ///< as opened (a folder, a file, "sphere:N", ":sample")
  QString series;                       ///< DICOM: the series' 1-based index (LoadOptions)
  QString seriesUid;                    ///< DICOM: its SeriesInstanceUID, checked on restore
  std::optional<btv::Region> crop;      ///< the samples kept
  QString orientation;                  ///< LoadOptions::orientation
  QString layout = QStringLiteral("1"); ///< a layout's id (btview::layouts())
  int active = 0;
  bool linked = true;
  /// The 3D views, Session::kMaxViews of them (the hidden ones' too).
  std::vector<SessionView> views = std::vector<SessionView>(Session::kMaxViews);
  /// The slice views, by the model's index (initialSliceViews()).
  std::vector<SliceViewState> slices = initialSliceViews();
  std::optional<btv::Window> window;
  std::optional<Eigen::Vector3d> cursor; ///< patient (LPS, mm)
  std::vector<Measurement> measurements;

  /// The JSON text (UTF-8, indented).
  [[nodiscard]] QByteArray toJson() const;
  /// Parses a session file's text; an error names what is wrong (`name`: the file, for it).
  static btv::Result<SessionFile> fromJson(const QByteArray &json, const QString &name);
  /// The source to open: path, series, crop and orientation.
  [[nodiscard]] ScanSource source() const;
};

} // namespace btview
