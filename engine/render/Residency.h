#pragma once
/// @file Residency.h
/// @brief Which BT volumes are on the GPU: one renderer and upload per volume, whoever draws
/// it, freed when nothing shows the volume any more. The upload and its cull outputs are the
/// volume's; each view that draws it has a pass of its own there (RenderOptions::pass: its
/// G-buffer and the frame it continues), freed when the view moves on (retainPasses).
///
/// Usage (a current OpenGL 4.3 context):
/// @code
///   Residency gpu;
///   auto r = gpu.acquire(volume, config.lowestValue()); // uploads only the first time
///   r.value()->render(camera, options);
///   gpu.retain([&](const BTVolume &v) { return shown(v); }); // frees the others
/// @endcode

#include "core/BTVolume.h"
#include "core/Result.h"
#include "render/Renderer.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace btv {

class Residency {
public:
  /// The renderer holding `volume`, uploaded now if none does (pruned, or unpruned when
  /// `lowestIso` lies in the pruned band: uploadFor), and uploaded again without pruning when an
  /// isovalue moved into that band since, or when `options` differ from the upload's (a new
  /// pruning epsilon).
  Result<Renderer *> acquire(const std::shared_ptr<const BTVolume> &volume, float lowestIso,
                             const UploadOptions &options = {});
  /// The streamed upload of `volume` (a placeholder shown while its bricks convert): begun now
  /// (Renderer::beginStream) when none holds it. The caller appends the bricks as they come.
  Result<Renderer *> acquireStream(const std::shared_ptr<const BTVolume> &volume,
                                   const StreamOptions &options);
  /// The renderer holding `volume`, or null.
  [[nodiscard]] Renderer *find(const BTVolume *volume) const;
  /// The conversion behind the stream of `from` is done: `to`, the finished volume, takes over
  /// its upload (every brick appended), and the first acquire(to) takes it with the options it
  /// asks for, without uploading again. False when `from` has no upload.
  bool adopt(const BTVolume *from, const std::shared_ptr<const BTVolume> &to);
  /// Frees the uploads of volumes that are gone, and of those for which `keep` is false; returns
  /// how many it freed.
  std::size_t retain(const std::function<bool(const BTVolume &)> &keep);
  /// Frees the view passes (Renderer::releasePass) for which `keep(volume, pass)` is false: a
  /// view that shows another volume now leaves its G-buffer on this one's renderer no longer.
  void retainPasses(const std::function<bool(const BTVolume &, int pass)> &keep);
  /// Frees everything.
  void clear() {
    retain([](const BTVolume &) { return false; });
    m_resident.clear();
  }

  /// Bytes of GPU buffers of all uploads (each once).
  [[nodiscard]] std::uint64_t gpuBytes() const;
  /// Bytes of GPU buffers of `volume`'s upload (0 when it has none).
  [[nodiscard]] std::uint64_t gpuBytes(const BTVolume *volume) const;
  /// Uploads made so far.
  [[nodiscard]] std::uint64_t uploads() const { return m_uploads; }
  /// Cull passes run so far, by the uploads held now and by those freed (Renderer::cullPasses).
  [[nodiscard]] std::uint64_t cullPasses() const;
  [[nodiscard]] std::size_t size() const { return m_resident.size(); }

private:
  struct Resident {
    std::weak_ptr<const BTVolume> volume;
    std::unique_ptr<Renderer> renderer;
    UploadOptions options; ///< what it was uploaded with
    bool adopted = false;  ///< a stream's upload, taken over by the finished volume (adopt)
  };
  std::vector<Resident> m_resident;
  std::uint64_t m_uploads = 0;
  std::uint64_t m_freedCullPasses = 0; ///< those of the renderers freed
};

} // namespace btv
