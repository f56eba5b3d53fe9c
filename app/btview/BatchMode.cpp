#include "BatchMode.h"

#include "MarchingCubes.h"
#include "OrientationMarker.h"
#include "SampleScan.h"
#include "ScanStats.h"
#include "SceneRender.h"
#include "SurfacePresets.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/BtvFile.h"
#include "io/LoadScan.h"
#include "render/HeadlessContext.h"

#include <QFileInfo>
#include <QImage>
#include <QPainter>

#include <cmath>
#include <cstdio>

namespace btview {

namespace {
int fail(const QString &message, int code = 1) {
  std::fprintf(stderr, "btview: %s\n", message.toLocal8Bit().constData());
  return code;
}

btv::ProgressSink terminal(const char *what) {
  return btv::ProgressSink{[what, last = -1](double f) mutable {
                             const int pct = static_cast<int>(f * 100.0);
                             if (pct / 25 != last / 25)
                               std::fprintf(stderr, "btview: %s %d%%\n", what, pct);
                             last = pct;
                           },
                           nullptr};
}

QRect tileRect(int index, int layout, QSize size) {
  if (layout == 1)
    return QRect(QPoint(0, 0), size);
  if (layout == 2) {
    const int w = size.width() / 2;
    return QRect(index * w, 0, index == 0 ? w : size.width() - w, size.height());
  }
  const int w = size.width() / 2, h = size.height() / 2;
  const int col = index % 2, row = index / 2;
  return QRect(col * w, row * h, col == 0 ? w : size.width() - w, row == 0 ? h : size.height() - h);
}
} // namespace

int BatchMode::run(const CommandLine &cl) {
  QString path = cl.path;
  QString scanName = path;
  if (path.isEmpty() || SampleScan::isAlias(path)) {
    QString why;
    path = SampleScan::path(&why);
    if (path.isEmpty())
      return fail(why);
    scanName = SampleScan::displayName();
  } else {
    scanName = QFileInfo(path).fileName();
  }

  // One filter per view; views without their own take --filter.
  std::vector<FilterChoice> choices = cl.filters;
  const FilterChoice base = cl.filter.value_or(FilterChoice{});
  while (static_cast<int>(choices.size()) < cl.layout)
    choices.push_back(choices.empty() ? base : choices.back());
  choices.resize(static_cast<std::size_t>(cl.layout));

  std::vector<std::shared_ptr<const btv::BTVolume>> volumes;
  std::optional<ScanStats> stats;
  std::optional<btv::ScalarVolume> scanData; // kept for the marching-cubes reference
  const std::string input = path.toStdString();
  if (path.endsWith(QLatin1String(".btv"), Qt::CaseInsensitive)) {
    auto v = btv::readBtv(input);
    if (!v)
      return fail(QString::fromStdString(v.error().message));
    auto shared = std::make_shared<const btv::BTVolume>(std::move(v).value());
    for (FilterChoice &c : choices) {
      c.partition = shared->partitionKind();
      c.continuity = shared->continuity();
      volumes.push_back(shared);
    }
  } else {
    btv::LoadOptions lo;
    lo.series = cl.series.toStdString();
    auto scan = btv::loadScan(input, lo, terminal("reading"));
    if (!scan)
      return fail(QString::fromStdString(scan.error().message));
    for (const std::string &w : scan->warnings)
      std::fprintf(stderr, "btview: warning: %s\n", w.c_str());
    stats = ScanStats::compute(scan.value());
    if (!cl.marchingCubesViews.empty())
      scanData = scan.value();
    for (const FilterChoice &c : choices) {
      const auto same = std::find(choices.begin(), choices.end(), c) - choices.begin();
      if (static_cast<std::size_t>(same) < volumes.size()) {
        volumes.push_back(volumes[static_cast<std::size_t>(same)]);
        continue;
      }
      const QByteArray label = ("converting " + c.id()).toUtf8();
      btv::Pipeline::Options po; // fp16 above 128 MiB, as in the window
      po.source = input;
      auto vol = btv::Pipeline::convert(scan.value(), c.spec(), po, terminal(label.constData()));
      if (!vol)
        return fail(QString::fromStdString(vol.error().message));
      volumes.push_back(std::make_shared<const btv::BTVolume>(std::move(vol).value()));
    }
  }

  ViewConfig config;
  config.phong = cl.phong;
  config.perspective = cl.perspective;
  if (!cl.surfaces.empty())
    config.surfaces = cl.surfaces;
  else if (stats)
    config.surfaces = SurfacePresets::make(SurfacePresets::SkinOverBone, *stats);
  else
    config.surfaces = {Surface{}};

  auto ctx = btv::HeadlessContext::create();
  if (!ctx)
    return fail(QString::fromStdString(ctx.error().message));
  auto renderer = btv::Renderer::create();
  if (!renderer)
    return fail(QString::fromStdString(renderer.error().message));

  const QColor background = cl.transparent ? QColor(0, 0, 0, 0) : QColor(0, 0, 0);
  QImage out(cl.size, QImage::Format_RGBA8888);
  out.fill(background);
  QPainter painter(&out);
  painter.setCompositionMode(QPainter::CompositionMode_Source);
  const btv::BTVolume *uploaded = nullptr;
  std::unique_ptr<btv::MeshRenderer> meshRenderer;
  btv::Camera camera;
  for (int i = 0; i < cl.layout; ++i) {
    const auto &vol = volumes[static_cast<std::size_t>(i)];
    const float lowest = config.lowestValue();
    if (vol.get() != uploaded || (std::isfinite(lowest) && !renderer.value()->canDraw(lowest))) {
      if (auto s = btv::uploadFor(*renderer.value(), *vol, lowest); !s)
        return fail(QString::fromStdString(s.error().message));
      uploaded = vol.get();
    }
    camera = btv::Camera::standard(*vol, cl.view, cl.azimuth, cl.elevation);
    camera.zoom = cl.zoom;
    config.choice = choices[static_cast<std::size_t>(i)];
    config.marchingCubes = std::find(cl.marchingCubesViews.begin(), cl.marchingCubesViews.end(),
                                     i) != cl.marchingCubesViews.end();
    const QRect r = tileRect(i, cl.layout, cl.size);
    btv::Result<QImage> img = btv::makeError("batch: nothing rendered");
    if (config.marchingCubes) {
      if (!scanData)
        return fail(QStringLiteral("batch: the marching-cubes reference needs a scan, not a .btv"));
      if (!meshRenderer) {
        auto m = btv::MeshRenderer::create();
        if (!m)
          return fail(QString::fromStdString(m.error().message));
        meshRenderer = std::move(m).value();
      }
      const auto surfaces = config.renderSurfaces();
      for (std::size_t k = 0; k < surfaces.size(); ++k)
        meshRenderer->setMesh(static_cast<int>(k),
                              MarchingCubes::extract(*scanData, surfaces[k].value));
      img = SceneRender::renderMesh(*meshRenderer, *vol, camera, config, r.width(), r.height(),
                                    background);
    } else {
      img = SceneRender::renderTiled(*renderer.value(), camera, config, r.width(), r.height(),
                                     background, 2048);
    }
    if (!img)
      return fail(QString::fromStdString(img.error().message));
    painter.drawImage(r.topLeft(), img.value());
    painter.setCompositionMode(QPainter::CompositionMode_SourceOver);
    QFont font = painter.font();
    font.setPixelSize(std::max(10, r.height() / 28));
    painter.setFont(font);
    const int captionHeight = cl.layout > 1 ? QFontMetrics(font).height() + 6 : 0;
    OrientationMarker::paint(painter, r, camera, captionHeight,
                             OrientationMarker::exportScale(r.size()));
    if (cl.layout > 1) {
      painter.setPen(Qt::white);
      painter.drawText(r.adjusted(8, 6, -8, -6), Qt::AlignLeft | Qt::AlignTop,
                       config.marchingCubes ? tr("Marching cubes (VTK flying edges)")
                                            : config.choice.caption());
    }
    painter.setCompositionMode(QPainter::CompositionMode_Source);
  }
  painter.end();

  auto text = SceneRender::metadata(scanName, config, camera);
  if (cl.layout > 1) {
    QStringList ids;
    for (int i = 0; i < cl.layout; ++i)
      ids << (std::count(cl.marchingCubesViews.begin(), cl.marchingCubesViews.end(), i) > 0
                  ? QStringLiteral("marching-cubes")
                  : choices[static_cast<std::size_t>(i)].id());
    text[QStringLiteral("Layout")] = cl.layout == 2 ? QStringLiteral("1x2") : QStringLiteral("2x2");
    text[QStringLiteral("Filters")] = ids.join(QLatin1Char(','));
  }
  SceneRender::setMetadata(out, text);
  if (!out.save(cl.screenshot, "PNG"))
    return fail(QStringLiteral("screenshot: cannot write %1").arg(cl.screenshot));
  std::printf("%s\n", cl.screenshot.toLocal8Bit().constData());
  return 0;
}

} // namespace btview
