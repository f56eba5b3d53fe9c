#include "WorkstationModel.h"

#include "core/Convolve.h"
#include "scene/Pipeline.h"

#include <QFileInfo>
#include <QLocale>
#include <QUndoCommand>

#include <algorithm>
#include <utility>

namespace btview {

ViewChange assignContent(ViewContent &content, btv::ViewState &state, ViewContent next,
                         const ViewConfig &config, bool resetCamera, bool continues) {
  ViewChange change;
  change.content = true;
  change.first = !content.volume;
  const bool same = next.scanId == content.scanId && next.choice == content.choice &&
                    next.scanName == content.scanName;
  change.other = !same || (next.volume != content.volume && !(continues && !change.first));
  change.continues = continues;
  change.kindChanged = config.marchingCubes != state.settings.marchingCubes;
  content = std::move(next);
  state.settings = config;
  change.resetCamera = content.volume && (resetCamera || change.first);
  return change;
}

namespace {

/// Whether `a` and `b` differ only in isovalues (the steps of a drag).
bool onlyIsovalues(const ViewConfig &a, const ViewConfig &b) {
  if (a.surfaces.size() != b.surfaces.size())
    return false;
  ViewConfig c = b;
  for (std::size_t i = 0; i < c.surfaces.size(); ++i)
    c.surfaces[i].value = a.surfaces[i].value;
  return c == a;
}

/// The one surface whose isovalue alone `b` changes from `a` (-1: none, or more than that).
int draggedSurface(const ViewConfig &a, const ViewConfig &b) {
  if (!onlyIsovalues(a, b))
    return -1;
  int changed = -1;
  for (std::size_t i = 0; i < a.surfaces.size(); ++i)
    if (a.surfaces[i].value != b.surfaces[i].value) {
      if (changed >= 0)
        return -1;
      changed = static_cast<int>(i);
    }
  return changed;
}

/// One user edit of a view's settings.
class ConfigCommand : public QUndoCommand {
public:
  ConfigCommand(WorkstationModel &model, int index, ViewConfig before, ViewConfig after)
      : m_model(model), m_index(index), m_before(std::move(before)), m_after(std::move(after)) {
    setText(describe());
  }
  void redo() override { m_model.applyConfig(m_index, m_after); }
  void undo() override { m_model.applyConfig(m_index, m_before); }
  [[nodiscard]] int id() const override { return 1; }
  bool mergeWith(const QUndoCommand *other) override {
    const auto *o = static_cast<const ConfigCommand *>(other);
    // The steps of one isovalue's drag: the same view and surface, from where this one ended.
    const int dragged = draggedSurface(m_before, m_after);
    if (o->m_index != m_index || !(o->m_before == m_after) || dragged < 0 ||
        draggedSurface(o->m_before, o->m_after) != dragged)
      return false;
    m_after = o->m_after;
    setText(describe());
    return true;
  }

private:
  [[nodiscard]] QString describe() const {
    if (!(m_before.choice == m_after.choice))
      return WorkstationModel::tr("filter %1").arg(FilterChoice(m_after.choice).caption());
    if (onlyIsovalues(m_before, m_after))
      return WorkstationModel::tr("isovalue");
    if (m_before.surfaces != m_after.surfaces)
      return WorkstationModel::tr("isosurfaces");
    return WorkstationModel::tr("view settings");
  }

  WorkstationModel &m_model;
  int m_index;
  ViewConfig m_before, m_after;
};

/// One user change of the slice views' window (a right-drag, a preset).
class WindowCommand : public QUndoCommand {
public:
  WindowCommand(WorkstationModel &model, const btv::Window &before, const btv::Window &after)
      : m_model(model), m_before(before), m_after(after) {
    setText(WorkstationModel::tr("window %1/%2")
                .arg(QLocale().toString(after.width, 'g', 4))
                .arg(QLocale().toString(after.level, 'g', 4)));
  }
  void redo() override { m_model.setWindow(m_after); }
  void undo() override { m_model.setWindow(m_before); }

private:
  WorkstationModel &m_model;
  btv::Window m_before, m_after;
};

/// Adds or removes one measurement.
class MeasurementCommand : public QUndoCommand {
public:
  MeasurementCommand(WorkstationModel &model, std::vector<Measurement> before,
                     std::vector<Measurement> after, const QString &text)
      : m_model(model), m_before(std::move(before)), m_after(std::move(after)) {
    setText(text);
  }
  void redo() override { m_model.setMeasurements(m_after); }
  void undo() override { m_model.setMeasurements(m_before); }

private:
  WorkstationModel &m_model;
  std::vector<Measurement> m_before, m_after;
};

} // namespace

WorkstationModel::WorkstationModel(RenderWorker *renderer, QObject *parent)
    : QObject(parent), m_renderer(renderer) {
  // Converted volumes of the current scan stay cached within a sixth of the free memory (at most
  // 2 GiB); opening another scan drops the previous one's.
  if (const std::uint64_t avail = btv::availableMemoryBytes(); avail > 0)
    m_session.volumes().setBudget(std::min<std::uint64_t>(avail / 6, 2ull << 30));
  connect(&m_converter, &Converter::finished, this, &WorkstationModel::onFinished);
  connect(&m_converter, &Converter::previewReady, this, &WorkstationModel::onPreview);
}

WorkstationModel::~WorkstationModel() = default;

// --- budgets --------------------------------------------------------------------------------

ConversionBudgets WorkstationModel::budgets() const {
  // The memory budget from the memory free now (unless set), as batch mode and btvol plan.
  // Bricks stream to the views while they convert where the GPU is not the processor itself:
  // on software OpenGL the render thread's culls take the cores the convolution runs on (the
  // chest CT, measured: first exact pixels earlier, 10 s instead of 15 s, but complete later,
  // 59 s instead of 56 s, with 370 MiB more held; an isovalue change slower throughout).
  if (m_renderer)
    m_renderer->waitForContext(); // Auto resolved: plan for the backend that will draw
  const bool software = m_renderer && m_renderer->softwareRendering();
  // The CPU ray caster draws from memory: the planner keeps the asked partition wherever the
  // memory fits it, with no GPU bound.
  return ConversionBudgets{gpuPlanningBytes(),
                           m_brickBudget,
                           m_memoryBudget > 0 ? m_memoryBudget : btv::Pipeline::memoryBudget(),
                           software,
                           m_streamBricks.value_or(!software),
                           m_renderer && m_renderer->cpuBackend() ? btv::RenderBackend::Cpu
                                                                  : btv::RenderBackend::Gl};
}

std::uint64_t WorkstationModel::gpuPlanningBytes() const {
  const std::uint64_t driver = m_renderer ? m_renderer->weightCapacity() : 0;
  if (m_gpuBudget == 0)
    return driver;
  return driver == 0 ? m_gpuBudget : std::min(driver, m_gpuBudget);
}

// --- scans ----------------------------------------------------------------------------------

void WorkstationModel::openScan(const ScanSource &given,
                                std::shared_ptr<const btv::ScalarVolume> inMemory,
                                const QString &name) {
  ScanSource source = given;
  if (source.load.orientation.empty() && !inMemory)
    source.load.orientation = m_assumedOrientation;
  ConversionRequest r =
      m_session.newScanRequest(source, std::move(inMemory), m_pendingSurfaces, budgets());
  r.streamFrom = m_session.view(m_session.active()).home; // a new scan is framed from its home
  m_pendingName = name.isEmpty() ? QFileInfo(source.path).fileName() : name;
  if (!r.uncropped)
    emit message(tr("Opening %1").arg(source.path));
  m_converter.start(std::move(r));
}

std::vector<ViewConfig> WorkstationModel::adoptNewScan(const ConversionResult &result) {
  std::vector<ViewConfig> configs(kMaxViews);
  for (int i = 0; i < kMaxViews; ++i)
    configs[static_cast<std::size_t>(i)] = config(i);
  m_session.setScan(result, m_pendingName);
  m_pendingName.clear();
  setCursor(std::nullopt); // a point of the previous scan
  // The edits were of the previous scan's views.
  m_undo.clear();
  // Measurements were of the previous scan.
  m_measurements.clear();
  m_pending3.clear();
  emit measurementsChanged();
  // The slice views: the middle slices, the scan's own window; each shows what it showed.
  for (SliceViewState &s : m_slices)
    s = SliceViewState{s.axis, -1, 1.0, {}, s.reconstruction};
  m_presets = m_session.scan().samples && m_session.scan().stats
                  ? btv::windowPresets(*m_session.scan().samples, *m_session.scan().stats)
                  : std::vector<btv::WindowPreset>{};
  if (!m_presets.empty())
    m_window = m_presets.front().window;
  if (!m_pendingWindow.isEmpty()) {
    if (auto w = btv::parseWindow(m_pendingWindow.toStdString(), m_presets))
      m_window = w.value();
    else
      emit notice(QString::fromStdString(w.error().message));
    m_pendingWindow.clear();
  }
  if (m_pendingCursor)
    setCursor(std::exchange(m_pendingCursor, std::nullopt));
  emit sliceChanged(-1);
  configs = Session::settingsForNewScan(configs, result, m_pendingSurfaces);
  m_pendingSurfaces.reset();
  // The clipping was in the previous scan's space: none, or the command line's.
  for (ViewConfig &c : configs)
    c.clipping = m_pendingClipping;
  m_pendingClipping = {};
  // Choices too large for this GPU or memory were replaced before converting: say so.
  for (const QString &note : result.notes)
    emit notice(note);
  if (m_session.scan().samples) {
    const auto &d = m_session.scan().samples->dims;
    emit message(
        tr("Loaded %1: %2 × %3 × %4 samples, values %5 … %6")
            .arg(m_session.scan().name)
            .arg(d[0])
            .arg(d[1])
            .arg(d[2])
            .arg(QLocale().toString(static_cast<double>(m_session.scan().stats->minimum)))
            .arg(QLocale().toString(static_cast<double>(m_session.scan().stats->maximum))));
  }
  emit scanAdopted();
  return configs;
}

void WorkstationModel::onPreview(const ConversionResult &preview) {
  if (preview.request.tag == Refilter) {
    onStreamPreview(preview);
    return;
  }
  // Only a new scan's, and not once the user has cancelled it.
  if (preview.request.tag != NewScan || m_previewAdopted || m_converter.cancelling())
    return;
  for (const QString &w : preview.warnings)
    emit message(tr("Warning: %1").arg(w));
  std::vector<ViewConfig> configs = adoptNewScan(preview);
  m_previewAdopted = true;
  // The placeholders (no brick converted) go to the views, not to the cache.
  std::map<QString, std::shared_ptr<const btv::BTVolume>> placeholders;
  for (std::size_t i = 0; i < preview.volumes.size(); ++i)
    placeholders[preview.request.choices[i].id()] = preview.volumes[i];
  // Their bricks are drawn as they convert, slab by slab, over the preview (attached first:
  // the views' first frames of the placeholders find their streams).
  attachStreams(preview);
  m_beforeStream.assign(kMaxViews, std::nullopt);
  assignVolumes(true, &configs, placeholders);
  emit activeConfigChanged();
  emit message(
      preview.streams.empty()
          ? tr("Showing the preview of %1 while its bricks are converted")
                .arg(m_session.scan().name)
          : tr("Showing the preview of %1, and its exact surfaces as its bricks are converted")
                .arg(m_session.scan().name));
}

void WorkstationModel::onStreamPreview(const ConversionResult &preview) {
  // Only a stream of the scan shown, not once the user has cancelled it.
  if (preview.streams.empty() || !m_pending.empty() || m_converter.cancelling() ||
      !m_session.isCurrent(preview))
    return;
  std::map<QString, std::shared_ptr<const btv::BTVolume>> placeholders;
  for (std::size_t i = 0; i < preview.volumes.size() && i < preview.streams.size(); ++i)
    placeholders[preview.request.choices[i].id()] = preview.volumes[i];
  // What the views of those filters show now, exactly, comes back if the conversion does not
  // finish (a volume of another filter keeps its own name).
  m_beforeStream.assign(kMaxViews, std::nullopt);
  for (int i = 0; i < m_session.layout(); ++i)
    if (placeholders.count(FilterChoice(config(i).choice).id()) != 0 &&
        content(i).scanId == m_session.scan().id)
      m_beforeStream[static_cast<std::size_t>(i)] = content(i);
  // Attached first: the views' first frames of the placeholders find their streams.
  attachStreams(preview);
  assignVolumes(false, nullptr, placeholders);
}

void WorkstationModel::attachStreams(const ConversionResult &preview) {
  m_pending.clear();
  for (std::size_t i = 0; i < preview.volumes.size() && i < preview.request.choices.size(); ++i) {
    const auto stream = i < preview.streams.size() ? preview.streams[i] : nullptr;
    m_pending.push_back(
        PendingVolume{preview.request.choices[i].id(), stream, preview.volumes[i],
                      stream ? PendingVolume::State::Streaming : PendingVolume::State::Preview});
    if (m_renderer)
      m_renderer->attachStream(preview.volumes[i], stream); // none: drawn as the preview
  }
}

ViewContent WorkstationModel::waitingContent(const FilterChoice &choice) const {
  ViewContent waiting;
  waiting.scanId = m_session.scan().id;
  waiting.scanName = m_session.scan().name;
  waiting.choice = choice;
  return waiting;
}

void WorkstationModel::endStreams(const ConversionResult &result) {
  const bool refilter = result.request.tag == Refilter;
  for (std::size_t i = 0; i < m_pending.size(); ++i) {
    PendingVolume &p = m_pending[i];
    const std::shared_ptr<const btv::BTVolume> finished =
        result.ok() && i < result.volumes.size() ? result.volumes[i] : nullptr;
    p.state = finished ? PendingVolume::State::Finished : PendingVolume::State::Abandoned;
    if (!p.stream)
      continue; // drawn as the preview only: the finished volume is new content (assignVolumes)
    if (m_renderer)
      m_renderer->endStream(p.stream, finished);
    // Every view still on the placeholder, whatever filter it asks for now: the finished
    // volume as the same content, or (a refilter or extension that did not finish) exactly
    // what it showed before; a new scan's stays as its preview.
    for (int k = 0; k < kMaxViews; ++k) {
      if (content(k).volume != p.placeholder)
        continue;
      if (finished) {
        ViewContent c = content(k);
        c.volume = finished;
        showContent(k, std::move(c), config(k), false, true);
      } else if (refilter) {
        const std::optional<ViewContent> &before = m_beforeStream[static_cast<std::size_t>(k)];
        showContent(k, before ? *before : waitingContent(content(k).choice), config(k), false);
      }
    }
  }
  m_pending.clear();
  m_beforeStream.assign(kMaxViews, std::nullopt);
}

void WorkstationModel::onFinished(const ConversionResult &result) {
  // The scan of a new scan's preview is already the session's: this is its exact volumes.
  const bool adopted = m_previewAdopted && result.request.tag == NewScan;
  m_previewAdopted = false;
  // The finished volumes take over the uploads their bricks streamed to (before the views ask
  // for frames of them); a cancelled or failed conversion's go.
  if (adopted || result.request.tag == Refilter)
    endStreams(result);
  if (!adopted)
    for (const QString &w : result.warnings)
      emit message(tr("Warning: %1").arg(w));
  if (!result.ok()) {
    if (result.cancelled && adopted)
      emit message(tr("Cancelled; %1 shows its preview, without the exact image (any change of "
                      "an isovalue or the filter converts it)")
                       .arg(m_session.scan().name));
    else if (result.cancelled)
      emit message(tr("Cancelled; the views are unchanged."));
    else
      emit errorRaised(result.error);
    if (!m_converter.busy())
      revertUnconverted();
    emit conversionEnded(false);
    return;
  }
  const bool newScan = result.request.tag == NewScan && !adopted;
  // A refilter of a scan that is no longer the one named goes into the cache only.
  const bool current = newScan || m_session.isCurrent(result);
  std::vector<ViewConfig> configs(kMaxViews);
  for (int i = 0; i < kMaxViews; ++i)
    configs[static_cast<std::size_t>(i)] = config(i);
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
      emit message(tr("Converted with %1 on demand: %2 of %3 bricks, %4 MiB of weights (%5)")
                       .arg(result.request.choices[i].id())
                       .arg(v->coverage->converted)
                       .arg(v->coverage->present->size())
                       .arg(mib, precision));
      if (v->coverage->evicted > 0)
        emit message(
            tr("Dropped %1 bricks, the least recently used, to stay within the memory budget")
                .arg(v->coverage->evicted));
    } else {
      emit message(tr("Converted with %1: %2 MiB of weights (%3)")
                       .arg(result.request.choices[i].id(), mib, precision));
    }
  }
  assignVolumes(newScan, &configs, converted);
  if (newScan) {
    btv::returnFreedMemory(); // the previous scan's samples and volumes
    emit activeConfigChanged();
  }
  requestMissing();
  emit conversionEnded(true);
}

void WorkstationModel::assignVolumes(
    bool resetCameras, const std::vector<ViewConfig> *configs,
    const std::map<QString, std::shared_ptr<const btv::BTVolume>> &converted) {
  const SessionScan &scan = m_session.scan();
  for (int i = 0; i < kMaxViews; ++i) {
    const ViewConfig c = configs ? (*configs)[static_cast<std::size_t>(i)] : config(i);
    const ViewContent &now = content(i);
    const bool shown = i < m_session.layout();
    // A conversion just made is used directly: the cache may already have evicted it.
    // While its bricks stream, the placeholder of a filter is its views' volume.
    std::shared_ptr<const btv::BTVolume> vol;
    const QString id = FilterChoice(c.choice).id();
    if (auto it = converted.find(id); it != converted.end())
      vol = it->second;
    else if (auto p = std::find_if(m_pending.begin(), m_pending.end(),
                                   [&](const PendingVolume &x) { return x.choice == id; });
             p != m_pending.end())
      vol = p->placeholder;
    else
      vol = m_session.volume(c.choice);
    if (vol && shown) {
      if (vol != now.volume || now.scanId != scan.id || !(c == config(i)) || resetCameras)
        showContent(i, ViewContent{vol, scan.samples, scan.id, scan.name, c.choice}, c,
                    resetCameras || now.scanId != scan.id);
    } else if (now.scanId != scan.id) {
      // This view shows (or held) another scan: it never stays up under this scan's name.
      // Hidden views drop it; shown again, they start as copies of the first view.
      showContent(i, shown ? waitingContent(c.choice) : ViewContent{}, c, false);
    } else if (configs) {
      setConfig(i, c);
    }
  }
  emit captionsChanged();
}

void WorkstationModel::requestMissing() {
  if (m_converter.busy() || (!m_session.scan().samples && !m_session.scan().source.isBtv()))
    return;
  std::optional<ConversionRequest> r = m_session.missingConversion(budgets());
  if (!r)
    return;
  if (r->base) {
    emit message(tr("Converting the bricks for the isovalues %1").arg([&] {
      QStringList values;
      for (float iso : r->isovalues)
        values << QLocale().toString(static_cast<double>(iso));
      return values.join(QStringLiteral(", "));
    }()));
  } else if (!m_session.scan().samples) {
    emit errorRaised(tr("%1 holds a volume that is already converted; open the original scan "
                        "to use another filter.")
                         .arg(m_session.scan().source.path));
    revertUnconverted();
    return;
  }
  // Streamed, the slabs nearest the camera of a view that shows them convert first: the active
  // view's, or the first showing one of the filters.
  for (int k = -1; k < m_session.layout() && !r->streamCamera; ++k) {
    const int index = k < 0 ? m_session.active() : k;
    if (std::find(r->choices.begin(), r->choices.end(), config(index).choice) != r->choices.end())
      r->streamCamera = m_session.view(index).camera;
  }
  m_converter.start(std::move(*r));
}

void WorkstationModel::revertUnconverted() {
  for (int i = 0; i < kMaxViews; ++i) {
    ViewConfig c = config(i);
    if (const std::optional<FilterChoice> shownWith = m_session.shownChoice(i);
        shownWith && !(c.choice == *shownWith) && !m_session.volume(c.choice)) {
      c.choice = *shownWith;
      setConfig(i, c);
    }
  }
  emit activeConfigChanged();
  emit captionsChanged();
}

// --- views ----------------------------------------------------------------------------------

void WorkstationModel::setConfig(int index, const ViewConfig &asked, bool interacting) {
  btv::ViewState &state = m_session.viewState(index);
  // The cut faces show the scan's values under the slices' window, whatever the edit held.
  ViewConfig c = asked;
  if (c.clipping.caps) {
    c.clipping.capWidth = m_window.width;
    c.clipping.capLevel = m_window.level;
  }
  if (c == state.settings)
    return;
  ViewChange change;
  change.kindChanged = c.marchingCubes != state.settings.marchingCubes;
  change.interacting = interacting;
  state.settings = c;
  emit viewChanged(index, change);
}

void WorkstationModel::applyConfig(int index, const ViewConfig &c) {
  setConfig(index, c);
  if (index == m_session.active())
    emit activeConfigChanged();
  assignVolumes(false, nullptr, {});
  requestMissing();
}

void WorkstationModel::editConfig(int index, const ViewConfig &c) {
  if (c == config(index))
    return;
  m_undo.push(new ConfigCommand(*this, index, config(index), c));
}

void WorkstationModel::setClipping(const btv::Clipping &clipping, bool interacting) {
  for (int i = 0; i < m_session.layout(); ++i) {
    ViewConfig c = config(i);
    c.clipping = clipping;
    setConfig(i, c, interacting);
  }
}

void WorkstationModel::editClipping(btv::Clipping before, btv::Clipping after) {
  // (By value: either may be a reference to the clipping this changes.) One step from where
  // the edit started (a drag's steps were not undoable) to `after`. The views are not taken
  // back to `before` on the way: where a drag left them at `after`, no frame is drawn again.
  if (before == after)
    return;
  m_undo.beginMacro(tr("clipping"));
  for (int i = 0; i < m_session.layout(); ++i) {
    ViewConfig from = config(i), to = config(i);
    from.clipping = before;
    to.clipping = after;
    m_undo.push(new ConfigCommand(*this, i, from, to));
  }
  m_undo.endMacro();
}

void WorkstationModel::showContent(int index, ViewContent next, const ViewConfig &c,
                                   bool resetCamera, bool continues) {
  const ViewChange change = assignContent(m_session.content(index), m_session.viewState(index),
                                          std::move(next), c, resetCamera, continues);
  emit viewChanged(index, change);
}

void WorkstationModel::setCamera(int index, const btv::Camera &camera, bool interacting) {
  m_session.viewState(index).camera = camera;
  ViewChange change;
  change.camera = true;
  change.interacting = interacting;
  emit viewChanged(index, change);
}

void WorkstationModel::cameraEdited(int index) {
  if (!m_session.linked())
    return;
  const btv::Camera camera = m_session.view(index).camera;
  for (int i = 0; i < m_session.layout(); ++i)
    if (i != index)
      setCamera(i, camera, true); // linked views follow a drag at the same reduced resolution
}

// --- layout ---------------------------------------------------------------------------------

void WorkstationModel::setViewLayout(const Layout &layout) {
  const int n = layout.volumeViews();
  const bool changed = !(m_viewLayout == layout);
  m_viewLayout = layout;
  const int before = m_session.layout();
  const bool activeHidden = m_session.active() >= n;
  m_session.setLayout(n);
  for (int i = before; i < n; ++i) {
    // A view shown for the first time starts as a copy of the first one.
    if (content(i).volume)
      continue;
    if (!m_restored[static_cast<std::size_t>(i)]) {
      setConfig(i, config(0));
    } else {
      // The restored filter and lighting, with the first view's isovalues for this scan.
      ViewConfig c = config(i);
      c.surfaces = config(0).surfaces;
      setConfig(i, c);
    }
    setCamera(i, m_session.view(0).camera);
  }
  if (activeHidden)
    setActive(0);
  assignVolumes(false, nullptr, {});
  for (int i = before; i < n; ++i)
    if (content(0).volume)
      setCamera(i, m_session.view(0).camera);
  requestMissing();
  if (changed)
    emit layoutChanged();
}

void WorkstationModel::setActive(int index) {
  m_session.setActive(index);
  emit activeChanged();
}

void WorkstationModel::setLinked(bool linked) {
  m_session.setLinked(linked);
  emit linkingChanged();
  if (linked)
    cameraEdited(m_session.active());
}

void WorkstationModel::setCursor(const std::optional<Eigen::Vector3d> &patient) {
  m_cursor = patient;
  if (patient && m_session.scan().samples) {
    const btv::ScalarVolume &scan = *m_session.scan().samples;
    for (SliceViewState &s : m_slices)
      s.index = btv::SliceGeometry::through(scan.dims, scan.placement, s.axis, *patient).index;
  }
  emit cursorChanged();
  emit sliceChanged(-1);
}

// --- measurements ---------------------------------------------------------------------------

void WorkstationModel::setMeasureTool(MeasureTool tool) {
  m_tool = tool;
  m_pending3.clear();
  emit measurementsChanged();
  emit sliceChanged(-1);
}

void WorkstationModel::addMeasurePoint(const Eigen::Vector3d &patient) {
  if (m_tool == MeasureTool::None)
    return;
  m_pending3.push_back(patient);
  const std::size_t needed = m_tool == MeasureTool::Angle ? 3 : 2;
  if (m_pending3.size() < needed) {
    emit measurementsChanged();
    emit sliceChanged(-1);
    return;
  }
  Measurement m{std::exchange(m_pending3, {})};
  std::vector<Measurement> after = m_measurements;
  after.push_back(m);
  m_undo.push(new MeasurementCommand(*this, m_measurements, after,
                                     m.isAngle() ? tr("angle %1").arg(m.text())
                                                 : tr("distance %1").arg(m.text())));
}

void WorkstationModel::removeMeasurement(int index) {
  if (index < 0 || index >= static_cast<int>(m_measurements.size()))
    return;
  std::vector<Measurement> after = m_measurements;
  after.erase(after.begin() + index);
  m_undo.push(new MeasurementCommand(
      *this, m_measurements, after,
      tr("remove %1").arg(m_measurements[static_cast<std::size_t>(index)].text())));
}

void WorkstationModel::setMeasurements(std::vector<Measurement> list) {
  m_measurements = std::move(list);
  emit measurementsChanged();
  emit sliceChanged(-1);
}

// --- slice views ----------------------------------------------------------------------------

void WorkstationModel::setSlice(int view, const SliceViewState &state) {
  SliceViewState &s = m_slices.at(static_cast<std::size_t>(view));
  SliceViewState next = state;
  next.axis = s.axis;
  if (s == next)
    return;
  s = next;
  emit sliceChanged(-1); // the others draw its plane
}

void WorkstationModel::scrollSlice(int view, int steps) {
  if (!m_session.scan().samples)
    return;
  SliceViewState s = slice(view);
  const btv::SliceGeometry g = sliceGeometry(*m_session.scan().samples, s);
  s.index = std::clamp(g.index + steps, 0, g.count - 1);
  setSlice(view, s);
}

void WorkstationModel::setSliceReconstruction(int view, bool reconstruction) {
  SliceViewState s = slice(view);
  s.reconstruction = reconstruction;
  setSlice(view, s);
}

void WorkstationModel::setWindow(const btv::Window &window) {
  if (window.width == m_window.width && window.level == m_window.level)
    return;
  m_window = window;
  emit sliceChanged(-1);
  // The cut faces follow the window.
  for (int i = 0; i < kMaxViews; ++i)
    if (config(i).clipping.caps)
      setConfig(i, config(i));
}

void WorkstationModel::editWindow(const btv::Window &before, const btv::Window &after) {
  if (before.width == after.width && before.level == after.level)
    return;
  m_undo.push(new WindowCommand(*this, before, after));
}

SliceScene WorkstationModel::sliceScene(int view) const {
  const btv::SliceAxis axis = slice(view).axis;
  SliceScene scene;
  scene.scan = m_session.scan().samples;
  const ViewContent &c = content(0);
  // A placeholder's bricks are written while it streams: its slices wait for the volume.
  const bool streaming =
      std::any_of(m_pending.begin(), m_pending.end(),
                  [&](const PendingVolume &p) { return p.placeholder == c.volume; });
  // On demand, its contours follow the converted bricks only (btv::contours).
  if (c.volume && c.scanId == m_session.scan().id && !streaming)
    scene.volume = c.volume;
  for (const Surface &s : config(0).surfaces)
    if (s.visible && s.opacity > 0.0f)
      scene.surfaces.push_back(s);
  scene.window = m_window;
  scene.cursor = m_cursor;
  scene.cropBox = config(0).clipping.box;
  scene.measurements = m_measurements;
  if (!m_pending3.empty())
    scene.measurements.push_back(Measurement{m_pending3});
  scene.color = sliceViewColor(view);
  for (int i = 0; i < sliceViews(); ++i)
    if (slice(i).axis != axis && showsSliceView(i))
      scene.planes.push_back(SlicePlane{
          slice(i).axis,
          m_session.scan().samples ? sliceGeometry(*m_session.scan().samples, slice(i)).index : 0,
          sliceViewColor(i)});
  return scene;
}

std::vector<PlaneOutline> WorkstationModel::slicePlaneOutlines() const {
  const auto &scan = m_session.scan().samples;
  if (!slicesShown() || !scan)
    return {};
  return planeOutlines(scan->dims, scan->placement,
                       shownSlicePlanes(*scan, m_viewLayout, m_slices));
}

} // namespace btview
