#include "RenderWorker.h"

#include "MarchingCubes.h"
#include "SceneRender.h"
#include "Threads.h"

#include "core/Convolve.h"
#include "render/Caps.h"
#include "render/MeshRenderer.h"
#include "render/Residency.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QOffscreenSurface>
#include <QOpenGLContext>

#include <algorithm>
#include <array>
#include <chrono>
#include <future>
#include <set>

namespace btview {

namespace {
/// A result for `q`, with what it shows copied from it.
FrameResult resultFor(const FrameRequest &q) {
  FrameResult out;
  out.client = q.client;
  out.identity = q.identity;
  out.view = q.view;
  out.proxy = q.proxy;
  out.serial = q.serial;
  out.scale = q.scale;
  return out;
}
} // namespace

/// The render thread's state: its context, one renderer per volume shown and the mesh renderer.
class RenderWorker::Engine {
public:
  /// RenderWorker::setMinimumExactMs (set on the GUI thread, read on the render thread).
  std::atomic<double> minExactMs{0.0};
  /// Exact frames come from the CPU backend (RenderWorker::setBackend).
  std::atomic<bool> cpuBackend{false};

  /// Creates the context in the views' share group (on the render thread, where it becomes
  /// current with `surface`).
  QString start(QOffscreenSurface *surface) {
    QOpenGLContext *share = QOpenGLContext::globalShareContext();
    if (!share)
      return m_error = tr("OpenGL: there is no context to share with the views (the application "
                          "must set Qt::AA_ShareOpenGLContexts before it starts)");
    auto ctx = std::make_unique<QOpenGLContext>();
    ctx->setShareContext(share);
    ctx->setFormat(share->format());
    if (!ctx->create() || !ctx->makeCurrent(surface))
      return m_error = tr("OpenGL: could not create a context shared with the views");
    const QSurfaceFormat f = ctx->format();
    m_description = QString::fromStdString(btv::currentContextDescription()) +
                    QStringLiteral(", shared with the views");
    if (f.version() < qMakePair(4, 3) || f.profile() != QSurfaceFormat::CoreProfile) {
      m_error = tr("OpenGL: BTView needs OpenGL 4.3 core; this driver gives %1").arg(m_description);
      return m_error;
    }
    m_ctx = std::move(ctx);
    return {};
  }

  [[nodiscard]] const QString &description() const { return m_description; }

  void stop() {
    dropUnderlay();
    dropStreamUnderlay();
    for (Streamed &st : m_streams)
      st.stream->setNotify({});
    m_streams.clear();
    m_gpu.clear();
    m_meshes.reset();
    if (m_ctx)
      m_ctx->doneCurrent();
    m_ctx.reset();
  }

  /// The view no longer shows anything (hidden or gone): what only it showed is freed.
  void release(int client) {
    m_shows.erase(client);
    m_meshUsers.erase(client);
    prune();
  }

  void discard(const GpuFrame &frame) {
    if (m_ctx)
      btv::releaseFrameTexture(frame.texture, frame.fence);
  }

  [[nodiscard]] std::uint64_t uploads() const { return m_gpu.uploads(); }
  [[nodiscard]] std::uint64_t cullPasses() const { return m_gpu.cullPasses(); }

  /// Every upload once, and the meshes.
  [[nodiscard]] std::uint64_t gpuBytes() const { return m_gpu.gpuBytes() + m_meshes.gpuBytes(); }

  /// What `client` shows, per view.
  [[nodiscard]] std::map<int, std::uint64_t> clientBytes() const {
    std::map<int, std::uint64_t> out;
    for (const auto &[client, volume] : m_shows)
      out[client] += m_gpu.gpuBytes(volume.lock().get());
    for (int client : m_meshUsers)
      out[client] += m_meshes.gpuBytes();
    return out;
  }

  /// Renders `q`: into a texture for a view, or read back (`readback`, screenshots, tiled). An
  /// exact frame into a texture shows itself while it is drawn through `refine`.
  FrameResult render(const FrameRequest &q, bool readback, const Refinement *refine = nullptr) {
    FrameResult out = resultFor(q);
    QElapsedTimer clock;
    clock.start();
    const bool mesh = q.view.settings.marchingCubes || q.proxy;
    // What the view shows now: the previous volume of this view leaves the GPU first, unless
    // another view still shows it.
    m_shows[q.client] = q.volume;
    // The scan's meshes (the marching-cubes view, or the preview of a slow view's drags) stay
    // while a view that drew them is shown: its next drag needs no new extraction.
    if (mesh)
      m_meshUsers.insert(q.client);
    prune();
    btv::Status status = btv::Ok{};
    if (!m_ctx) {
      status = btv::makeError(m_error.isEmpty() ? std::string("render: no OpenGL context")
                                                : m_error.toStdString());
    } else if (mesh) {
      status = renderMesh(q, out, readback);
    } else {
      status = renderBt(q, out, readback, refine);
      // A slowed renderer (setMinimumExactMs): a complete exact frame waits out the rest.
      const double least = minExactMs.load();
      if (status && !readback && least > 0.0 && out.frame.refined >= 1.0)
        if (const double ms = static_cast<double>(clock.nsecsElapsed()) / 1e6; ms < least)
          QThread::usleep(static_cast<unsigned long>((least - ms) * 1000.0));
    }
    out.milliseconds = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    out.ok = static_cast<bool>(status);
    out.refined = out.frame.refined;
    if (out.ok && !mesh && !readback && out.refined == 1.0 && q.volume)
      m_exactMsPerPixel[q.volume.get()] =
          out.milliseconds / (static_cast<double>(q.width) * static_cast<double>(q.height));
    if (!status)
      out.error = QString::fromStdString(status.error().message);
    return out;
  }

  /// Whether the exact frame of `q` is expected to take longer than a refinement step (its
  /// volume's last exact frame, per pixel).
  [[nodiscard]] bool slow(const FrameRequest &q, double everyMs) const {
    const std::optional<double> ms = expectedMs(q);
    return ms && *ms >= everyMs;
  }
  /// The exact frame of `q` is known to be quick (well under a refinement step): drawn at once,
  /// without the refinement's waits between chunks.
  [[nodiscard]] bool quick(const FrameRequest &q, double everyMs) const {
    const std::optional<double> ms = expectedMs(q);
    return ms && *ms < everyMs / 4;
  }

  /// Keeps a copy of `frame` (a preview just rendered) for the refinement that follows it.
  void keepUnderlay(const GpuFrame &frame) {
    dropUnderlay();
    if (m_ctx && frame.texture != 0)
      m_underlay = btv::copyFrameTexture(frame.texture, frame.width, frame.height);
  }
  [[nodiscard]] unsigned underlay() const { return m_underlay; }
  void dropUnderlay() {
    if (m_ctx && m_underlay != 0)
      btv::releaseFrameTexture(m_underlay, nullptr);
    m_underlay = 0;
  }

  // --- streams: an on-demand conversion's bricks, drawn as they arrive ---------------------
  void attachStream(const std::shared_ptr<const btv::BTVolume> &volume,
                    const std::shared_ptr<btv::BrickStream> &stream) {
    m_streams.push_back(Streamed{volume, stream, {}});
  }

  /// Appends what each stream has queued; the volumes that gained bricks.
  std::vector<const btv::BTVolume *> drainStreams() {
    std::vector<const btv::BTVolume *> advanced;
    for (Streamed &s : m_streams) {
      const std::shared_ptr<const btv::BTVolume> volume = s.volume.lock();
      if (!volume || !s.error.isEmpty() || !m_ctx)
        continue;
      const std::vector<std::shared_ptr<const btv::BrickBatch>> batches = s.stream->take();
      if (batches.empty())
        continue;
      btv::StreamOptions so;
      so.brickSize = s.stream->brickSize();
      so.planned = s.stream->planned();
      so.isovalues = s.stream->isovalues();
      auto renderer = m_gpu.acquireStream(volume, so);
      btv::Status status = btv::Ok{};
      if (!renderer)
        status = renderer.error();
      for (std::size_t i = 0; i < batches.size() && status; ++i)
        if (auto kept = renderer.value()->append(*batches[i]); !kept)
          status = kept.error();
      if (!status) {
        // The views go on showing the preview; the finished volume uploads as usual.
        s.error = QString::fromStdString(status.error().message);
        s.stream->setNotify({});
        m_gpu.retain([&](const btv::BTVolume &v) { return &v != volume.get(); });
        continue;
      }
      advanced.push_back(volume.get());
    }
    return advanced;
  }

  /// The conversion behind `stream` is done (`finished`) or abandoned (null).
  void endStream(const std::shared_ptr<btv::BrickStream> &stream,
                 const std::shared_ptr<const btv::BTVolume> &finished) {
    const auto it = std::find_if(m_streams.begin(), m_streams.end(),
                                 [&](const Streamed &s) { return s.stream == stream; });
    if (it == m_streams.end())
      return;
    stream->setNotify({});
    const std::shared_ptr<const btv::BTVolume> placeholder = it->volume.lock();
    btv::Renderer *renderer =
        placeholder && it->error.isEmpty() ? m_gpu.find(placeholder.get()) : nullptr;
    bool adopted = false;
    if (renderer != nullptr && finished) {
      btv::Status status = btv::Ok{};
      for (const auto &batch : stream->take())
        if (auto kept = renderer->append(*batch); !kept)
          status = kept.error();
      // What no slab sent (the render thread was behind) comes from the finished volume.
      if (const std::vector<std::uint32_t> rest = stream->unsent(); status && !rest.empty())
        if (auto kept = renderer->append(
                btv::packBricks(*finished, stream->brickSize(), rest, stream->isovalues()));
            !kept)
          status = kept.error();
      adopted = status && m_gpu.adopt(placeholder.get(), finished);
    }
    m_streams.erase(it);
    if (!adopted && placeholder)
      m_gpu.retain([&](const btv::BTVolume &v) { return &v != placeholder.get(); });
    dropStreamUnderlay();
    btv::returnFreedMemory();
  }

  /// Whether `q` draws a stream's volume: its bricks began to arrive and it is converted for
  /// every isovalue `q` shows.
  [[nodiscard]] bool streamed(const FrameRequest &q) const { return streamFor(q) != nullptr; }
  /// The fraction of a streamed volume's planned bricks on the GPU.
  [[nodiscard]] double streamedFraction(const FrameRequest &q) const {
    const Streamed *s = streamFor(q);
    const btv::Renderer *r = s != nullptr ? m_gpu.find(q.volume.get()) : nullptr;
    if (r == nullptr || !s->stream->planned())
      return 0.0;
    const auto planned = static_cast<double>(s->stream->plannedCount());
    return planned > 0
               ? std::min(1.0, static_cast<double>(r->uploadStats().presentBricks) / planned)
               : 1.0;
  }

  /// The preview under a streamed frame of `q`: kept while the view's camera, size and surfaces
  /// stay, rendered again otherwise.
  void prepareStreamUnderlay(const FrameRequest &q) {
    StreamUnderlay key{
        q.client,
        SceneRender::frame(q.view.camera, q.view.settings, q.width, q.height, q.background), 0};
    if (m_streamUnderlay.texture != 0 && m_streamUnderlay.same(key))
      return;
    dropStreamUnderlay();
    FrameRequest preview = q;
    preview.proxy = true;
    FrameResult first = render(preview, false);
    if (!first.ok || first.frame.texture == 0)
      return;
    key.texture = btv::copyFrameTexture(first.frame.texture, first.frame.width, first.frame.height);
    discard(first.frame);
    m_streamUnderlay = std::move(key);
  }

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
  [[nodiscard]] const Streamed *streamFor(const FrameRequest &q) const {
    if (!q.volume || q.proxy || q.view.settings.marchingCubes || !m_ctx)
      return nullptr;
    for (const Streamed &s : m_streams)
      if (s.error.isEmpty() && s.volume.lock() == q.volume && m_gpu.find(q.volume.get())) {
        const std::vector<float> &isos = s.stream->isovalues();
        for (const btv::IsoSurface &surface : q.view.settings.renderSurfaces())
          if (std::find(isos.begin(), isos.end(), surface.value) == isos.end())
            return nullptr;
        return &s;
      }
    return nullptr;
  }
  void dropStreamUnderlay() {
    if (m_ctx && m_streamUnderlay.texture != 0)
      btv::releaseFrameTexture(m_streamUnderlay.texture, nullptr);
    m_streamUnderlay = StreamUnderlay{};
  }

  /// The exact frame's time of `q` from its volume's last one, per pixel (none yet: unknown).
  [[nodiscard]] std::optional<double> expectedMs(const FrameRequest &q) const {
    const auto it = m_exactMsPerPixel.find(q.volume.get());
    if (it == m_exactMsPerPixel.end())
      return std::nullopt;
    return it->second * static_cast<double>(q.width) * static_cast<double>(q.height);
  }

  /// Frees the uploads that no view shows any more (or whose volume is gone).
  void prune() {
    std::erase_if(m_exactMsPerPixel, [this](const auto &timed) {
      return std::none_of(m_shows.begin(), m_shows.end(), [&](const auto &shown) {
        return shown.second.lock().get() == timed.first;
      });
    });
    std::erase_if(m_streams, [](const Streamed &s) { return s.volume.expired(); });
    std::erase_if(m_gpuRefused, [](const auto &r) { return r.second.expired(); });
    std::erase_if(m_casters, [this](const auto &c) {
      return c.second.first.expired() ||
             std::none_of(m_shows.begin(), m_shows.end(),
                          [&](const auto &shown) { return shown.second.lock().get() == c.first; });
    });
    std::size_t freed = m_gpu.retain([this](const btv::BTVolume &v) {
      return std::any_of(m_shows.begin(), m_shows.end(),
                         [&](const auto &shown) { return shown.second.lock().get() == &v; }) ||
             std::any_of(m_streams.begin(), m_streams.end(),
                         [&](const Streamed &s) { return s.volume.lock().get() == &v; });
    });
    // A view's pass (its G-buffer) stays only on the renderer of the volume it shows.
    m_gpu.retainPasses([this](const btv::BTVolume &v, int client) {
      const auto it = m_shows.find(client);
      return it != m_shows.end() && it->second.lock().get() == &v;
    });
    if (!m_meshes.empty() && (m_meshUsers.empty() || !m_meshes.holds())) {
      m_meshes.reset();
      ++freed;
    }
    if (freed > 0)
      btv::returnFreedMemory(); // staging copies and (on llvmpipe) the buffers themselves
  }

  /// The CPU ray caster of `volume`, with its brick ranges (made once per volume).
  btv::CpuRayCaster &casterFor(const std::shared_ptr<const btv::BTVolume> &volume) {
    auto it = m_casters.find(volume.get());
    if (it != m_casters.end() && !it->second.first.expired())
      return *it->second.second;
    // An extension that shares an earlier volume's weights takes its kept bricks' ranges from
    // that volume's caster: an isovalue change then reads only the new bricks.
    std::unique_ptr<btv::CpuRayCaster> made;
    for (const auto &[key, entry] : m_casters)
      if (const auto earlier = entry.first.lock();
          earlier && key != volume.get() && volume->sharesWeightsWith(*earlier)) {
        made = std::make_unique<btv::CpuRayCaster>(*volume, *entry.second);
        break;
      }
    if (!made)
      made = std::make_unique<btv::CpuRayCaster>(*volume);
    return *m_casters
                .insert_or_assign(
                    volume.get(),
                    std::make_pair(std::weak_ptr<const btv::BTVolume>(volume), std::move(made)))
                .first->second.second;
  }

public:
  PickResult pick(const std::shared_ptr<const btv::BTVolume> &volume, const btv::ViewState &view,
                  int width, int height, QPoint pixel) {
    PickResult r;
    if (!volume) {
      r.error = tr("No volume is shown.");
      return r;
    }
    const std::vector<btv::IsoSurface> surfaces = view.settings.renderSurfaces();
    std::vector<float> values;
    std::vector<int> slotOf; // the view's surface slot of each value
    for (int k = 0; k < static_cast<int>(surfaces.size()); ++k)
      if (!volume->coverage ||
          volume->coverage->covers(surfaces[static_cast<std::size_t>(k)].value)) {
        values.push_back(surfaces[static_cast<std::size_t>(k)].value);
        slotOf.push_back(k);
      }
    if (values.empty())
      return r;
    const btv::CpuRayCaster &caster = casterFor(volume);
    const btv::ViewMatrices vm = btv::viewMatrices(view.camera, *volume, width, height);
    const btv::PixelRay ray = btv::pixelRay(vm, pixel.x(), pixel.y(), width, height);
    // A surface the clipping cuts away is not picked.
    auto hits = caster.firstHits(
        ray, values, view.settings.clipping.latticeHalfSpaces(btv::latticeToPatient(*volume)));
    // A cut face is picked where it is drawn (Clipping::caps): on the plane.
    btv::RenderOptions capped;
    capped.clipping = view.settings.clipping;
    if (btv::Capper::wanted(volume->source.get(), capped))
      btv::putCutFace(btv::Capper(*volume, capped.clipping), ray, values, hits);
    int best = -1;
    bool bestOpaque = false;
    for (int i = 0; i < static_cast<int>(hits.size()); ++i) {
      const auto &h = hits[static_cast<std::size_t>(i)];
      if (!h)
        continue;
      const bool opaque =
          surfaces[static_cast<std::size_t>(slotOf[static_cast<std::size_t>(i)])].opacity >= 0.999f;
      const bool nearer = best < 0 || h->distance < hits[static_cast<std::size_t>(best)]->distance;
      if (best < 0 || (opaque && !bestOpaque) || (opaque == bestOpaque && nearer)) {
        best = i;
        bestOpaque = opaque;
      }
    }
    if (best < 0)
      return r;
    r.hit = true;
    r.lattice = ray.at(hits[static_cast<std::size_t>(best)]->distance);
    const glm::dvec4 p =
        vm.latticeToPatient * glm::dvec4(r.lattice.x(), r.lattice.y(), r.lattice.z(), 1.0);
    r.patient = {p.x, p.y, p.z};
    r.surface = slotOf[static_cast<std::size_t>(best)];
    r.value = values[static_cast<std::size_t>(best)];
    return r;
  }

private:
  /// The CPU backend's frame of `q`: from the volume in memory, nothing uploaded.
  btv::Status renderCpu(const FrameRequest &q, FrameResult &out, bool readback,
                        const Refinement *refine) {
    if (!q.volume)
      return btv::makeError("render: no volume");
    btv::CpuRayCaster &caster = casterFor(q.volume);
    if (!readback) {
      auto frame = SceneRender::renderCpuToTexture(caster, q.view.camera, q.view.settings, q.width,
                                                   q.height, q.background, &out.survivors, refine);
      if (!frame)
        return frame.error();
      out.frame = frame.value();
      return btv::Ok{};
    }
    return readBack(caster, q, out);
  }

  /// A screenshot's frame, by either backend (btv::FrameRenderer): in tiles of q.maxTile, with
  /// its progress and cancel.
  btv::Status readBack(btv::FrameRenderer &renderer, const FrameRequest &q, FrameResult &out) {
    btv::ProgressSink sink;
    sink.cancel = q.cancel.get();
    if (q.progress)
      sink.onProgress = [p = q.progress](double f) { *p = f; };
    auto image =
        SceneRender::renderTiled(renderer, q.view.camera, q.view.settings, q.width, q.height,
                                 q.background, q.maxTile, &out.survivors, sink, q.client);
    if (!image)
      return image.error();
    out.image = std::move(image).value();
    return btv::Ok{};
  }

  btv::Status renderBt(const FrameRequest &q, FrameResult &out, bool readback,
                       const Refinement *refine) {
    // A stream's bricks go to the GPU as they convert: its frames stay there.
    if (cpuBackend.load() && streamFor(q) == nullptr)
      return renderCpu(q, out, readback, refine);
    // An on-demand volume uploads the active set of the isovalues shown (renderNext previews
    // the others).
    btv::UploadOptions upload = q.upload;
    if (q.volume && q.volume->coverage)
      for (const btv::IsoSurface &s : q.view.settings.renderSurfaces())
        if (q.volume->coverage->covers(s.value))
          upload.activeFor.push_back(s.value);
    const Streamed *streamed = streamFor(q);
    // A volume the GPU refused (planned for the CPU ray caster, then View > Renderer > GPU) is
    // drawn by the CPU ray caster, the same image, rather than not at all.
    if (auto refused = m_gpuRefused.find(q.volume.get());
        streamed == nullptr && refused != m_gpuRefused.end() && !refused->second.expired())
      return renderCpu(q, out, readback, refine);
    btv::Result<btv::Renderer *> renderer = btv::makeError("render: no upload");
    if (streamed != nullptr)
      renderer = m_gpu.find(q.volume.get()); // the bricks arrived so far
    else
      renderer = m_gpu.acquire(q.volume, q.view.settings.lowestValue(), upload);
    if (!renderer && streamed == nullptr && q.volume) {
      m_gpuRefused.insert_or_assign(q.volume.get(), q.volume);
      out.note = QCoreApplication::translate("btview::RenderWorker",
                                             "The GPU cannot take this view's volume, so the CPU "
                                             "ray caster draws it (the same image): %1")
                     .arg(QString::fromStdString(renderer.error().message));
      return renderCpu(q, out, readback, refine);
    }
    if (!renderer)
      return renderer.error();
    if (!readback) {
      // A streamed upload's frame of the same view as its last one draws only the survivors
      // that the bricks appended since brought: the first frame of the finished volume, which
      // took the upload over, draws just the bricks no slab sent.
      Refinement local = refine != nullptr ? *refine : Refinement{};
      local.pass = q.client; // each view its own G-buffer, the volume's cull outputs shared
      local.continueFrame = renderer.value()->streaming();
      if (streamed != nullptr) {
        local.partialVolume = true;
        local.underlay = m_streamUnderlay.texture;
      }
      auto frame =
          SceneRender::renderToTexture(*renderer.value(), q.view.camera, q.view.settings, q.width,
                                       q.height, q.background, &out.survivors, &local);
      if (!frame)
        return frame.error();
      out.frame = frame.value();
      return btv::Ok{};
    }
    return readBack(*renderer.value(), q, out);
  }

  btv::Status renderMesh(const FrameRequest &q, FrameResult &out, bool readback) {
    if (!q.scan || !q.volume)
      return btv::makeError(
          tr("marching cubes: the reference needs the original scan, not a converted .btv file")
              .toStdString());
    auto triangles = m_meshes.prepare(q.scan, q.view.settings.renderSurfaces());
    if (!triangles)
      return triangles.error();
    out.survivors = std::move(triangles).value();
    if (!readback) {
      auto frame =
          SceneRender::renderMeshToTexture(m_meshes.renderer(), *q.volume, q.view.camera,
                                           q.view.settings, q.width, q.height, q.background);
      if (!frame)
        return frame.error();
      out.frame = frame.value();
      return btv::Ok{};
    }
    auto image = SceneRender::renderMesh(m_meshes.renderer(), *q.volume, q.view.camera,
                                         q.view.settings, q.width, q.height, q.background);
    if (!image)
      return image.error();
    out.image = std::move(image).value();
    return btv::Ok{};
  }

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

RenderWorker::RenderWorker(QObject *parent)
    : QObject(parent), m_engine(std::make_unique<Engine>()),
      m_surface(std::make_unique<QOffscreenSurface>()) {
  static const int registered = qRegisterMetaType<btview::FrameResult>();
  (void)registered;
  // The surface is made here, on the GUI thread, as Qt requires; the context is made current
  // with it on the render thread.
  if (QOpenGLContext *share = QOpenGLContext::globalShareContext())
    m_surface->setFormat(share->format());
  m_surface->create();
  m_thread.setObjectName(QStringLiteral("btview render"));
  m_context = new threads::Mailbox;
  m_context->moveToThread(&m_thread);
  connect(&m_thread, &QThread::finished, m_context, &QObject::deleteLater);
  m_thread.start();
  m_context->post([this, surface = m_surface.get()] {
    const QString error = m_engine->start(surface);
    if (error.isEmpty())
      m_weightCapacity = btv::weightCapacityBytes();
    {
      const std::lock_guard lock(m_mutex);
      m_glDescription = m_engine->description();
    }
    if (m_backend.load() == Backend::Auto)
      m_engine->cpuBackend.store(btv::isSoftwareRenderer(m_engine->description().toStdString()));
    m_contextMade.store(true);
    if (!error.isEmpty())
      m_inbox.post([this, error] { emit failed(error); });
  });
}

RenderWorker::~RenderWorker() {
  // GL objects must go on the thread whose context they belong to.
  m_context->call([this] { m_engine->stop(); });
  m_thread.quit();
  m_thread.wait();
}

int RenderWorker::addClient() {
  const int client = m_nextClient++;
  m_clients.insert(client);
  return client;
}

void RenderWorker::removeClient(int client) {
  m_clients.remove(client); // frames still on their way to it are discarded (deliver)
  release(client);
}

void RenderWorker::noteGpuState() {
  m_clientBytes = m_engine->clientBytes();
  m_totalBytes = m_engine->gpuBytes();
  m_uploads = m_engine->uploads();
  m_cullPasses = m_engine->cullPasses();
}

void RenderWorker::submit(FrameRequest request) {
  const std::lock_guard lock(m_mutex);
  const int client = request.client;
  if (m_pending.find(client) == m_pending.end())
    m_turns.push_back(client);
  m_pending.insert_or_assign(client, std::move(request));
  schedule();
}

void RenderWorker::schedule() {
  if (m_scheduled || m_turns.empty())
    return;
  m_scheduled = true;
  m_context->post([this] { renderNext(); });
}

void RenderWorker::renderNext() {
  std::optional<FrameRequest> request;
  std::vector<StreamEvent> events; // asked for before the frame taken: handled first
  {
    const std::lock_guard lock(m_mutex);
    m_scheduled = false;
    events.swap(m_streamEvents);
    if (!m_turns.empty()) {
      const int client = m_turns.front();
      m_turns.erase(m_turns.begin());
      auto it = m_pending.find(client);
      request = std::move(it->second);
      m_pending.erase(it);
      ++m_inFlight[client]; // until its last result has reached the GUI thread
    }
  }
  handleStreamEvents(std::move(events));
  if (!request)
    return;
  if (m_engine->streamed(*request)) {
    // Bricks still arrive: those on the GPU are drawn exactly over the preview, continuing the
    // view's last frame; each arrival renders again (streamAdvanced). A slow first frame of
    // them shows itself about every second, like any exact frame; it stops when the view asks
    // for another camera, size or surface, not when it asks again for the same (for the bricks
    // arrived since, or the finished volume: the next frame continues this one).
    m_engine->prepareStreamUnderlay(*request);
    const double arrived = m_engine->streamedFraction(*request);
    Refinement refine;
    refine.everyMs = m_refineEveryMs.load();
    refine.firstChunk = m_refineFirstChunk.load();
    refine.onPartial = [&](GpuFrame partial) {
      if (newerQueuedElsewhere(*request)) {
        m_engine->discard(partial);
        return false;
      }
      deliverPartial(*request, partial, std::min(partial.refined, arrived), 0.0);
      return true;
    };
    FrameResult result = m_engine->render(*request, false, &refine);
    if (result.ok && result.refined < 1.0) {
      stoppedUnseen(request->client);
      return;
    }
    result.refined = std::min(result.refined, arrived);
    if (result.refined >= 1.0)
      result.refined = 0.999; // complete only once the conversion is done
    result.exactFollows = result.ok;
    {
      const std::lock_guard lock(m_mutex);
      noteGpuState();
      schedule();
    }
    deliver(std::move(result), true);
    return;
  }
  // An on-demand volume draws only the isovalues it was converted for. While the window
  // converts the bricks of another one, the preview stands in, marked as such.
  bool awaitingBricks = false;
  if (!request->proxy && !request->view.settings.marchingCubes && request->volume &&
      request->volume->coverage && request->scan)
    for (const btv::IsoSurface &s : request->view.settings.renderSurfaces())
      awaitingBricks = awaitingBricks || !request->volume->coverage->covers(s.value);
  if (awaitingBricks) {
    request->proxy = true;
    request->previewFirst = false;
  }
  const bool exact = !request->proxy && !request->view.settings.marchingCubes;
  if (exact && request->scan &&
      (request->previewFirst || m_engine->slow(*request, m_refineEveryMs.load()))) {
    // The preview now (a flying-edges mesh draws in a fraction of the exact frame's time), then
    // the exact frame refining over it, unless the view has asked for something newer
    // meanwhile.
    FrameRequest preview = *request;
    preview.proxy = true;
    FrameResult first = m_engine->render(preview, false);
    first.exactFollows = first.ok;
    const bool superseded = newerQueued(request->client);
    if (!superseded && first.ok)
      m_engine->keepUnderlay(first.frame);
    deliver(std::move(first), superseded);
    if (superseded) {
      const std::lock_guard lock(m_mutex);
      schedule();
      return;
    }
  }
  // A slow exact frame shows itself about every second while it is drawn, and stops for a
  // newer request of its view.
  Refinement refine;
  refine.underlay = m_engine->underlay();
  refine.everyMs = m_refineEveryMs.load();
  refine.firstChunk = m_refineFirstChunk.load();
  QElapsedTimer clock;
  clock.start();
  refine.onPartial = [&](GpuFrame partial) {
    if (newerQueued(request->client)) {
      m_engine->discard(partial);
      return false;
    }
    deliverPartial(*request, partial, partial.refined,
                   static_cast<double>(clock.nsecsElapsed()) / 1e6);
    return true;
  };
  const bool refining = exact && !m_engine->quick(*request, refine.everyMs);
  FrameResult result = m_engine->render(*request, false, refining ? &refine : nullptr);
  m_engine->dropUnderlay();
  if (result.ok && result.refined < 1.0) {
    stoppedUnseen(request->client);
    return;
  }
  result.exactFollows = awaitingBricks && result.ok;
  result.awaitingBricks = awaitingBricks;
  {
    const std::lock_guard lock(m_mutex);
    noteGpuState();
    schedule(); // the next view's turn, after whatever else was posted meanwhile
  }
  deliver(std::move(result), true);
}

void RenderWorker::setBackend(Backend backend) {
  m_backend.store(backend);
  m_engine->cpuBackend.store(backend == Backend::Cpu ||
                             (backend == Backend::Auto && softwareRendering()));
}

QString RenderWorker::backendName(Backend backend) {
  switch (backend) {
  case Backend::Gl:
    return QStringLiteral("gl");
  case Backend::Cpu:
    return QStringLiteral("cpu");
  case Backend::Auto:
    break;
  }
  return QStringLiteral("auto");
}

std::optional<RenderWorker::Backend> RenderWorker::parseBackend(const QString &name) {
  for (Backend b : {Backend::Gl, Backend::Cpu, Backend::Auto})
    if (name == backendName(b))
      return b;
  return std::nullopt;
}

void RenderWorker::waitForContext() {
  if (!m_contextMade.load())
    m_context->call([] {}); // runs after the start, posted first
}

bool RenderWorker::cpuBackend() const {
  return m_engine->cpuBackend.load();
}

void RenderWorker::setMinimumExactMs(double milliseconds) {
  m_engine->minExactMs.store(std::max(0.0, milliseconds));
}

void RenderWorker::deliverPartial(const FrameRequest &q, const GpuFrame &partial, double refined,
                                  double milliseconds) {
  FrameResult shown = resultFor(q);
  shown.ok = true;
  shown.frame = partial;
  shown.refined = refined;
  shown.exactFollows = true;
  shown.milliseconds = milliseconds;
  deliver(std::move(shown), false);
}

void RenderWorker::stoppedUnseen(int client) {
  // Stopped for a newer frame of the view: nothing more of this one is shown.
  const std::lock_guard lock(m_mutex);
  lastResultIn(client);
  schedule();
}

bool RenderWorker::newerQueued(int client) {
  const std::lock_guard lock(m_mutex);
  noteGpuState();
  return m_pending.find(client) != m_pending.end();
}

bool RenderWorker::newerQueuedElsewhere(const FrameRequest &q) {
  const std::lock_guard lock(m_mutex);
  noteGpuState();
  const auto it = m_pending.find(q.client);
  if (it == m_pending.end())
    return false;
  const FrameRequest &next = it->second;
  // The volume alone may differ: the finished volume continues its placeholder's content
  // (the same identity) and its first frame continues this one.
  const auto frame = [](const FrameRequest &r) {
    return SceneRender::frame(r.view.camera, r.view.settings, r.width, r.height, r.background);
  };
  return !(next.identity == q.identity) || !(frame(next) == frame(q)) || next.proxy != q.proxy ||
         !(next.upload == q.upload);
}

void RenderWorker::lastResultIn(int client) {
  if (auto it = m_inFlight.find(client); it != m_inFlight.end() && --it->second <= 0)
    m_inFlight.erase(it);
}

void RenderWorker::deliver(FrameResult result, bool last) {
  m_inbox.post([this, last, result = std::move(result)] {
    if (last) {
      // The view is busy until its frame is here, not merely rendered.
      const std::lock_guard lock(m_mutex);
      lastResultIn(result.client);
    }
    if (!m_clients.contains(result.client)) {
      discard(result.frame); // its view is gone
      return;
    }
    emit frameReady(result);
  });
}

btv::Result<QImage> RenderWorker::renderAndWait(FrameRequest request,
                                                const std::function<bool(double)> &poll) {
  auto progress = std::make_shared<std::atomic<double>>(0.0);
  auto cancel = std::make_shared<btv::CancelToken>();
  request.progress = progress;
  request.cancel = cancel;
  auto promise = std::make_shared<std::promise<FrameResult>>();
  std::future<FrameResult> future = promise->get_future();
  m_context->post([this, promise, request = std::move(request)] {
    FrameResult result = m_engine->render(request, true);
    {
      const std::lock_guard lock(m_mutex);
      noteGpuState();
    }
    promise->set_value(std::move(result));
  });
  while (future.wait_for(std::chrono::milliseconds(10)) != std::future_status::ready) {
    if (!poll)
      QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents, 10);
    else if (!cancel->cancelled() && !poll(progress->load()))
      cancel->cancel();
  }
  FrameResult result = future.get();
  if (!result.ok)
    return btv::makeError(result.error.toStdString());
  return std::move(result.image);
}

void RenderWorker::release(int client) {
  {
    // A frame it queued before it was hidden would show its volume again.
    const std::lock_guard lock(m_mutex);
    m_pending.erase(client);
    std::erase(m_turns, client);
  }
  m_context->post([this, client] {
    m_engine->release(client);
    const std::lock_guard lock(m_mutex);
    noteGpuState();
  });
}

void RenderWorker::attachStream(std::shared_ptr<const btv::BTVolume> placeholder,
                                std::shared_ptr<btv::BrickStream> stream) {
  if (!placeholder || !stream)
    return;
  m_streamPlaceholders[stream.get()] = placeholder;
  queueStreamEvent(StreamEvent{std::move(stream), std::move(placeholder), {}, false});
}

void RenderWorker::endStream(const std::shared_ptr<btv::BrickStream> &stream,
                             std::shared_ptr<const btv::BTVolume> finished) {
  if (!stream)
    return;
  // The views may let the placeholder go before the render thread hands its upload over.
  std::shared_ptr<const btv::BTVolume> placeholder;
  if (auto it = m_streamPlaceholders.find(stream.get()); it != m_streamPlaceholders.end()) {
    placeholder = std::move(it->second);
    m_streamPlaceholders.erase(it);
  }
  queueStreamEvent(StreamEvent{stream, std::move(placeholder), std::move(finished), true});
}

void RenderWorker::queueStreamEvent(StreamEvent event) {
  // Queued with the frames, not behind them: a frame asked for after this call is drawn after
  // it (a stream attached, a finished volume holding the upload), whichever turn of the render
  // thread takes it, and an end never overtakes its stream's start.
  {
    const std::lock_guard lock(m_mutex);
    m_streamEvents.push_back(std::move(event));
  }
  m_context->post([this] {
    std::vector<StreamEvent> due;
    {
      const std::lock_guard lock(m_mutex);
      due.swap(m_streamEvents);
    }
    handleStreamEvents(std::move(due));
  });
}

void RenderWorker::handleStreamEvents(std::vector<StreamEvent> due) {
  if (due.empty())
    return;
  for (const StreamEvent &e : due) {
    if (e.end) {
      m_engine->endStream(e.stream, e.finished);
      continue;
    }
    m_engine->attachStream(e.placeholder, e.stream);
    // Each batch a slab queues brings the render thread here; what was queued before now.
    e.stream->setNotify([this] { m_context->post([this] { drainStreams(); }); });
    drainStreams();
  }
  due.clear(); // the placeholders go on the render thread, after the handover
  const std::lock_guard lock(m_mutex);
  noteGpuState();
}

void RenderWorker::drainStreams() {
  const std::vector<const btv::BTVolume *> advanced = m_engine->drainStreams();
  {
    const std::lock_guard lock(m_mutex);
    noteGpuState();
  }
  for (const btv::BTVolume *v : advanced)
    m_inbox.post([this, v] { emit streamAdvanced(v); });
}

void RenderWorker::pick(std::shared_ptr<const btv::BTVolume> volume, const btv::ViewState &view,
                        int width, int height, QPoint pixel,
                        std::function<void(const PickResult &)> done) {
  m_context->post([this, volume = std::move(volume), view, width, height, pixel,
                   done = std::move(done)]() mutable {
    PickResult r = m_engine->pick(volume, view, width, height, pixel);
    volume.reset(); // not kept on this thread past its answer
    m_inbox.post([r = std::move(r), done = std::move(done)] { done(r); });
  });
}

void RenderWorker::discard(const GpuFrame &frame) {
  if (frame.texture == 0 && frame.fence == nullptr)
    return;
  m_context->post([this, frame] { m_engine->discard(frame); });
}

QString RenderWorker::glDescription() const {
  const std::lock_guard lock(m_mutex);
  return m_glDescription;
}

bool RenderWorker::softwareRendering() const {
  return btv::isSoftwareRenderer(glDescription().toStdString());
}

bool RenderWorker::busy(int client) const {
  const std::lock_guard lock(m_mutex);
  return m_inFlight.find(client) != m_inFlight.end() || m_pending.find(client) != m_pending.end();
}

std::uint64_t RenderWorker::gpuBytes() const {
  const std::lock_guard lock(m_mutex);
  return m_totalBytes;
}

std::uint64_t RenderWorker::gpuBytes(int client) const {
  const std::lock_guard lock(m_mutex);
  const auto it = m_clientBytes.find(client);
  return it == m_clientBytes.end() ? 0 : it->second;
}

} // namespace btview
