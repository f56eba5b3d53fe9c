#include "BatchMode.h"

#include "Compositor.h"
#include "FilterPlan.h"
#include "MarchingCubes.h"
#include "PacsLink.h"
#include "SampleScan.h"
#include "ScanStats.h"
#include "SceneOverlay.h"
#include "SceneRender.h"
#include "SessionFile.h"
#include "SliceRender.h"
#include "SurfacePresets.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/BtvFile.h"
#include "io/LoadScan.h"
#include "render/CpuRayCaster.h"
#include "render/HeadlessContext.h"
#include "render/MeshRenderer.h"
#include "render/Residency.h"

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPainter>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace btview {

namespace {
int fail(const QString &message, int code = 1) {
  std::fprintf(stderr, "btview: %s\n", message.toLocal8Bit().constData());
  return code;
}

btv::ProgressSink terminal(std::string what) {
  return btv::ProgressSink{[what = std::move(what), last = -1](double f) mutable {
                             const int pct = static_cast<int>(f * 100.0);
                             if (pct / 25 != last / 25)
                               std::fprintf(stderr, "btview: %s %d%%\n", what.c_str(), pct);
                             last = pct;
                           },
                           nullptr};
}

} // namespace

int BatchMode::run(const CommandLine &given) {
  CommandLine cl = given;
  if (!cl.session.isEmpty()) {
    // The session's scan and views, as the window restores them.
    QFile f(cl.session);
    if (!f.open(QIODevice::ReadOnly))
      return fail(QStringLiteral("session %1: cannot read it").arg(cl.session));
    auto s = SessionFile::fromJson(f.readAll(), cl.session);
    if (!s)
      return fail(QString::fromStdString(s.error().message));
    if (s->crop)
      return fail(QStringLiteral("session %1: batch mode does not restore a crop; open it in the "
                                 "window")
                      .arg(cl.session));
    cl.path = s->scanPath;
    cl.series = s->series;
    cl.orientation = s->orientation;
    cl.layout = s->layout;
    cl.filters.clear();
    cl.cameras.clear();
    for (int i = 0; i < findLayout(cl.layout)->volumeViews(); ++i) {
      cl.filters.push_back(s->views[static_cast<std::size_t>(i)].config.choice);
      cl.cameras.push_back(s->views[static_cast<std::size_t>(i)].camera);
    }
    cl.partitionGiven = true;
    cl.surfaces = s->views[0].config.surfaces;
    cl.phong = s->views[0].config.phong;
    cl.clipping = s->views[0].config.clipping;
    cl.cursor = s->cursor;
    if (s->window)
      cl.window = QStringLiteral("%1/%2")
                      .arg(s->window->width, 0, 'g', 17)
                      .arg(s->window->level, 0, 'g', 17);
    cl.slices = s->slices;
    cl.measurements = s->measurements;
  }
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

  const Layout *layout = findLayout(cl.layout);
  if (layout == nullptr)
    return fail(QStringLiteral("batch: unknown layout '%1'").arg(cl.layout), 2);
  const int views = layout->volumeViews();
  const bool withSlices = layout->hasSlices();
  // One filter per view; views without their own take --filter.
  std::vector<FilterChoice> choices = cl.filters;
  const FilterChoice base = cl.filter.value_or(FilterChoice{});
  while (static_cast<int>(choices.size()) < views)
    choices.push_back(choices.empty() ? base : choices.back());
  choices.resize(static_cast<std::size_t>(views));

  // The context first: conversions are planned for the backend that draws them, and `auto`
  // (the default) asks the context whether it is a software renderer.
  auto ctx = btv::HeadlessContext::create();
  if (!ctx)
    return fail(QString::fromStdString(ctx.error().message));
  const bool software = btv::isSoftwareRenderer(btv::currentContextDescription());
  const bool cpu = cl.backend == QLatin1String("cpu") ||
                   ((cl.backend.isEmpty() || cl.backend == QLatin1String("auto")) && software);
  btv::PlanBudget budget;
  budget.backend = cpu ? btv::RenderBackend::Cpu : btv::RenderBackend::Gl;
  budget.gpuBytes = btv::weightCapacityBytes();
  budget.memoryBytes = btv::PlanBudget::freeMemory();
  budget.gpuInMemory = !cpu && software;

  std::vector<std::shared_ptr<const btv::BTVolume>> volumes;
  std::optional<ScanStats> stats;
  std::vector<Surface> surfaces = cl.surfaces;
  std::map<std::string, std::string> scanMetadata;   // its patient and study, for --send
  std::shared_ptr<const btv::ScalarVolume> scanData; // kept for the marching-cubes reference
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
    lo.orientation = cl.orientation.toStdString();
    auto scan = btv::loadScan(input, lo, terminal("reading"));
    if (!scan)
      return fail(QString::fromStdString(scan.error().message));
    for (const std::string &w : scan->warnings)
      std::fprintf(stderr, "btview: warning: %s\n", w.c_str());
    stats = ScanStats::compute(scan.value());
    scanMetadata = scan->metadata;
    if (surfaces.empty())
      surfaces = SurfacePresets::make(SurfacePresets::SkinOverBone, *stats);
    std::vector<float> isovalues;
    for (const Surface &s : surfaces)
      if (s.visible)
        isovalues.push_back(s.value);
    // Kept for the marching-cubes reference, the slices and the cut faces (--caps).
    if (!cl.marchingCubesViews.empty() || withSlices || cl.clipping.caps)
      scanData = std::make_shared<const btv::ScalarVolume>(scan.value());
    const std::vector<FilterChoice> asked = choices;
    std::vector<FilterChoice> distinct;
    for (const FilterChoice &c : asked)
      if (std::find(distinct.begin(), distinct.end(), c) == distinct.end())
        distinct.push_back(c);
    budget.shares = static_cast<int>(distinct.size());
    for (std::size_t i = 0; i < asked.size(); ++i) {
      const FilterChoice &c = asked[i];
      const auto same =
          static_cast<std::size_t>(std::find(asked.begin(), asked.end(), c) - asked.begin());
      if (same < i) {
        volumes.push_back(volumes[same]);
        choices[i] = choices[same];
        continue;
      }
      // The progress names the filter converted, which the plan may have changed.
      auto progress = [](const FilterChoice &converted) {
        return terminal(("converting " + converted.id()).toStdString());
      };
      btv::Pipeline::Options po; // fp16 above 128 MiB, as in the window
      po.source = input;
      // As in the window (btv::Planner): whole where it fits, else on demand, only the bricks
      // the isosurfaces can meet; a partition the command line did not name gives way to a
      // coarser one that fits. The views' volumes share the memory.
      btv::PlanRequest q;
      q.asked = c.spec();
      q.adapt = !cl.partitionGiven;
      q.isovalues = isovalues;
      const btv::ConversionPlan plan = btv::Planner::plan(scan.value(), q, budget);
      const QString why = FilterPlanner::message(plan);
      if (!plan.possible())
        return fail(QStringLiteral("%1: %2").arg(path, why));
      if (!why.isEmpty())
        std::fprintf(stderr, "btview: %s\n", why.toLocal8Bit().constData());
      choices[i] = plan.chosen.spec;
      btv::Result<btv::BTVolume> vol = btv::makeError("not converted");
      if (!plan.onDemand()) {
        vol = btv::Pipeline::convert(scan.value(), choices[i].spec(), po, progress(choices[i]));
      } else {
        // Within the window's memory budget (on software GL the upload lands in it too).
        po.memoryBudgetBytes = btv::Pipeline::memoryBudget();
        if (budget.gpuInMemory)
          po.uploadBytes = plan.bricks->gpuBytes;
        vol = btv::Pipeline::convertOnDemand(scan.value(), choices[i].spec(), *plan.bricks,
                                             isovalues, po, progress(choices[i]));
      }
      if (!vol)
        return fail(QString::fromStdString(vol.error().message));
      vol->source = scanData;
      volumes.push_back(std::make_shared<const btv::BTVolume>(std::move(vol).value()));
    }
  }

  if (withSlices && !scanData)
    return fail(QStringLiteral("batch: the %1 layout's slices need a scan's samples, not a .btv")
                    .arg(layout->id));
  // A layout with slices: each 3D view at its cell, the slices in the others.
  const std::vector<QSize> cells = withSlices ? layout->volumeCells(cl.size) : std::vector<QSize>{};

  ViewConfig config;
  config.phong = cl.phong;
  config.clipping = cl.clipping;
  if (config.clipping.caps && (!scanData || !stats))
    return fail(QStringLiteral("batch: --caps fills the cuts with a scan's values, which a .btv "
                               "file does not hold"),
                2);
  // The slices' window (and the cut faces'): --window's, or the scan's first preset.
  const std::vector<btv::WindowPreset> presets =
      scanData && stats ? btv::windowPresets(*scanData, *stats) : std::vector<btv::WindowPreset>{};
  const btv::Result<btv::Window> window = btv::chooseWindow(presets, cl.window.toStdString());
  if (config.clipping.caps) {
    // The cut faces follow --window as the slices do: a window that is none is refused.
    if (!window)
      return fail(
          QStringLiteral("--window: %1").arg(QString::fromStdString(window.error().message)), 2);
    config.clipping.capWidth = window->width;
    config.clipping.capLevel = window->level;
  }
  config.surfaces = surfaces.empty() ? std::vector<Surface>{Surface{}} : surfaces;

  // The layout's slice views: the session's, or through the cursor (or the middle ones).
  std::vector<SliceViewState> slices = initialSliceViews();
  std::vector<SlicePlane> planes;
  if (withSlices) {
    for (std::size_t i = 0; i < slices.size(); ++i) {
      SliceViewState &s = slices[i];
      if (!layout->showsSliceView(static_cast<int>(i)))
        continue;
      if (i < cl.slices.size() && cl.slices[i].axis == s.axis)
        s = cl.slices[i];
      else if (cl.cursor)
        s.index =
            btv::SliceGeometry::through(scanData->dims, scanData->placement, s.axis, *cl.cursor)
                .index;
    }
    planes = shownSlicePlanes(*scanData, *layout, slices);
  }
  // Over the 3D views, as the window draws them: the cursor, the measurements and the shown
  // slices' planes.
  SceneOverlay overlay{cl.cursor, cl.measurements, {}, {}};
  if (withSlices)
    overlay.planes = planeOutlines(scanData->dims, scanData->placement, planes);

  const QColor background = cl.transparent ? QColor(0, 0, 0, 0) : QColor(0, 0, 0);
  btv::Residency gpu;
  ScanMeshes meshes;
  std::vector<ComposedView> parts;
  for (int i = 0; i < views; ++i) {
    const auto &vol = volumes[static_cast<std::size_t>(i)];
    btv::Camera camera = btv::Camera::standard(*vol, cl.view, cl.azimuth, cl.elevation);
    camera.zoom = cl.zoom;
    camera.perspective = cl.perspective;
    if (static_cast<std::size_t>(i) < cl.cameras.size())
      camera = cl.cameras[static_cast<std::size_t>(i)];
    config.choice = choices[static_cast<std::size_t>(i)];
    config.marchingCubes = std::find(cl.marchingCubesViews.begin(), cl.marchingCubesViews.end(),
                                     i) != cl.marchingCubesViews.end();
    const QRect r = withSlices ? QRect(QPoint(0, 0), cells[static_cast<std::size_t>(i)])
                               : Compositor::tile(i, views, cl.size);
    btv::Result<QImage> img = btv::makeError("batch: nothing rendered");
    if (config.marchingCubes) {
      if (!scanData)
        return fail(QStringLiteral("batch: the marching-cubes reference needs a scan, not a .btv"));
      if (auto triangles = meshes.prepare(scanData, config.renderSurfaces()); !triangles)
        return fail(QString::fromStdString(triangles.error().message));
      img = SceneRender::renderMesh(meshes.renderer(), *vol, camera, config, r.width(), r.height(),
                                    background);
    } else {
      // The backend draws through one interface (btv::FrameRenderer): the CPU ray caster from
      // the volume in memory, or the GPU, one volume at a time (views of the same one share its
      // upload).
      std::unique_ptr<btv::CpuRayCaster> caster;
      btv::FrameRenderer *renderer = nullptr;
      if (cpu) {
        caster = std::make_unique<btv::CpuRayCaster>(*vol);
        renderer = caster.get();
      } else {
        gpu.retain([&](const btv::BTVolume &v) { return &v == vol.get(); });
        auto uploaded = gpu.acquire(vol, config.lowestValue());
        if (!uploaded)
          return fail(QString::fromStdString(uploaded.error().message));
        renderer = uploaded.value();
      }
      img = SceneRender::renderTiled(*renderer, camera, config, r.width(), r.height(), background,
                                     2048);
    }
    if (!img)
      return fail(QString::fromStdString(img.error().message));
    if (!overlay.empty()) {
      QPainter p(&img.value());
      drawSceneOverlay(p, camera, *vol, img->size(), overlay);
    }
    parts.push_back(ComposedView{std::move(img).value(), camera, config, vol->placement.assumed});
  }
  QImage out;
  std::map<QString, QString> text = Compositor::metadata(scanName, parts, 0, cpu);
  if (!withSlices) {
    out = Compositor::compose(cl.size, background, parts, cl.overlay);
  } else {
    // The slices through the cursor (or the middle ones), under the window asked for (or the
    // scan's first preset), with the isosurfaces' contours on them.
    if (!window)
      return fail(
          QStringLiteral("--window: %1").arg(QString::fromStdString(window.error().message)), 2);
    SliceScene scene;
    scene.scan = scanData;
    scene.volume = volumes.front();
    scene.surfaces = config.surfaces;
    scene.window = window.value();
    scene.cursor = cl.cursor;
    scene.measurements = cl.measurements;
    scene.planes = planes;
    std::vector<MprSlice> drawn;
    for (std::size_t i = 0; i < slices.size(); ++i) {
      scene.color = sliceViewColor(static_cast<int>(i));
      drawn.push_back(MprSlice{scene, slices[i]});
    }
    QStringList names;
    out = composeLayout(*layout, cl.size, background, parts, drawn, cl.overlay, &names);
    text[QStringLiteral("Layout")] = layout->id;
    text[QStringLiteral("Slices")] = names.join(QStringLiteral(", "));
    text[QStringLiteral("Window")] = QStringLiteral("%1/%2").arg(window->width).arg(window->level);
    if (cl.cursor)
      text[QStringLiteral("Cursor")] = QStringLiteral("%1 %2 %3 mm (LPS)")
                                           .arg((*cl.cursor)[0])
                                           .arg((*cl.cursor)[1])
                                           .arg((*cl.cursor)[2]);
  }
  SceneRender::setMetadata(out, text);
  if (!out.save(cl.screenshot, "PNG"))
    return fail(QStringLiteral("screenshot: cannot write %1").arg(cl.screenshot));
  std::printf("%s\n", cl.screenshot.toLocal8Bit().constData());
  // The same picture as a DICOM Secondary Capture of the scan's patient and study, and sent.
  if (!cl.secondaryCapture.isEmpty() || !cl.send.isEmpty()) {
    std::vector<ViewConfig> shown;
    for (const ComposedView &p : parts)
      shown.push_back(p.config);
    const QString dcm = !cl.secondaryCapture.isEmpty()
                            ? cl.secondaryCapture
                            : QFileInfo(cl.screenshot).path() + QLatin1Char('/') +
                                  QFileInfo(cl.screenshot).completeBaseName() +
                                  QStringLiteral(".dcm");
    auto written =
        btv::writeSecondaryCapture(secondaryCapture(out, scanMetadata, shown), dcm.toStdString());
    if (!written)
      return fail(QString::fromStdString(written.error().message));
    std::printf("%s\n", dcm.toLocal8Bit().constData());
    if (!cl.send.isEmpty()) {
      auto node = btv::DicomNode::parse(cl.send.toStdString());
      if (!node)
        return fail(QStringLiteral("--send: %1").arg(QString::fromStdString(node.error().message)),
                    2);
      auto sent = btv::PacsClient(node.value()).store({dcm.toStdString()});
      if (!sent)
        return fail(QString::fromStdString(sent.error().message));
      std::printf("sent %s to %s\n", dcm.toLocal8Bit().constData(), node->text().c_str());
    }
  }
  return 0;
}

} // namespace btview
