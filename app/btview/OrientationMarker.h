#pragma once
/// @file OrientationMarker.h
/// @brief The patient-orientation overlay: axis triad with A/P/L/R/S/I letters and edge letters.

#include "render/Renderer.h"

#include <QPainter>
#include <QRect>
#include <QString>

namespace btview {

/// @brief Works out and paints which patient directions the image shows. Everything comes from
/// the camera in LPS patient space, and the scan's placement (from IPP/IOP for DICOM) already
/// puts the volume in the patient's own frame, so the letters are right for supine and prone
/// scans alike: a prone patient's anterior side faces the table, and "A" is drawn there.
///
/// Usage:
/// @code
///   OrientationMarker::Letters l = OrientationMarker::edgeLetters(camera);
///   OrientationMarker::paint(painter, rect(), camera);
/// @endcode
class OrientationMarker {
public:
  /// The patient directions at the image's edges, e.g. anterior view: left "R", right "L",
  /// top "S", bottom "I". Oblique directions get two letters, the dominant first ("SA").
  struct Letters {
    QString left, right, top, bottom;
  };
  static Letters edgeLetters(const btv::Camera &camera);
  /// Letters for a patient-space direction: dominant component first, a second letter when the
  /// next component is more than tan(30°) of it.
  static QString letters(const glm::dvec3 &lps);
  /// Draws the triad in the bottom-left corner of `area` and the edge letters; the top letter
  /// goes below the first `topMargin` pixels (kept for a caption). `scale` enlarges letters,
  /// triad and lines beyond their on-screen sizes (exported images: exportScale()).
  static void paint(QPainter &painter, const QRect &area, const btv::Camera &camera,
                    int topMargin = 0, double scale = 1.0);
  /// The scale of the marker on an exported image of `size`: 1 up to window sizes, growing with
  /// the image beyond (a 4096² screenshot gets letters five times as large as on screen).
  static double exportScale(const QSize &size);
};

} // namespace btview
