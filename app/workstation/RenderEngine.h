#pragma once
/// @file RenderEngine.h
/// @brief The render thread's state behind RenderWorker (its pimpl): the context shared with
/// the views, the volumes' GPU residency, the CPU ray casters, the meshes, the streamed
/// conversions and the underlays of refined frames. Only the render thread touches it, besides
/// its two atomics. Internal to the workstation.

#include "MarchingCubes.h"
#include "RenderWorker.h"
#include "SceneRender.h"

#include "render/CpuRayCaster.h"
#include "render/Residency.h"
#include "scene/BrickStream.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QPoint>
#include <QString>

#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

namespace btview {

/// A result for `q`, with what it shows copied from it.
inline FrameResult resultFor(const FrameRequest &q) {
  FrameResult out;
  out.client = q.client;
  out.identity = q.identity;
  out.view = q.view;
  out.proxy = q.proxy;
  out.serial = q.serial;
  out.scale = q.scale;
  return out;
}

/// The render thread's state: its context, one renderer per volume shown and the mesh renderer.
class RenderWorker::Engine {
public:
  /// RenderWorker::setMinimumExactMs (set on the GUI thread, read on the render thread).
  std::atomic<double> minExactMs{0.0};
  /// Exact frames come from the CPU backend (RenderWorker::setBackend).
  std::atomic<bool> cpuBackend{false};

  /// Creates the context in the views' share group (on the render thread, where it becomes
  /// current with `surface`).
  QString start(QOffscreenSurface *surface);

  [[nodiscard]] const QString &description() const { return m_description; }

  void stop();

  /// The view no longer shows anything (hidden or gone): what only it showed is freed.
  void release(int client);

  void discard(const GpuFrame &frame);

  [[nodiscard]] std::uint64_t uploads() const { return m_gpu.uploads(); }
  [[nodiscard]] std::uint64_t cullPasses() const { return m_gpu.cullPasses(); }

  /// Every upload once, and the meshes.
  [[nodiscard]] std::uint64_t gpuBytes() const { return m_gpu.gpuBytes() + m_meshes.gpuBytes(); }

  /// What `client` shows, per view.
  [[nodiscard]] std::map<int, std::uint64_t> clientBytes() const;

  /// Renders `q`: into a texture for a view, or read back (`readback`, screenshots, tiled). An
  /// exact frame into a texture shows itself while it is drawn through `refine`.
  FrameResult render(const FrameRequest &q, bool readback, const Refinement *refine = nullptr);

  /// Whether the exact frame of `q` is expected to take longer than a refinement step (its
  /// volume's last exact frame, per pixel).
  [[nodiscard]] bool slow(const FrameRequest &q, double everyMs) const;
  /// The exact frame of `q` is known to be quick (well under a refinement step): drawn at once,
  /// without the refinement's waits between chunks.
  [[nodiscard]] bool quick(const FrameRequest &q, double everyMs) const;

  /// Keeps a copy of `frame` (a preview just rendered) for the refinement that follows it.
  void keepUnderlay(const GpuFrame &frame);
  [[nodiscard]] unsigned underlay() const { return m_underlay; }
  void dropUnderlay();

  // --- streams: an on-demand conversion's bricks, drawn as they arrive ---------------------
  void attachStream(const std::shared_ptr<const btv::BTVolume> &volume,
                    const std::shared_ptr<btv::BrickStream> &stream);

  /// Appends what each stream has queued; the volumes that gained bricks.
  std::vector<const btv::BTVolume *> drainStreams();

  /// The conversion behind `stream` is done (`finished`) or abandoned (null).
  void endStream(const std::shared_ptr<btv::BrickStream> &stream,
                 const std::shared_ptr<const btv::BTVolume> &finished);

  /// Whether `q` draws a stream's volume: its bricks began to arrive and it is converted for
  /// every isovalue `q` shows.
  [[nodiscard]] bool streamed(const FrameRequest &q) const { return streamFor(q) != nullptr; }
  /// The fraction of a streamed volume's planned bricks on the GPU.
  [[nodiscard]] double streamedFraction(const FrameRequest &q) const;

  /// The preview under a streamed frame of `q`: kept while the view's camera, size and surfaces
  /// stay, rendered again otherwise.
  void prepareStreamUnderlay(const FrameRequest &q);

private:
  struct Streamed {
    std::weak_ptr<const btv::BTVolume> volume; ///< the placeholder the views show
    std::shared_ptr<btv::BrickStream> stream;
    QString error; ///< why its bricks stopped going to the GPU
  };
  struct StreamUnderlay {
    int client = 0;
    btv::FrameSpec frame; ///< the frame it is the preview of
    unsigned texture = 0;
    /// Whether it shows where the surfaces of the frame `o` asks for lie.
    [[nodiscard]] bool same(const StreamUnderlay &o) const {
      return client == o.client && frame.sameGeometry(o.frame);
    }
  };
  [[nodiscard]] const Streamed *streamFor(const FrameRequest &q) const;
  void dropStreamUnderlay();

  /// The exact frame's time of `q` from its volume's last one, per pixel (none yet: unknown).
  [[nodiscard]] std::optional<double> expectedMs(const FrameRequest &q) const;

  /// Frees the uploads that no view shows any more (or whose volume is gone).
  void prune();

  /// The CPU ray caster of `volume`, with its brick ranges (made once per volume).
  btv::CpuRayCaster &casterFor(const std::shared_ptr<const btv::BTVolume> &volume);

public:
  PickResult pick(const std::shared_ptr<const btv::BTVolume> &volume, const btv::ViewState &view,
                  int width, int height, QPoint pixel);

private:
  /// The CPU backend's frame of `q`: from the volume in memory, nothing uploaded.
  btv::Status renderCpu(const FrameRequest &q, FrameResult &out, bool readback,
                        const Refinement *refine);

  /// A screenshot's frame, by either backend (btv::FrameRenderer): in tiles of q.maxTile, with
  /// its progress and cancel.
  btv::Status readBack(btv::FrameRenderer &renderer, const FrameRequest &q, FrameResult &out);

  btv::Status renderBt(const FrameRequest &q, FrameResult &out, bool readback,
                       const Refinement *refine);

  btv::Status renderMesh(const FrameRequest &q, FrameResult &out, bool readback);

  std::unique_ptr<QOpenGLContext> m_ctx;
  QString m_description, m_error;
  btv::Residency m_gpu; ///< one upload per volume shown
  /// The CPU backend's casters (their bricks' ranges), one per volume shown, kept with it.
  std::map<const btv::BTVolume *,
           std::pair<std::weak_ptr<const btv::BTVolume>, std::unique_ptr<btv::CpuRayCaster>>>
      m_casters;
  /// Volumes whose upload the GPU refused: the CPU ray caster draws them on the GL backend too.
  std::map<const btv::BTVolume *, std::weak_ptr<const btv::BTVolume>> m_gpuRefused;
  std::map<int, std::weak_ptr<const btv::BTVolume>> m_shows; ///< per view: the volume it shows
  std::set<int> m_meshUsers; ///< shown views that drew the scan's meshes
  ScanMeshes m_meshes;       ///< the marching-cubes views' and the previews' meshes
  /// Per volume shown: its last exact frame's milliseconds per pixel (which frames refine).
  std::map<const btv::BTVolume *, double> m_exactMsPerPixel;
  unsigned m_underlay = 0;         ///< the preview under the frame being refined
  std::vector<Streamed> m_streams; ///< conversions whose bricks arrive as they convert
  StreamUnderlay m_streamUnderlay; ///< the preview under the streamed frames
};

} // namespace btview
