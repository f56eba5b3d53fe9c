#include "Converter.h"

#include "FilterPlan.h"
#include "SurfacePresets.h"
#include "Threads.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/BtvFile.h"

#include <QFileInfo>

#include <QMetaObject>
#include <algorithm>
#include <cmath>
#include <map>

namespace btview {

namespace {
/// The most bytes of bricks on their way to the views at a time (BrickStream): an eighth of the
/// active set, 16 to 256 MiB.
std::uint64_t streamQueueBytes(const btv::OnDemandPlan &plan) {
  return std::clamp<std::uint64_t>(plan.gpuBytes / 8, 16ull << 20, 256ull << 20);
}
} // namespace

QString ScanSource::id() const {
  QString s = QFileInfo(path).exists() ? QFileInfo(path).absoluteFilePath() : path;
  if (!load.series.empty())
    s += QStringLiteral("#series=") + QString::fromStdString(load.series);
  if (load.raw) {
    const auto &r = *load.raw;
    s += QStringLiteral("#raw=%1x%2x%3,%4,%5,%6x%7x%8,%9")
             .arg(r.dims[0])
             .arg(r.dims[1])
             .arg(r.dims[2])
             .arg(QString::fromUtf8(btv::toString(r.type).data()))
             .arg(r.endian == btv::Endian::Little ? "le" : "be")
             .arg(r.spacing[0])
             .arg(r.spacing[1])
             .arg(r.spacing[2])
             .arg(r.headerSkip);
  }
  if (load.crop)
    s += QStringLiteral("#crop=") + QString::fromStdString(load.crop->text());
  if (!load.orientation.empty())
    s += QStringLiteral("#orientation=") + QString::fromStdString(load.orientation);
  return s;
}

bool ScanSource::isBtv() const {
  return path.endsWith(QLatin1String(".btv"), Qt::CaseInsensitive);
}

Converter::Converter(QObject *parent) : QObject(parent) {
  qRegisterMetaType<btview::ConversionResult>();
  connect(&m_watcher, &QFutureWatcher<ConversionResult>::finished, this,
          &Converter::onWorkerFinished);
}

Converter::~Converter() {
  m_pending.reset();
  if (m_token)
    m_token->cancel();
  waitForWorker();
}

void Converter::waitForWorker() {
  if (m_watcher.isRunning())
    m_watcher.waitForFinished();
}

void Converter::start(ConversionRequest request) {
  if (m_watcher.isRunning()) {
    m_pending = std::move(request);
    m_token->cancel();
    return;
  }
  launch(std::move(request));
}

void Converter::cancel() {
  m_pending.reset();
  // Also when the worker has just returned and its notification is still queued: the user's
  // cancel then discards that result (onWorkerFinished). A stale token is replaced on launch.
  if (m_token)
    m_token->cancel();
}

void Converter::launch(ConversionRequest request) {
  m_token = std::make_unique<btv::CancelToken>();
  m_clock.start();
  QString what = QFileInfo(request.source.path).fileName();
  if (what.isEmpty())
    what = request.source.path;
  // A filter change converts the scan already in memory: it is not opened again.
  emit started(request.scan || request.uncropped ? tr("Converting %1…").arg(what)
                                                 : tr("Opening %1…").arg(what));
  const btv::CancelToken *token = m_token.get();
  // The convolution reports per row (one call at a time); one update per 0.2 % or a new stage
  // keeps the event queue short. The last update is this run's own, on its worker thread.
  struct Last {
    int step = -1;
    QString stage;
  };
  auto report = [this, last = std::make_shared<Last>()](double f, const QString &stage,
                                                        double eta) {
    const int step = static_cast<int>(f * 500.0);
    if (step == last->step && stage == last->stage)
      return;
    last->step = step;
    last->stage = stage;
    m_inbox.post([this, f, stage, eta] { emit progress(f, eta, stage); });
  };
  auto preview = [this](ConversionResult r) {
    m_inbox.post([this, r = std::move(r)] { emit previewReady(r); });
  };
  m_watcher.setFuture(threads::runInPool(
      &m_watcher, [request = std::move(request), token, report, preview]() mutable {
        return run(std::move(request), token, report, preview);
      }));
}

void Converter::onWorkerFinished() {
  ConversionResult result = threads::takeResult(m_watcher);
  // A cancel that arrived after the worker returned, while this notification was queued, still
  // wins: the user asked for the old state.
  if (m_token && m_token->cancelled() && result.error.isEmpty())
    result.cancelled = true;
  if (m_pending) {
    ConversionRequest next = std::move(*m_pending);
    m_pending.reset();
    launch(std::move(next));
  }
  emit finished(result);
}

ConversionResult Converter::run(ConversionRequest request, const btv::CancelToken *token,
                                const Report &report, const Preview &preview) {
  // The scan and the earlier volume were published complete by the run that made them.
  for (const void *p : {static_cast<const void *>(request.scan.get()),
                        static_cast<const void *>(request.uncropped.get()),
                        static_cast<const void *>(request.base.get())})
    if (p != nullptr)
      threads::acquire(p);
  ConversionResult out;
  out.request = request;
  const std::string path = request.source.path.toStdString();
  auto cancelled = [&] {
    out.cancelled = true;
    out.volumes.clear();
    out.scan.reset();
    return out;
  };
  if (request.source.isBtv()) {
    const QString stage = tr("Reading %1").arg(QFileInfo(request.source.path).fileName());
    btv::ProgressSink sink{[&](double f) { report(f, stage, -1.0); }, token};
    auto vol = btv::readBtv(path, sink);
    if (!vol) {
      if (token->cancelled())
        return cancelled();
      out.error = QString::fromStdString(vol.error().message);
      return out;
    }
    FilterChoice c;
    c.partition = vol->partitionKind();
    c.continuity = vol->continuity();
    if (auto f = vol->metadata.find("filter"); f != vol->metadata.end())
      if (auto k = btv::parseFilter(f->second))
        c.filter = *k;
    out.request.choices = {c};
    out.volumes.push_back(std::make_shared<const btv::BTVolume>(std::move(vol).value()));
    threads::release(out.volumes.back().get()); // complete: readers on other threads acquire it
    if (token->cancelled())
      return cancelled();
    return out;
  }

  const bool load = !request.scan && !request.uncropped;
  const double loadShare = load ? 0.2 : 0.0;
  const auto &crop = request.source.load.crop;
  if (request.uncropped && !request.scan) {
    // A new crop of the scan in memory: no file is read again.
    report(0.0, tr("Cropping"), -1.0);
    if (crop) {
      auto cut = btv::cropScan(*request.uncropped, *crop);
      if (!cut) {
        out.error = QString::fromStdString(cut.error().message);
        return out;
      }
      out.scan = std::make_shared<const btv::ScalarVolume>(std::move(cut).value());
      threads::release(out.scan.get()); // complete: readers on other threads acquire it
      out.uncropped = request.uncropped;
    } else {
      out.scan = request.uncropped;
    }
    if (token->cancelled())
      return cancelled();
    report(0.0, tr("Measuring the value range"), -1.0);
    out.stats = std::make_shared<const ScanStats>(ScanStats::compute(*out.scan));
  } else if (load) {
    btv::Result<btv::ScalarVolume> scan = btv::makeError("not read");
    if (const auto &series = request.source.series) {
      // The series the folder search found: its slices are read one by one.
      const int slices =
          series->geometry ? series->geometry->dims[2] : static_cast<int>(series->slices.size());
      btv::ProgressSink sink{[&](double f) {
                               report(loadShare * f,
                                      tr("Reading slice %1 of %2")
                                          .arg(static_cast<int>(std::lround(f * slices)))
                                          .arg(slices),
                                      -1.0);
                             },
                             token};
      scan = btv::loadDicomSeries(*series, sink);
    } else {
      const QString name = QFileInfo(request.source.path).fileName();
      btv::ProgressSink sink{
          [&](double f) {
            report(loadShare * f,
                   tr("Reading %1 (%2 %)").arg(name).arg(static_cast<int>(std::lround(f * 100))),
                   -1.0);
          },
          token};
      btv::LoadOptions whole = request.source.load;
      whole.crop.reset(); // cropped below, keeping the whole scan for a later crop
      scan = btv::loadScan(path, whole, sink);
    }
    if (!scan || token->cancelled()) {
      if (token->cancelled())
        return cancelled();
      out.error = QString::fromStdString(scan.error().message);
      return out;
    }
    for (const std::string &w : scan->warnings)
      out.warnings << QString::fromStdString(w);
    auto shared = std::make_shared<const btv::ScalarVolume>(std::move(scan).value());
    if (crop) {
      auto cut = btv::cropScan(*shared, *crop);
      if (!cut) {
        out.error = QString::fromStdString(cut.error().message);
        return out;
      }
      out.uncropped = shared;
      shared = std::make_shared<const btv::ScalarVolume>(std::move(cut).value());
    }
    report(loadShare, tr("Measuring the value range"), -1.0);
    threads::release(shared.get()); // complete: readers on other threads acquire it
    out.scan = shared;
    out.stats = std::make_shared<const ScanStats>(ScanStats::compute(*shared));
  } else {
    out.scan = request.scan;
    out.stats = request.stats
                    ? request.stats
                    : std::make_shared<const ScanStats>(ScanStats::compute(*request.scan));
  }
  if (token->cancelled())
    return cancelled();

  // The isosurfaces an on-demand conversion is for: the views' own, or a new scan's preset.
  std::vector<float> isovalues = request.isovalues;
  if (isovalues.empty() && out.stats)
    for (const Surface &s : SurfacePresets::make(SurfacePresets::SkinOverBone, *out.stats))
      if (s.visible)
        isovalues.push_back(s.value);
  std::map<QString, btv::OnDemandPlan> onDemand; // by choice id: convert only these bricks
  std::vector<bool> half; // per choice: store the weights as fp16 (from the plan)
  // Before any convolution: the engine's planner (btv::Planner, as batch mode and btvol) decides
  // each choice's partition, precision and bricks for the backend that draws it. On the GPU a
  // partition that does not fit is converted coarser (CThead face-centred does not fit
  // llvmpipe's 8 x 128 MiB) or on demand rather than refused after; on the CPU ray caster the
  // asked partition is kept wherever the memory fits it.
  {
    std::vector<FilterChoice> planned;
    std::vector<bool> fp16;
    btv::PlanBudget budget;
    budget.backend = request.backend;
    budget.gpuBytes = request.gpuBytes;
    // The memory the conversions may take: three quarters of the free memory, and within the
    // window's memory budget what the process does not hold already (convertOnDemand's own
    // condition, checked here before any work).
    budget.memoryBytes = btv::PlanBudget::freeMemory();
    if (request.memoryBudgetBytes > 0) {
      const std::uint64_t held = btv::residentMemoryBytes();
      const std::uint64_t left =
          request.memoryBudgetBytes > held ? request.memoryBudgetBytes - held : 1;
      budget.memoryBytes = budget.memoryBytes == 0 ? left : std::min(budget.memoryBytes, left);
    }
    budget.gpuInMemory = request.gpuInProcessMemory;
    budget.shares = static_cast<int>(std::max<std::size_t>(request.choices.size(), 1));
    if (!isovalues.empty())
      report(loadShare, tr("Planning the conversion"), -1.0);
    for (const FilterChoice &c : request.choices) {
      btv::PlanRequest q;
      q.asked = c.spec();
      q.adapt = request.adaptChoices && !request.base;
      q.isovalues = isovalues;
      btv::ConversionPlan plan;
      if (request.base && request.base->coverage) {
        // More bricks for an on-demand volume keep its brick size (its bricks are kept),
        // unless the new isovalues fit only finer ones: then it is converted afresh.
        q.mode = btv::PlanMode::OnDemand;
        q.brickSize = request.base->coverage->brickSize;
        plan = btv::Planner::plan(*out.scan, q, budget);
        q.brickSize = 0;
      }
      if (!plan.possible())
        plan = btv::Planner::plan(*out.scan, q, budget);
      if (token->cancelled())
        return cancelled();
      if (!plan.possible()) {
        out.error = QStringLiteral("%1: %2").arg(request.source.path, FilterPlanner::message(plan));
        return out;
      }
      const FilterChoice use = plan.chosen.spec;
      if (plan.changed())
        out.substitutions.emplace_back(c, use);
      if (!request.base)
        if (const QString why = FilterPlanner::message(plan); !why.isEmpty())
          out.notes << why;
      if (plan.onDemand())
        onDemand[use.id()] = *plan.bricks;
      if (std::find(planned.begin(), planned.end(), use) == planned.end()) {
        planned.push_back(use);
        fp16.push_back(plan.chosen.precision == btv::Precision::Float16);
      }
    }
    for (const FilterChoice &c : request.planOnly) {
      btv::PlanRequest q;
      q.asked = c.spec();
      const btv::ConversionPlan plan = btv::Planner::planWhole(out.scan->dims, q, budget);
      // One that fits nothing is refused when a view shows it.
      if (plan.possible() && plan.changed() && request.adaptChoices)
        out.substitutions.emplace_back(c, FilterChoice(plan.chosen.spec));
    }
    request.choices = planned;
    out.request.choices = planned;
    half = std::move(fp16);
  }

  const std::size_t n = request.choices.size();
  std::vector<std::shared_ptr<btv::BrickStream>> streams; // parallel to the choices, or empty
  bool streamFromTheEnd = false;                          // the view the streams go to looks down z
  if (request.previewFirst && n > 0 && onDemand.size() == n && !token->cancelled()) {
    // Every choice converts on demand, which takes a while on a large scan: the views show the
    // scan's preview meanwhile, on volumes of the right geometry with no brick converted (their
    // weights are allocated zeroed by the system and take no memory), and the bricks as they
    // arrive where they stream (an extension's kept bricks too: copied in before the first
    // slab, they go with the slab they lie in).
    ConversionResult early = out;
    early.request.base.reset();
    early.request.uncropped.reset();
    for (std::size_t i = 0; i < n; ++i) {
      const FilterChoice &c = request.choices[i];
      const btv::OnDemandPlan &plan = onDemand.at(c.id());
      btv::BTVolume placeholder(c.partition, out.scan->dims - btv::IVec3::Ones(),
                                btv::IVec3::Zero(), c.continuity, plan.precision);
      placeholder.placement = out.scan->placement;
      placeholder.source = out.scan;
      btv::BTVolume::Coverage none;
      none.brickSize = plan.brickSize;
      none.present = std::make_shared<const std::vector<std::uint8_t>>(plan.needed->size(), 0);
      placeholder.coverage = std::move(none);
      // Its bricks go to the views slab by slab as they convert.
      if (request.streamBricks)
        streams.push_back(std::make_shared<btv::BrickStream>(plan.brickSize, plan.needed, isovalues,
                                                             streamQueueBytes(plan)));
      early.volumes.push_back(std::make_shared<const btv::BTVolume>(std::move(placeholder)));
    }
    // Nearest the view first: every placeholder has the scan's geometry.
    if (request.streamBricks) {
      const btv::BTVolume &geometry = *early.volumes.front();
      const btv::CameraHome &home = request.streamFrom;
      streamFromTheEnd = btv::looksDownZ(
          request.streamCamera
              ? *request.streamCamera
              : btv::Camera::standard(geometry, home.view, home.azimuth, home.elevation),
          btv::latticeToPatient(geometry));
    }
    early.streams = streams;
    preview(std::move(early));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const FilterChoice &c = request.choices[i];
    const double base = loadShare + (1.0 - loadShare) * static_cast<double>(i) / n;
    const double share = (1.0 - loadShare) / static_cast<double>(n);
    const QString what = n > 1 ? tr("Converting with %1 (%2 of %3)")
                                     .arg(FilterChoice::filterName(c.filter))
                                     .arg(i + 1)
                                     .arg(n)
                               : tr("Converting with %1").arg(FilterChoice::filterName(c.filter));
    btv::Pipeline::Options options;
    // The precision was chosen by the plan (the pipeline's policy, against the GPU too).
    options.precision = half[i] ? btv::PrecisionPolicy::Float16 : btv::PrecisionPolicy::Float32;
    options.source = path;
    options.brickBudgetBytes = request.brickBudgetBytes;
    options.memoryBudgetBytes = request.memoryBudgetBytes;
    // On software OpenGL the upload that follows lands in this process's memory too.
    if (auto od = onDemand.find(c.id()); od != onDemand.end() && request.gpuInProcessMemory)
      options.uploadBytes = od->second.gpuBytes;
    if (i < streams.size()) {
      // The views draw each slab's bricks while the next converts; the queue of bricks on
      // their way is counted with the upload.
      btv::BrickStream *stream = streams[i].get();
      options.onSlab = [stream](const btv::BTVolume &v, int z0, int z1) {
        stream->onSlab(v, z0, z1);
      };
      options.fromTheEnd = streamFromTheEnd; // nearest the view first: the same weights
      if (request.gpuInProcessMemory)
        options.uploadBytes += streamQueueBytes(onDemand.at(c.id()));
    }
    QElapsedTimer clock;
    clock.start();
    btv::ProgressSink sink{
        [&](double f) {
          // Rows take equal time: an ETA after two seconds of them.
          const double elapsed = static_cast<double>(clock.elapsed()) / 1e3;
          const double eta = elapsed > 2.0 && f > 0.02 ? elapsed / f * (1.0 - f) : -1.0;
          report(base + share * f, tr("%1: %2 %").arg(what).arg(static_cast<int>(f * 100)), eta);
        },
        token};
    report(base, what, -1.0);
    btv::Result<btv::BTVolume> vol = btv::makeError("not converted");
    if (auto od = onDemand.find(c.id()); od != onDemand.end())
      vol = btv::Pipeline::convertOnDemand(
          *out.scan, c.spec(), od->second, isovalues, options, sink,
          request.base && request.base->partitionKind() == c.partition ? request.base.get()
                                                                       : nullptr);
    else
      vol = btv::Pipeline::convert(*out.scan, c.spec(), options, sink);
    if (!vol || token->cancelled()) {
      if (token->cancelled())
        return cancelled();
      out.error = QString::fromStdString(vol.error().message);
      return out;
    }
    vol->source = out.scan; // what the cut faces show (Clipping::caps)
    out.volumes.push_back(std::make_shared<const btv::BTVolume>(std::move(vol).value()));
    threads::release(out.volumes.back().get()); // complete: readers on other threads acquire it
  }
  if (token->cancelled())
    return cancelled();
  report(1.0, tr("Uploading to the GPU"), -1.0);
  // The result outlives this run (the watcher keeps it): it must not keep the earlier volume or
  // the whole scan alive (out.uncropped names the latter where the window needs it).
  out.request.base.reset();
  out.request.uncropped.reset();
  out.streams = std::move(streams);
  return out;
}

} // namespace btview
