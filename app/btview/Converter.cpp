#include "Converter.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/BtvFile.h"

#include <QFileInfo>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>

namespace btview {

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

void Converter::post(double fraction, const QString &stage) {
  // The convolution reports per row; one update per 0.2 % keeps the event queue short.
  const int step = static_cast<int>(fraction * 500.0);
  if (step == m_lastStep.exchange(step))
    return;
  QMetaObject::invokeMethod(
      this,
      [this, fraction, stage] {
        const double elapsed = static_cast<double>(m_clock.elapsed()) / 1000.0;
        const double eta = fraction > 0.02 ? elapsed / fraction * (1.0 - fraction) : -1.0;
        emit progress(fraction, eta, stage);
      },
      Qt::QueuedConnection);
}

void Converter::launch(ConversionRequest request) {
  m_token = std::make_unique<btv::CancelToken>();
  m_lastStep = -1;
  m_clock.start();
  const QString what = QFileInfo(request.source.path).fileName();
  emit started(what.isEmpty() ? request.source.path : what);
  const btv::CancelToken *token = m_token.get();
  auto report = [this](double f, const QString &stage) { post(f, stage); };
  m_watcher.setFuture(QtConcurrent::run(&Converter::run, std::move(request), token, report));
}

void Converter::onWorkerFinished() {
  ConversionResult result = m_watcher.result();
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
                                const std::function<void(double, const QString &)> &report) {
  ConversionResult out;
  out.request = request;
  const std::string path = request.source.path.toStdString();
  auto cancelled = [&] {
    out.cancelled = true;
    return out;
  };
  if (request.source.isBtv()) {
    const QString stage = tr("Reading");
    btv::ProgressSink sink{[&](double f) { report(f, stage); }, token};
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
    return out;
  }

  const bool load = !request.scan;
  const double loadShare = load ? 0.2 : 0.0;
  if (load) {
    const QString stage = tr("Reading");
    btv::ProgressSink sink{[&](double f) { report(loadShare * f, stage); }, token};
    auto scan = btv::loadScan(path, request.source.load, sink);
    if (!scan) {
      if (token->cancelled())
        return cancelled();
      out.error = QString::fromStdString(scan.error().message);
      return out;
    }
    for (const std::string &w : scan->warnings)
      out.warnings << QString::fromStdString(w);
    auto shared = std::make_shared<const btv::ScalarVolume>(std::move(scan).value());
    out.scan = shared;
    out.stats = std::make_shared<const ScanStats>(ScanStats::compute(*shared));
  } else {
    out.scan = request.scan;
    out.stats = request.stats
                    ? request.stats
                    : std::make_shared<const ScanStats>(ScanStats::compute(*request.scan));
  }

  const std::size_t n = request.choices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const FilterChoice &c = request.choices[i];
    auto filter = btv::FilterLibrary::get(c.filter, c.partition, c.continuity);
    if (!filter) {
      out.error = QString::fromStdString(filter.error().message);
      return out;
    }
    const double base = loadShare + (1.0 - loadShare) * static_cast<double>(i) / n;
    const double share = (1.0 - loadShare) / static_cast<double>(n);
    const QString stage = tr("Converting (%1)").arg(FilterChoice::filterName(c.filter));
    btv::ProgressSink sink{[&](double f) { report(base + share * f, stage); }, token};
    btv::ConvolveOptions options;
    auto vol = btv::convolve(*out.scan, *filter.value(), options, sink);
    if (!vol) {
      if (token->cancelled())
        return cancelled();
      out.error = QString::fromStdString(vol.error().message);
      return out;
    }
    if (vol->weightBytes() > kFp32LimitBytes)
      vol->setPrecision(btv::Precision::Float16);
    vol->metadata["filter"] = std::string(btv::toString(c.filter));
    vol->metadata["source"] = path;
    out.volumes.push_back(std::make_shared<const btv::BTVolume>(std::move(vol).value()));
  }
  if (token->cancelled())
    return cancelled();
  report(1.0, tr("Done"));
  return out;
}

} // namespace btview
