// MainWindow: the background conversion and its results. Starting conversions, the progress,
// a new scan's preview and its adoption, handing the volumes to the views, converting what the
// shown views lack, and reverting what could not be converted.
#include "MainWindow.h"

#include "SampleScan.h"

#include "core/Convolve.h"

#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>

namespace btview {

void MainWindow::onConversionStarted(const QString &what) {
  for (ViewWidget *v : m_views)
    v->setConverting(true);
  m_stage->setText(what);
  m_progress->setValue(0);
  setProgressShown(true);
}

void MainWindow::setProgressShown(bool shown) {
  for (QWidget *w : {static_cast<QWidget *>(m_stage), static_cast<QWidget *>(m_progress),
                     static_cast<QWidget *>(m_cancel)})
    w->setVisible(shown);
}

void MainWindow::onProgress(double fraction, double eta, const QString &stage) {
  m_progress->setValue(static_cast<int>(fraction * 1000.0));
  m_stage->setText(
      eta >= 0.0 ? tr("%1, about %2 s left").arg(stage, QLocale().toString(std::ceil(eta), 'f', 0))
                 : stage);
}

VolumeKey MainWindow::keyFor(const FilterChoice &choice) const {
  return m_session.keyFor(choice);
}

std::array<ViewConfig, 4> MainWindow::adoptNewScan(const ConversionResult &result) {
  std::array<ViewConfig, 4> configs;
  for (std::size_t i = 0; i < m_views.size(); ++i)
    configs[i] = m_views[i]->config();
  m_session.setScan(result, m_pendingName);
  m_pendingName.clear();
  setCursorPoint(std::nullopt); // a point of the previous scan

  m_panel->setStats(m_session.scan().stats);
  updatePartitionFit();
  configs = Session::settingsForNewScan(configs, result, m_pendingSurfaces);
  m_pendingSurfaces.reset();
  // Choices too large for this GPU or memory were replaced before converting: say so.
  for (const QString &note : result.notes) {
    log(note);
    statusBar()->showMessage(note, 20000);
  }
  // The sample lives in a temporary folder; remember it by its alias.
  addRecent(SampleScan::isExtracted(m_session.scan().source.path) ? QStringLiteral(":sample")
                                                                  : m_session.scan().source.path);
  if (m_session.scan().samples) {
    const auto &d = m_session.scan().samples->dims;
    log(tr("Loaded %1: %2 × %3 × %4 samples, values %5 … %6")
            .arg(m_session.scan().name)
            .arg(d[0])
            .arg(d[1])
            .arg(d[2])
            .arg(QLocale().toString(static_cast<double>(m_session.scan().stats->minimum)))
            .arg(QLocale().toString(static_cast<double>(m_session.scan().stats->maximum))));
  }
  return configs;
}

void MainWindow::onScanPreview(const ConversionResult &preview) {
  if (preview.request.tag == Refilter) {
    onStreamPreview(preview);
    return;
  }
  // Only a new scan's, and not once the user has cancelled it.
  if (preview.request.tag != NewScan || m_previewAdopted || m_converter.cancelling())
    return;
  for (const QString &w : preview.warnings)
    log(tr("Warning: %1").arg(w));
  std::array<ViewConfig, 4> configs = adoptNewScan(preview);
  m_previewAdopted = true;
  // The placeholders (no brick converted) go to the views, not to the cache.
  std::map<QString, std::shared_ptr<const btv::BTVolume>> placeholders;
  for (std::size_t i = 0; i < preview.volumes.size(); ++i)
    placeholders[preview.request.choices[i].id()] = preview.volumes[i];
  // Their bricks are drawn as they convert, slab by slab, over the preview (attached first:
  // the views' first frames of the placeholders find their streams).
  attachStreams(preview);
  m_beforeStream = {};
  assignVolumes(true, &configs, placeholders);
  m_panel->setConfig(view(m_session.active())->config());
  showScanWarnings();
  retranslateUi(); // window title
  log(preview.streams.empty()
          ? tr("Showing the preview of %1 while its bricks are converted")
                .arg(m_session.scan().name)
          : tr("Showing the preview of %1, and its exact surfaces as its bricks are converted")
                .arg(m_session.scan().name));
}

void MainWindow::onStreamPreview(const ConversionResult &preview) {
  // Only a stream of the scan shown, not once the user has cancelled it.
  if (preview.streams.empty() || !m_streams.empty() || m_converter.cancelling() ||
      !m_session.isCurrent(preview))
    return;
  std::map<QString, std::shared_ptr<const btv::BTVolume>> placeholders;
  for (std::size_t i = 0; i < preview.volumes.size() && i < preview.streams.size(); ++i)
    placeholders[preview.request.choices[i].id()] = preview.volumes[i];
  // What the views of those filters show now, exactly, comes back if the conversion does not
  // finish (a volume of another filter keeps its own name).
  m_beforeStream = {};
  for (int i = 0; i < m_session.layout(); ++i)
    if (const ViewWidget *v = view(i);
        placeholders.count(FilterChoice(v->config().choice).id()) != 0 &&
        v->content().scanId == m_session.scan().id)
      m_beforeStream[static_cast<std::size_t>(i)] = v->content();
  // Attached first: the views' first frames of the placeholders find their streams.
  attachStreams(preview);
  assignVolumes(false, nullptr, placeholders);
}

void MainWindow::attachStreams(const ConversionResult &preview) {
  m_streams.clear();
  for (std::size_t i = 0; i < preview.volumes.size() && i < preview.request.choices.size(); ++i) {
    const auto stream = i < preview.streams.size() ? preview.streams[i] : nullptr;
    m_streams.push_back(Streamed{stream, preview.volumes[i], preview.request.choices[i].id()});
    m_renderer->attachStream(preview.volumes[i], stream); // none: drawn as the preview
  }
}

ViewContent MainWindow::waitingContent(const FilterChoice &choice) const {
  ViewContent waiting;
  waiting.scanId = m_session.scan().id;
  waiting.scanName = m_session.scan().name;
  waiting.choice = choice;
  return waiting;
}

void MainWindow::endStreams(const ConversionResult &result) {
  const bool refilter = result.request.tag == Refilter;
  for (std::size_t i = 0; i < m_streams.size(); ++i) {
    const std::shared_ptr<const btv::BTVolume> finished =
        result.ok() && i < result.volumes.size() ? result.volumes[i] : nullptr;
    if (!m_streams[i].stream)
      continue; // drawn as the preview only: the finished volume is new content (assignVolumes)
    m_renderer->endStream(m_streams[i].stream, finished);
    // Every view still on the placeholder, whatever filter it asks for now: the finished
    // volume as the same content, or (a refilter or extension that did not finish) exactly
    // what it showed before; a new scan's stays as its preview.
    for (int k = 0; k < static_cast<int>(m_views.size()); ++k) {
      ViewWidget *v = view(k);
      if (v->volume() != m_streams[i].placeholder)
        continue;
      if (finished) {
        ViewContent c = v->content();
        c.volume = finished;
        v->setContent(std::move(c), v->config(), false, true);
      } else if (refilter) {
        const std::optional<ViewContent> &before = m_beforeStream[static_cast<std::size_t>(k)];
        v->setContent(before ? *before : waitingContent(v->content().choice), v->config(), false);
      }
    }
  }
  m_streams.clear();
  m_beforeStream = {};
}

void MainWindow::onConversionFinished(const ConversionResult &result) {
  for (ViewWidget *v : m_views)
    v->setConverting(m_converter.busy());
  if (!m_converter.busy() && !m_dicomWatcher.isRunning() && !m_meshWatcher.isRunning())
    setProgressShown(false);
  // The scan of a new scan's preview is already the session's: this is its exact volumes.
  const bool adopted = m_previewAdopted && result.request.tag == NewScan;
  m_previewAdopted = false;
  // The finished volumes take over the uploads their bricks streamed to (before the views ask
  // for frames of them); a cancelled or failed conversion's go.
  if (adopted || result.request.tag == Refilter)
    endStreams(result);
  if (!adopted)
    for (const QString &w : result.warnings)
      log(tr("Warning: %1").arg(w));
  if (!result.ok()) {
    if (result.cancelled && adopted)
      log(tr("Cancelled; %1 shows its preview, without the exact image (any change of an "
             "isovalue or the filter converts it)")
              .arg(m_session.scan().name));
    else if (result.cancelled)
      log(tr("Cancelled; the views are unchanged."));
    else
      showError(result.error);
    if (!m_converter.busy())
      revertUnconverted();
    emit conversionEnded(false);
    return;
  }
  const bool newScan = result.request.tag == NewScan && !adopted;
  // A refilter of a scan that is no longer the one named goes into the cache only.
  const bool current = newScan || m_session.isCurrent(result);
  std::array<ViewConfig, 4> configs;
  for (std::size_t i = 0; i < m_views.size(); ++i)
    configs[i] = m_views[i]->config();
  if (newScan)
    configs = adoptNewScan(result);
  std::map<QString, std::shared_ptr<const btv::BTVolume>> converted;
  for (std::size_t i = 0; i < result.volumes.size(); ++i) {
    const auto &v = result.volumes[i];
    m_session.volumes().insert(
        VolumeKey{result.request.source.id().toStdString(), result.request.choices[i]}, v);
    if (current)
      converted[result.request.choices[i].id()] = v;
    const QString precision =
        v->precision() == btv::Precision::Float16 ? QStringLiteral("fp16") : QStringLiteral("fp32");
    const QString mib =
        QLocale().toString(static_cast<double>(v->residentWeightBytes()) / (1 << 20), 'f', 1);
    if (v->coverage) {
      log(tr("Converted with %1 on demand: %2 of %3 bricks, %4 MiB of weights (%5)")
              .arg(result.request.choices[i].id())
              .arg(v->coverage->converted)
              .arg(v->coverage->present->size())
              .arg(mib, precision));
      if (v->coverage->evicted > 0)
        log(tr("Dropped %1 bricks, the least recently used, to stay within the memory budget")
                .arg(v->coverage->evicted));
    } else {
      log(tr("Converted with %1: %2 MiB of weights (%3)")
              .arg(result.request.choices[i].id(), mib, precision));
    }
  }
  assignVolumes(newScan, &configs, converted);
  if (newScan) {
    btv::returnFreedMemory(); // the previous scan's samples and volumes
    m_panel->setConfig(view(m_session.active())->config());
    showScanWarnings();
  }
  retranslateUi(); // window title
  requestMissing();
  emit conversionEnded(true);
}

void MainWindow::assignVolumes(
    bool resetCameras, const std::array<ViewConfig, 4> *configs,
    const std::map<QString, std::shared_ptr<const btv::BTVolume>> &converted) {
  for (std::size_t i = 0; i < m_views.size(); ++i) {
    ViewWidget *v = m_views[i];
    const ViewConfig c = configs ? (*configs)[i] : v->config();
    const bool shown = static_cast<int>(i) < m_session.layout();
    // A conversion just made is used directly: the cache may already have evicted it.
    // While its bricks stream, the placeholder of a filter is its views' volume.
    std::shared_ptr<const btv::BTVolume> vol;
    const QString id = FilterChoice(c.choice).id();
    if (auto it = converted.find(id); it != converted.end())
      vol = it->second;
    else if (auto st = std::find_if(m_streams.begin(), m_streams.end(),
                                    [&](const Streamed &x) { return x.choice == id; });
             st != m_streams.end())
      vol = st->placeholder;
    else
      vol = m_session.volumes().find(keyFor(c.choice));
    if (vol && shown) {
      if (vol != v->volume() || v->content().scanId != m_session.scan().id || !(c == v->config()) ||
          resetCameras)
        v->setContent(ViewContent{vol, m_session.scan().samples, m_session.scan().id,
                                  m_session.scan().name, c.choice},
                      c, resetCameras || v->content().scanId != m_session.scan().id);
    } else if (v->content().scanId != m_session.scan().id) {
      // This view shows (or held) another scan: it never stays up under this scan's name.
      // Hidden views drop it; shown again, they start as copies of the first view.
      v->setContent(shown ? waitingContent(c.choice) : ViewContent{}, c, false);
    } else if (configs) {
      v->setConfig(c);
    }
  }
  updateCaptions();
}

void MainWindow::requestMissing() {
  if (m_converter.busy() || (!m_session.scan().samples && !m_session.scan().source.isBtv()))
    return;
  std::optional<ConversionRequest> r = m_session.missingConversion(budgets());
  if (!r)
    return;
  if (r->base) {
    log(tr("Converting the bricks for the isovalues %1").arg([&] {
      QStringList values;
      for (float iso : r->isovalues)
        values << QLocale().toString(static_cast<double>(iso));
      return values.join(QStringLiteral(", "));
    }()));
  } else if (!m_session.scan().samples) {
    showError(tr("%1 holds a volume that is already converted; open the original scan to use "
                 "another filter.")
                  .arg(m_session.scan().source.path));
    revertUnconverted();
    return;
  }
  // Streamed, the slabs nearest the camera of a view that shows them convert first: the active
  // view's, or the first showing one of the filters.
  for (int k = -1; k < m_session.layout() && !r->streamCamera; ++k) {
    const ViewWidget *v = view(k < 0 ? m_session.active() : k);
    if (std::find(r->choices.begin(), r->choices.end(), v->config().choice) != r->choices.end())
      r->streamCamera = v->state().camera;
  }
  m_converter.start(std::move(*r));
}

void MainWindow::revertUnconverted() {
  // Views whose new filter never arrived go back to the filter of the volume they show.
  for (std::size_t i = 0; i < m_views.size(); ++i) {
    ViewConfig c = m_views[i]->config();
    if (const std::optional<FilterChoice> shownWith = m_session.shownChoice(static_cast<int>(i));
        shownWith && !(c.choice == *shownWith) && !m_session.volumes().find(keyFor(c.choice))) {
      c.choice = *shownWith;
      m_views[i]->setConfig(c);
    }
  }
  m_panel->setConfig(view(m_session.active())->config());
  updateCaptions();
}

} // namespace btview
