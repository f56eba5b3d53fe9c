#pragma once
/// @file WorkstationModel.h
/// @brief The workstation's model, with no widget: the session it shows, the conversions and
/// the volumes they stream, the layout, the camera linking, the cursor and the undo stack of
/// the user's edits. The window's widgets show it and send it the user's edits; it tells them
/// through signals what changed.

#include "Converter.h"
#include "Layout.h"
#include "Measurement.h"
#include "RenderWorker.h"
#include "SceneOverlay.h"
#include "Session.h"
#include "SliceRender.h"
#include "ViewConfig.h"

#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <QUndoStack>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace btview {

/// @brief What changed in one view of the session (WorkstationModel::viewChanged): what the
/// widget that draws it must do.
struct ViewChange {
  bool content = false; ///< its content was replaced (else its settings or camera)
  /// The content names something else than before (another scan, filter or volume): nothing of
  /// the frame on screen stays.
  bool other = false;
  bool first = false;       ///< the view had no volume before
  bool resetCamera = false; ///< frame the content from the current standard view
  /// The volume is the finished one of the placeholder shown (ViewWidget::setContent).
  bool continues = false;
  bool kindChanged = false; ///< the marching-cubes reference was switched on or off
  bool camera = false;      ///< the camera was replaced
  bool interacting = false; ///< a linked view follows a drag: reduced-resolution frames
};

/// Makes `next` with `config` what `content` and `state` hold, and says what changed: the one
/// rule of "another content" (ViewWidget::setContent, WorkstationModel::assignVolumes).
ViewChange assignContent(ViewContent &content, btv::ViewState &state, ViewContent next,
                         const ViewConfig &config, bool resetCamera, bool continues);

/// @brief A volume the running conversion makes: the placeholder the views of its filter show
/// meanwhile, and the stream of its bricks on their way to them.
struct PendingVolume {
  enum class State {
    Preview,   ///< drawn as the scan's preview until it is converted (no stream)
    Streaming, ///< its bricks are drawn as they convert, over the preview
    Finished,  ///< the finished volume took its views and upload over
    Abandoned, ///< cancelled or failed: its views went back to what they showed
  };
  QString choice; ///< FilterChoice::id of its filter
  std::shared_ptr<btv::BrickStream> stream;
  std::shared_ptr<const btv::BTVolume> placeholder;
  State state = State::Preview;
};

/// @brief The workstation: session, conversions, layout, linking, cursor and undo.
///
/// Every edit of a view's settings by the user goes through editConfig() as a command on
/// undoStack(); the programme's own changes (a new scan's settings, a plan's replacement) use
/// applyConfig() and are not undone.
///
/// Usage:
/// @code
///   WorkstationModel model(renderWorker);
///   QObject::connect(&model, &WorkstationModel::viewChanged, [&](int i, const ViewChange &c) {
///     views[i]->apply(c);
///   });
///   model.openScan(source, nullptr, "chest");      // converts in the background
///   model.editConfig(0, withNewIsovalue);            // undoable
///   model.undoStack().undo();
/// @endcode
class WorkstationModel : public QObject {
  Q_OBJECT

public:
  static constexpr int kMaxViews = Session::kMaxViews;

  /// `renderer` draws the views (the streams are attached to it); it must outlive the model.
  explicit WorkstationModel(RenderWorker *renderer, QObject *parent = nullptr);
  ~WorkstationModel() override;

  [[nodiscard]] Session &session() { return m_session; }
  [[nodiscard]] const Session &session() const { return m_session; }
  [[nodiscard]] Converter &converter() { return m_converter; }
  [[nodiscard]] const Converter &converter() const { return m_converter; }
  [[nodiscard]] QUndoStack &undoStack() { return m_undo; }
  /// The running conversion's volumes, in the order of its filters (empty: none streams).
  [[nodiscard]] const std::vector<PendingVolume> &pending() const { return m_pending; }

  // --- budgets ---
  void setGpuBudget(std::uint64_t bytes) { m_gpuBudget = bytes; }
  void setBrickBudget(std::uint64_t bytes) { m_brickBudget = bytes; }
  [[nodiscard]] std::uint64_t brickBudget() const { return m_brickBudget; }
  void setMemoryBudget(std::uint64_t bytes) { m_memoryBudget = bytes; }
  [[nodiscard]] std::uint64_t memoryBudget() const { return m_memoryBudget; }
  void setStreamBricks(std::optional<bool> on) { m_streamBricks = on; }
  /// The weight bytes conversions are planned for: the budget, within what the driver allows.
  [[nodiscard]] std::uint64_t gpuPlanningBytes() const;
  /// The limits the next conversion is planned within.
  [[nodiscard]] ConversionBudgets budgets() const;

  // --- scans ---
  /// Loads and converts `source` (or `inMemory`, cropped to its crop) for every shown view, in
  /// the background; `name` is shown for it (empty: the file's name).
  void openScan(const ScanSource &source, std::shared_ptr<const btv::ScalarVolume> inMemory,
                const QString &name = {});
  /// The orientation given to scans whose files give none (btv::LoadOptions::orientation, such
  /// as "LPI"; empty: L, P, S), for every scan opened from now on.
  void setAssumedOrientation(const std::string &letters) { m_assumedOrientation = letters; }
  [[nodiscard]] const std::string &assumedOrientation() const { return m_assumedOrientation; }
  /// The cursor (--cursor) and the slices' window (--window: W/L or a preset's name) of the
  /// next scan.
  void setPendingView(std::optional<Eigen::Vector3d> cursor, const QString &window) {
    m_pendingCursor = cursor;
    m_pendingWindow = window;
  }
  /// The clipping of the next scan's views (--clip-box, --clip-plane; a new scan's views
  /// otherwise keep nothing of the previous one's).
  void setPendingClipping(const btv::Clipping &clipping) { m_pendingClipping = clipping; }
  /// Isosurfaces (--iso) for the next scan instead of the preset's.
  void setPendingSurfaces(std::optional<std::vector<Surface>> surfaces) {
    m_pendingSurfaces = std::move(surfaces);
  }
  [[nodiscard]] const std::optional<std::vector<Surface>> &pendingSurfaces() const {
    return m_pendingSurfaces;
  }
  /// Converts what the shown views lack (Session::missingConversion), unless a conversion runs.
  void requestMissing();

  // --- views ---
  [[nodiscard]] const ViewConfig &config(int index) const { return m_session.view(index).settings; }
  [[nodiscard]] const ViewContent &content(int index) const { return m_session.content(index); }
  /// Replaces view `index`'s settings as the programme does (not undoable), without converting;
  /// `interacting`: a step of a drag, drawn at the drag's reduced resolution.
  void setConfig(int index, const ViewConfig &config, bool interacting = false);
  /// View `index`'s settings, then the volumes the shown views lack (converting in the
  /// background); not undoable.
  void applyConfig(int index, const ViewConfig &config);
  /// The user's edit of view `index`'s settings: an undoable command (applyConfig). The steps
  /// of one isovalue's drag merge into one.
  void editConfig(int index, const ViewConfig &config);
  /// The clipping of the shown views (view 0's; they share one, as one look at the scan).
  [[nodiscard]] const btv::Clipping &clipping() const { return config(0).clipping; }
  /// Every shown view's clipping, not undoable; `interacting`: a step of a drag (the crop box's
  /// handles, the clip plane's slider), drawn at the drag's reduced resolution.
  void setClipping(const btv::Clipping &clipping, bool interacting = false);
  /// The user's change of the shown views' clipping from `before`: one undoable step for all of
  /// them ("clipping").
  void editClipping(btv::Clipping before, btv::Clipping after);
  /// Shows `content` with `config` in view `index` (ViewWidget::setContent).
  void showContent(int index, ViewContent content, const ViewConfig &config, bool resetCamera,
                   bool continues = false);
  /// Replaces view `index`'s camera.
  void setCamera(int index, const btv::Camera &camera, bool interacting = false);
  /// View `index`'s camera was moved by the user: the linked views follow.
  void cameraEdited(int index);

  // --- layout ---
  /// The 3D views shown: views 0 .. layout() - 1.
  [[nodiscard]] int layout() const { return m_session.layout(); }
  /// The layout: its views of mixed kinds, 3D and slices, in their grid (Layout.h).
  [[nodiscard]] const Layout &viewLayout() const { return m_viewLayout; }
  /// Shows `layout`: its 3D views (a view shown for the first time starts as a copy of the
  /// first one, its restored settings excepted, and the shown views get their volumes) and its
  /// slice views.
  void setViewLayout(const Layout &layout);
  /// The 3D layout of 1, 2 or 4 views (volumeLayout).
  void setLayout(int views) { setViewLayout(volumeLayout(views)); }
  [[nodiscard]] int active() const { return m_session.active(); }
  void setActive(int index);
  [[nodiscard]] bool linked() const { return m_session.linked(); }
  void setLinked(bool linked);
  /// View `index`'s settings came from the saved settings: shown for the first time, it keeps
  /// them rather than copying the first view's.
  void setRestored(int index, bool restored) {
    m_restored.at(static_cast<std::size_t>(index)) = restored;
  }

  // --- slice views (the layouts with slices) ---
  /// Whether the layout shows a slice view.
  [[nodiscard]] bool slicesShown() const { return m_viewLayout.hasSlices(); }
  /// Whether the layout shows a slice view of `axis`.
  [[nodiscard]] bool showsSlice(btv::SliceAxis axis) const { return m_viewLayout.shows(axis); }
  /// Whether the layout shows slice view `view`.
  [[nodiscard]] bool showsSliceView(int view) const { return m_viewLayout.showsSliceView(view); }
  /// The slice views, kSliceViews of them, each of its axis (kSliceViewAxes): a layout shows
  /// some of them (LayoutView::index), two of one axis if it likes.
  [[nodiscard]] int sliceViews() const { return static_cast<int>(m_slices.size()); }
  [[nodiscard]] const SliceViewState &slice(int view) const {
    return m_slices.at(static_cast<std::size_t>(view));
  }
  /// Slice view `view`'s slice, framing and what it shows (its axis stays).
  void setSlice(int view, const SliceViewState &state);
  /// Moves slice view `view` by `steps` slices (within the scan).
  void scrollSlice(int view, int steps);
  /// Slice view `view` shows the BT reconstruction of the first 3D view's filter (or the
  /// scan's samples).
  void setSliceReconstruction(int view, bool reconstruction);
  /// The slice views' window (shared by the three): the scan's first preset until one is set.
  [[nodiscard]] const btv::Window &window() const { return m_window; }
  void setWindow(const btv::Window &window);
  /// The user's change of the window (a drag from `before`, or a preset): undoable.
  void editWindow(const btv::Window &before, const btv::Window &after);
  /// The windows the scan offers (btv::windowPresets), the default first.
  [[nodiscard]] const std::vector<btv::WindowPreset> &windowPresets() const { return m_presets; }
  /// What slice view `view` is drawn from: the scan, the first 3D view's volume (not while its
  /// bricks stream in) and isosurfaces, the window, the cursor and the planes of the other
  /// slice views the layout shows (those of another axis).
  [[nodiscard]] SliceScene sliceScene(int view) const;
  /// The shown slice views' planes where they cut the scan, for the 3D view (none in a layout
  /// without slices or without a scan's samples).
  [[nodiscard]] std::vector<PlaneOutline> slicePlaneOutlines() const;

  // --- measurements ---
  [[nodiscard]] const std::vector<Measurement> &measurements() const { return m_measurements; }
  /// What a pick adds to (a click on a surface or a slice); None: picks move the cursor only.
  void setMeasureTool(MeasureTool tool);
  [[nodiscard]] MeasureTool measureTool() const { return m_tool; }
  /// The points picked so far for the measurement being made.
  [[nodiscard]] const std::vector<Eigen::Vector3d> &measurePending() const { return m_pending3; }
  /// A pick for the tool: the measurement is added (undoably) once it has its points.
  void addMeasurePoint(const Eigen::Vector3d &patient);
  /// Removes measurement `index` (undoable).
  void removeMeasurement(int index);
  /// Replaces the list (a session's; not undoable).
  void setMeasurements(std::vector<Measurement> list);

  // --- cursor ---
  /// The cursor, in patient coordinates (LPS, mm); none before a pick or after a new scan.
  [[nodiscard]] const std::optional<Eigen::Vector3d> &cursor() const { return m_cursor; }
  /// Moves the cursor; the slice views jump to the slices through it.
  void setCursor(const std::optional<Eigen::Vector3d> &patient);

signals:
  /// View `index`'s content, settings or camera changed (already in the session).
  void viewChanged(int index, const btview::ViewChange &change);
  /// The views' filters or shown volumes changed: their captions may differ.
  void captionsChanged();
  /// The active view's settings changed (the panel shows them).
  void activeConfigChanged();
  void activeChanged();
  void linkingChanged();
  void cursorChanged();
  /// The layout changed (setViewLayout): which 3D and slice views it shows.
  void layoutChanged();
  /// The measurements, the pending points or the tool changed.
  void measurementsChanged();
  /// Slice view `view` changed (its plane, framing or what it shows), or what every slice view
  /// shows (-1).
  void sliceChanged(int view);
  /// A new scan became the session's (its name, statistics and warnings).
  void scanAdopted();
  /// For the log.
  void message(const QString &text);
  /// For the log and the status bar: a plan's replacement.
  void notice(const QString &text);
  /// An error for the user (dialog and log).
  void errorRaised(const QString &text);
  /// A background conversion ended; `ok` is false when it failed or was cancelled.
  void conversionEnded(bool ok);

private:
  void onPreview(const ConversionResult &preview);
  void onStreamPreview(const ConversionResult &preview);
  void onFinished(const ConversionResult &result);
  void attachStreams(const ConversionResult &preview);
  void endStreams(const ConversionResult &result);
  /// Makes `result`'s scan the session's; returns the views' new settings.
  std::vector<ViewConfig> adoptNewScan(const ConversionResult &result);
  /// Gives every shown view the volume of the current scan for its filter (`converted` first,
  /// then the pending volumes, then the cache) with its configuration (`configs`, or its own).
  /// A view left without one never keeps another scan's volume: it waits, naming the scan.
  void assignVolumes(bool resetCameras, const std::vector<ViewConfig> *configs,
                     const std::map<QString, std::shared_ptr<const btv::BTVolume>> &converted);
  /// Views whose new filter never arrived go back to the filter of the volume they show.
  void revertUnconverted();
  [[nodiscard]] ViewContent waitingContent(const FilterChoice &choice) const;

  RenderWorker *m_renderer;
  Session m_session;
  Converter m_converter;
  QUndoStack m_undo;
  std::vector<PendingVolume> m_pending;
  /// Per view, for a refilter or an extension while it streams: what it showed before.
  std::vector<std::optional<ViewContent>> m_beforeStream =
      std::vector<std::optional<ViewContent>>(kMaxViews);
  std::vector<bool> m_restored = std::vector<bool>(kMaxViews, false);
  std::optional<Eigen::Vector3d> m_cursor;
  std::vector<Measurement> m_measurements;
  std::vector<Eigen::Vector3d> m_pending3;
  MeasureTool m_tool = MeasureTool::None;
  Layout m_viewLayout = volumeLayout(1);
  std::vector<SliceViewState> m_slices = initialSliceViews();
  btv::Window m_window;
  std::vector<btv::WindowPreset> m_presets;
  std::optional<bool> m_streamBricks;
  std::uint64_t m_gpuBudget = 0, m_brickBudget = 0, m_memoryBudget = 0;
  bool m_previewAdopted = false;
  QString m_pendingName;
  std::string m_assumedOrientation;
  std::optional<Eigen::Vector3d> m_pendingCursor;
  QString m_pendingWindow;
  btv::Clipping m_pendingClipping;
  std::optional<std::vector<Surface>> m_pendingSurfaces;
};

} // namespace btview
