#include "RenderEngine.h"

#include "Threads.h"

#include "core/Convolve.h"
#include "render/Caps.h"
#include "render/MeshRenderer.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <algorithm>
#include <array>
#include <chrono>

namespace btview {

QString RenderWorker::Engine::start(QOffscreenSurface *surface) {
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

void RenderWorker::Engine::stop() {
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

void RenderWorker::Engine::release(int client) {
  m_shows.erase(client);
  m_meshUsers.erase(client);
  prune();
}

void RenderWorker::Engine::discard(const GpuFrame &frame) {
  if (m_ctx)
    btv::releaseFrameTexture(frame.texture, frame.fence);
}

std::map<int, std::uint64_t> RenderWorker::Engine::clientBytes() const {
  std::map<int, std::uint64_t> out;
  for (const auto &[client, volume] : m_shows)
    out[client] += m_gpu.gpuBytes(volume.lock().get());
  for (int client : m_meshUsers)
    out[client] += m_meshes.gpuBytes();
  return out;
}

FrameResult RenderWorker::Engine::render(const FrameRequest &q, bool readback,
                                         const Refinement *refine) {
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

bool RenderWorker::Engine::slow(const FrameRequest &q, double everyMs) const {
  const std::optional<double> ms = expectedMs(q);
  return ms && *ms >= everyMs;
}

bool RenderWorker::Engine::quick(const FrameRequest &q, double everyMs) const {
  const std::optional<double> ms = expectedMs(q);
  return ms && *ms < everyMs / 4;
}

void RenderWorker::Engine::keepUnderlay(const GpuFrame &frame) {
  dropUnderlay();
  if (m_ctx && frame.texture != 0)
    m_underlay = btv::copyFrameTexture(frame.texture, frame.width, frame.height);
}

void RenderWorker::Engine::dropUnderlay() {
  if (m_ctx && m_underlay != 0)
    btv::releaseFrameTexture(m_underlay, nullptr);
  m_underlay = 0;
}

void RenderWorker::Engine::attachStream(const std::shared_ptr<const btv::BTVolume> &volume,
                                        const std::shared_ptr<btv::BrickStream> &stream) {
  m_streams.push_back(Streamed{volume, stream, {}});
}

std::vector<const btv::BTVolume *> RenderWorker::Engine::drainStreams() {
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

void RenderWorker::Engine::endStream(const std::shared_ptr<btv::BrickStream> &stream,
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

double RenderWorker::Engine::streamedFraction(const FrameRequest &q) const {
  const Streamed *s = streamFor(q);
  const btv::Renderer *r = s != nullptr ? m_gpu.find(q.volume.get()) : nullptr;
  if (r == nullptr || !s->stream->planned())
    return 0.0;
  const auto planned = static_cast<double>(s->stream->plannedCount());
  return planned > 0 ? std::min(1.0, static_cast<double>(r->uploadStats().presentBricks) / planned)
                     : 1.0;
}

void RenderWorker::Engine::prepareStreamUnderlay(const FrameRequest &q) {
  StreamUnderlay key{
      q.client, SceneRender::frame(q.view.camera, q.view.settings, q.width, q.height, q.background),
      0};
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

const RenderWorker::Engine::Streamed *RenderWorker::Engine::streamFor(const FrameRequest &q) const {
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

void RenderWorker::Engine::dropStreamUnderlay() {
  if (m_ctx && m_streamUnderlay.texture != 0)
    btv::releaseFrameTexture(m_streamUnderlay.texture, nullptr);
  m_streamUnderlay = StreamUnderlay{};
}

std::optional<double> RenderWorker::Engine::expectedMs(const FrameRequest &q) const {
  const auto it = m_exactMsPerPixel.find(q.volume.get());
  if (it == m_exactMsPerPixel.end())
    return std::nullopt;
  return it->second * static_cast<double>(q.width) * static_cast<double>(q.height);
}

void RenderWorker::Engine::prune() {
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

btv::CpuRayCaster &
RenderWorker::Engine::casterFor(const std::shared_ptr<const btv::BTVolume> &volume) {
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

PickResult RenderWorker::Engine::pick(const std::shared_ptr<const btv::BTVolume> &volume,
                                      const btv::ViewState &view, int width, int height,
                                      QPoint pixel) {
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

btv::Status RenderWorker::Engine::renderCpu(const FrameRequest &q, FrameResult &out, bool readback,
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

btv::Status RenderWorker::Engine::readBack(btv::FrameRenderer &renderer, const FrameRequest &q,
                                           FrameResult &out) {
  btv::ProgressSink sink;
  sink.cancel = q.cancel.get();
  if (q.progress)
    sink.onProgress = [p = q.progress](double f) { *p = f; };
  auto image = SceneRender::renderTiled(renderer, q.view.camera, q.view.settings, q.width, q.height,
                                        q.background, q.maxTile, &out.survivors, sink, q.client);
  if (!image)
    return image.error();
  out.image = std::move(image).value();
  return btv::Ok{};
}

btv::Status RenderWorker::Engine::renderBt(const FrameRequest &q, FrameResult &out, bool readback,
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

btv::Status RenderWorker::Engine::renderMesh(const FrameRequest &q, FrameResult &out,
                                             bool readback) {
  if (!q.scan || !q.volume)
    return btv::makeError(
        tr("marching cubes: the reference needs the original scan, not a converted .btv file")
            .toStdString());
  auto triangles = m_meshes.prepare(q.scan, q.view.settings.renderSurfaces());
  if (!triangles)
    return triangles.error();
  out.survivors = std::move(triangles).value();
  if (!readback) {
    auto frame = SceneRender::renderMeshToTexture(m_meshes.renderer(), *q.volume, q.view.camera,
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

} // namespace btview
