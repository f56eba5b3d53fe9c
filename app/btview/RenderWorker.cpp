#include "RenderWorker.h"

#include "MarchingCubes.h"
#include "SceneRender.h"
#include "Threads.h"

#include "core/Convolve.h"
#include "render/HeadlessContext.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <array>
#include <chrono>
#include <future>

namespace btview {

/// The render thread's state: its context, renderers and what they hold.
class RenderWorker::Engine {
public:
  /// Creates the context (on the render thread, where it becomes current).
  QString start() {
    auto ctx = btv::HeadlessContext::create();
    if (!ctx)
      return m_error = QString::fromStdString(ctx.error().message);
    m_ctx = std::move(ctx).value();
    m_description = QString::fromStdString(m_ctx->description());
    return {};
  }

  [[nodiscard]] const QString &description() const { return m_description; }

  void release() {
    m_renderer.reset();
    m_meshRenderer.reset();
    m_uploadedGeneration = 0;
    m_meshSlots = 0;
  }

  [[nodiscard]] std::uint64_t gpuBytes() const {
    return (m_renderer ? m_renderer->gpuBytes() : 0) +
           (m_meshRenderer ? m_meshRenderer->gpuBytes() : 0);
  }

  void stop() {
    release();
    m_ctx.reset();
  }

  FrameResult render(const FrameRequest &q) {
    FrameResult out;
    out.identity = q.identity;
    out.camera = q.camera;
    out.config = q.config;
    out.proxy = q.proxy;
    out.serial = q.serial;
    out.scale = q.scale;
    QElapsedTimer clock;
    clock.start();
    btv::Result<QImage> img = q.config.marchingCubes || q.proxy ? renderMesh(q, out.survivors)
                                                                : renderBt(q, out.survivors);
    out.milliseconds = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    if (img)
      out.image = std::move(img).value();
    else
      out.error = QString::fromStdString(img.error().message);
    out.gpuBytes = gpuBytes();
    return out;
  }

private:
  btv::Status prepare(const FrameRequest &q) {
    if (!m_ctx)
      return btv::makeError(m_error.isEmpty() ? std::string("render: no OpenGL context")
                                              : m_error.toStdString());
    if (!q.volume)
      return btv::makeError(
          QCoreApplication::translate("btview::RenderWorker", "render: no volume").toStdString());
    if (!m_renderer) {
      auto r = btv::Renderer::create();
      if (!r)
        return r.error();
      m_renderer = std::move(r).value();
      m_uploadedGeneration = 0;
    }
    // Upload a new volume, or upload again without pruning when an isovalue moved into the
    // near-background band.
    const float lowest = q.config.lowestValue();
    if (m_uploadedGeneration != q.volumeGeneration ||
        (std::isfinite(lowest) && !m_renderer->canDraw(lowest))) {
      m_uploadedGeneration = 0;
      if (auto s = btv::uploadFor(*m_renderer, *q.volume, lowest); !s)
        return s.error();
      m_uploadedGeneration = q.volumeGeneration;
      btv::returnFreedMemory(); // the previous upload's staging and (on llvmpipe) its buffers
    }
    return btv::Ok{};
  }

  btv::Result<QImage> renderBt(const FrameRequest &q, std::vector<std::size_t> &survivors) {
    if (auto s = prepare(q); !s)
      return s.error();
    btv::ProgressSink sink;
    sink.cancel = q.cancel.get();
    if (q.progress)
      sink.onProgress = [p = q.progress](double f) { *p = f; };
    return SceneRender::renderTiled(*m_renderer, q.camera, q.config, q.width, q.height,
                                    q.background, q.maxTile, &survivors, sink);
  }

  btv::Result<QImage> renderMesh(const FrameRequest &q, std::vector<std::size_t> &survivors) {
    if (!m_ctx)
      return btv::makeError(m_error.toStdString());
    if (!q.scan || !q.volume)
      return btv::makeError(
          QCoreApplication::translate(
              "btview::RenderWorker",
              "marching cubes: the reference needs the original scan, not a converted .btv file")
              .toStdString());
    if (!m_meshRenderer) {
      auto r = btv::MeshRenderer::create();
      if (!r)
        return r.error();
      m_meshRenderer = std::move(r).value();
      m_meshSlots = 0;
    }
    const std::vector<btv::IsoSurface> surfaces = q.config.renderSurfaces();
    if (m_meshScanGeneration != q.scanGeneration)
      m_meshSlots = 0;
    m_meshScanGeneration = q.scanGeneration;
    survivors.clear();
    for (std::size_t k = 0; k < surfaces.size(); ++k) {
      // Only a surface whose isovalue changed is extracted again.
      if (static_cast<int>(k) >= m_meshSlots || m_meshIso[k] != surfaces[k].value) {
        const btv::MeshRenderer::Mesh mesh = MarchingCubes::extract(*q.scan, surfaces[k].value);
        m_meshRenderer->setMesh(static_cast<int>(k), mesh);
        m_meshIso[k] = surfaces[k].value;
        m_meshTriangles[k] = mesh.triangles();
      }
      survivors.push_back(m_meshTriangles[k]);
    }
    m_meshSlots = std::max(m_meshSlots, static_cast<int>(surfaces.size()));
    return SceneRender::renderMesh(*m_meshRenderer, *q.volume, q.camera, q.config, q.width,
                                   q.height, q.background);
  }

  std::unique_ptr<btv::HeadlessContext> m_ctx;
  QString m_description, m_error;
  std::unique_ptr<btv::Renderer> m_renderer;
  std::uint64_t m_uploadedGeneration = 0;
  std::unique_ptr<btv::MeshRenderer> m_meshRenderer;
  std::uint64_t m_meshScanGeneration = 0;
  std::array<float, btv::kMaxSurfaces> m_meshIso{};
  std::array<std::size_t, btv::kMaxSurfaces> m_meshTriangles{};
  int m_meshSlots = 0; ///< slots holding meshes of m_meshIso
};

RenderWorker::RenderWorker(QObject *parent)
    : QObject(parent), m_engine(std::make_unique<Engine>()) {
  static const int registered = qRegisterMetaType<btview::FrameResult>();
  (void)registered;
  m_thread.setObjectName(QStringLiteral("btview render"));
  m_context = new threads::Mailbox;
  m_context->moveToThread(&m_thread);
  connect(&m_thread, &QThread::finished, m_context, &QObject::deleteLater);
  m_thread.start();
  m_context->post([this] {
    const QString error = m_engine->start();
    if (error.isEmpty())
      m_weightCapacity = btv::weightCapacityBytes();
    {
      const std::lock_guard lock(m_mutex);
      m_glDescription = m_engine->description();
    }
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

void RenderWorker::submit(FrameRequest request) {
  const std::lock_guard lock(m_mutex);
  m_pending = std::move(request);
  if (m_scheduled)
    return;
  m_scheduled = true;
  m_context->post([this] { renderPending(); });
}

void RenderWorker::renderPending() {
  std::optional<FrameRequest> request;
  {
    const std::lock_guard lock(m_mutex);
    request.swap(m_pending);
    m_scheduled = false;
    m_rendering = request.has_value();
  }
  if (!request)
    return;
  FrameResult result = m_engine->render(*request);
  m_gpuBytes = result.gpuBytes;
  {
    const std::lock_guard lock(m_mutex);
    m_rendering = false;
  }
  m_inbox.post([this, result = std::move(result)] { emit frameReady(result); });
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
    FrameResult result = m_engine->render(request);
    m_gpuBytes = result.gpuBytes;
    promise->set_value(std::move(result));
  });
  while (future.wait_for(std::chrono::milliseconds(10)) != std::future_status::ready) {
    if (!poll)
      QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents, 10);
    else if (!cancel->cancelled() && !poll(progress->load()))
      cancel->cancel();
  }
  FrameResult result = future.get();
  if (result.image.isNull())
    return btv::makeError(result.error.toStdString());
  return std::move(result.image);
}

void RenderWorker::release() {
  m_context->post([this] {
    m_engine->release();
    m_gpuBytes = 0;
  });
}

QString RenderWorker::glDescription() const {
  const std::lock_guard lock(m_mutex);
  return m_glDescription;
}

bool RenderWorker::busy() const {
  const std::lock_guard lock(m_mutex);
  return m_scheduled || m_rendering;
}

} // namespace btview
