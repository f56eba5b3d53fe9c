#pragma once
/// @file FramePacing.h
/// @brief How a view paces its frames: the exact frame or the preview while a drag outpaces
/// exact frames, at what resolution, and whether new content shows its preview first. Qt-free:
/// it learns from the frames the view shows.

namespace btview {

/// @brief A view's frame pacing.
///
/// Usage:
/// @code
///   FramePacing pacing;
///   pacing.newContent(worker.softwareRendering(), scanAtHand);
///   const FramePacing::Next n = pacing.next(dragging, scanAtHand);  // n.proxy, n.scale
///   ...
///   pacing.shown(result.proxy, result.refined, result.milliseconds, result.scale);
/// @endcode
class FramePacing {
public:
  /// Exact frames slower than this make drags draw the preview (the scan's flying-edges mesh).
  static constexpr double kProxyAboveMs = 100.0;
  /// What a frame during a drag aims at: its resolution scales with the square root of the
  /// time ratio (pixels scale with its square), learnt from the latest exact frame.
  static constexpr double kInteractiveMs = 40.0;
  /// The smallest resolution of a drag's frames where a preview can stand in (slower frames
  /// draw it instead)...
  static constexpr double kSmallestScale = 0.25;
  /// ...and where exact frames draw the drag (the CPU backend, or no scan to preview): an
  /// eighth, so that a full-size view keeps near kInteractiveMs.
  static constexpr double kSmallestExactScale = 0.125;

  /// @brief The kind of frame to ask for.
  struct Next {
    bool proxy = false;        ///< the preview instead of the exact frame
    double scale = 1.0;        ///< the resolution relative to the view's
    bool previewFirst = false; ///< the preview first, then the exact frame in the same turn
  };

  /// The next frame: `interacting` while a drag or the wheel moves the camera; `canPreview`
  /// when the scan is at hand and the view is not the marching-cubes one.
  [[nodiscard]] Next next(bool interacting, bool canPreview) const;
  /// New content (scan, volume or filter): where exact frames are slow (as measured, or on
  /// software OpenGL before one is timed, where they take seconds) its preview comes first.
  void newContent(bool softwareRendering, bool canPreview);
  /// A frame was shown: a preview, a partial exact frame (`refined` below 1) or an exact one.
  void shown(bool proxy, double refined, double milliseconds, double scale);

  /// The last exact frame at full resolution, in milliseconds (0: none yet).
  [[nodiscard]] double fullFrameMs() const { return m_fullFrameMs; }
  /// The last preview, per pixel of the view at full resolution (0: none yet).
  [[nodiscard]] double proxyFrameMs() const { return m_proxyFrameMs; }

private:
  double m_fullFrameMs = 0.0, m_proxyFrameMs = 0.0;
  /// The latest complete exact frame's time, scaled to the full resolution (ms / scale²).
  double m_exactFrameMs = 0.0;
  bool m_previewFirst = false;
};

} // namespace btview
