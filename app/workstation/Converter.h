#pragma once
/// @file Converter.h
/// @brief Loads scans and convolves them with library filters on a worker thread, with progress,
/// an ETA and cancellation.

#include "FilterChoice.h"
#include "ScanStats.h"
#include "Threads.h"

#include "core/BTVolume.h"
#include "core/Progress.h"
#include "core/ScalarVolume.h"
#include "io/Dicom.h"
#include "io/LoadScan.h"
#include "scene/BrickStream.h"
#include "scene/Planner.h"
#include "scene/ViewState.h"

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

namespace btview {

/// @brief Where a scan comes from: a path and how to read it.
struct ScanSource {
  QString path;
  btv::LoadOptions load;
  /// The DICOM series as the folder search found it: loaded directly, without searching the
  /// folder again (its slice count also makes the reading progress exact).
  std::shared_ptr<const btv::DicomSeries> series;
  /// Identifies the source in the volume cache: the path plus series or raw description.
  [[nodiscard]] QString id() const;
  /// True for `.btv` files, which hold an already converted volume.
  [[nodiscard]] bool isBtv() const;
};

/// @brief One unit of background work: optionally load a scan, then convert it with each choice.
struct ConversionRequest {
  ScanSource source;
  std::shared_ptr<const btv::ScalarVolume> scan; ///< null: load `source` first
  /// With `scan` null: the whole scan in memory, cropped here to `source.load.crop` (or taken as
  /// it is without one) instead of reading the file again.
  std::shared_ptr<const btv::ScalarVolume> uncropped;
  std::shared_ptr<const ScanStats> stats; ///< kept with `scan`; computed when loading
  std::vector<FilterChoice> choices;
  int tag = 0; ///< the caller's note of what the request is for
  /// The most weight bytes the GPU holds in one upload (0: unknown, not checked).
  std::uint64_t gpuBytes = 0;
  /// A choice that would not fit the GPU or the memory is replaced by the finest partition that
  /// does (a new scan's defaults); otherwise such a request fails before converting.
  bool adaptChoices = false;
  /// The hidden views' choices: planned like `choices` (their replacements are reported in
  /// `substitutions`), not converted. Converting them waits until a view shows them.
  std::vector<FilterChoice> planOnly;
  /// The isosurfaces to convert a scan on demand for when it is too large to convert whole
  /// (empty: a new scan's skin-over-bone preset).
  std::vector<float> isovalues;
  /// An earlier on-demand conversion of the scan with the one choice: its bricks are kept and
  /// only those the new `isovalues` need are converted.
  std::shared_ptr<const btv::BTVolume> base;
  /// The most bytes of converted bricks an on-demand volume holds (0: no limit): extending
  /// `base` beyond it drops its least recently needed bricks (Pipeline::Options).
  std::uint64_t brickBudgetBytes = 0;
  /// The most memory the process holds while it converts on demand (0: no limit; Pipeline::
  /// Options::memoryBudgetBytes): the converted bricks get what the scan, the volumes and
  /// everything else held then leave.
  std::uint64_t memoryBudgetBytes = 0;
  /// The GPU's buffers live in this process's memory (software OpenGL): an on-demand
  /// conversion leaves room in the memory budget for its active set's upload too.
  bool gpuInProcessMemory = false;
  /// Who draws the volumes: the GL backend's upload must fit `gpuBytes`; the CPU ray caster
  /// reads them in memory, where the planner keeps the asked partition wherever it fits.
  btv::RenderBackend backend = btv::RenderBackend::Gl;
  /// A conversion on demand hands its placeholders to the views while its bricks convert: once
  /// the scan is read and planned, Converter::previewReady carries it with placeholder volumes
  /// (their geometry, no bricks), which the views draw as the flying-edges preview (a new scan),
  /// or with the bricks streamed to them (`streamBricks`; an extension of `base` too: its kept
  /// bricks stream with the new ones).
  bool previewFirst = false;
  /// With `previewFirst`: the placeholders' bricks go to the views slab by slab as they convert
  /// (ConversionResult::streams).
  bool streamBricks = false;
  /// With `streamBricks`: the camera home of the view that shows the stream (the active one).
  /// The slabs nearest it convert first (Pipeline::Options::fromTheEnd when it looks down z);
  /// every choice's stream follows that one view, the others' being drawn as they arrive too.
  btv::CameraHome streamFrom;
  /// The camera of that view where the scan is shown already (an isovalue change, another
  /// filter): used instead of `streamFrom`.
  std::optional<btv::Camera> streamCamera;
};

/// @brief What came of a request. On success `volumes` is parallel to `request.choices` (a `.btv`
/// source changes the choice to the file's own).
struct ConversionResult {
  ConversionRequest request;
  std::shared_ptr<const btv::ScalarVolume> scan;
  /// The whole scan `scan` was cropped from (null when it is not cropped): a later crop starts
  /// from it.
  std::shared_ptr<const btv::ScalarVolume> uncropped;
  std::shared_ptr<const ScanStats> stats;
  std::vector<std::shared_ptr<const btv::BTVolume>> volumes;
  /// Parallel to `volumes` for a request with `previewFirst`: the stream of each placeholder's
  /// bricks, converted slab by slab (null where none). The preview carries them so that the
  /// views draw the bricks as they arrive; the result carries them so that the finished volumes
  /// take over the streamed uploads (RenderWorker::endStream).
  std::vector<std::shared_ptr<btv::BrickStream>> streams;
  QStringList warnings;
  /// Choices replaced because they would not fit: (asked, used); `notes` says why.
  std::vector<std::pair<FilterChoice, FilterChoice>> substitutions;
  QStringList notes;
  QString error;
  bool cancelled = false;
  [[nodiscard]] bool ok() const { return error.isEmpty() && !cancelled; }
};

/// @brief Runs ConversionRequests one at a time on Qt's global thread pool. The engine's
/// convolution is parallel itself, so running two at once would only compete for cores. Starting
/// a request while one runs cancels the running one; the new one starts as soon as the old one
/// has stopped. Progress arrives on the GUI thread through queued calls.
///
/// Usage:
/// @code
///   connect(&converter, &Converter::progress, bar, [&](double f, double eta) { ... });
///   connect(&converter, &Converter::finished, this, &Window::onConverted);
///   converter.start(request);
///   ...
///   converter.cancel();
/// @endcode
class Converter : public QObject {
  Q_OBJECT

public:
  explicit Converter(QObject *parent = nullptr);
  /// Cancels and waits, so that no worker outlives its owner.
  ~Converter() override;

  void start(ConversionRequest request);
  /// Cancels the running request (and drops a pending one). `finished` follows with `cancelled`.
  void cancel();
  [[nodiscard]] bool busy() const { return m_watcher.isRunning() || m_pending.has_value(); }
  /// Whether the running request has been cancelled (its result is still to come).
  [[nodiscard]] bool cancelling() const { return m_token && m_token->cancelled(); }
  /// Blocks until the running request has returned (used on close).
  void waitForWorker();

signals:
  /// "Opening NAME…" (reading a scan) or "Converting NAME…" (a scan already in memory).
  void started(const QString &description);
  /// Fraction 0..1 of the whole request; `stage` says what runs now with its own count (slices
  /// read, rows converted). `etaSeconds` is negative while it cannot be estimated: it is given
  /// only for the convolution, whose rows take equal time, once a few seconds of it have run.
  void progress(double fraction, double etaSeconds, const QString &stage);
  void finished(const btview::ConversionResult &result);
  /// Before the bricks of an on-demand request with `previewFirst` are convolved: the result as
  /// it will be (scan, statistics, choices, notes), its volumes placeholders with no brick
  /// converted. `finished` follows with the real volumes (or the error, or the cancel).
  void previewReady(const btview::ConversionResult &preview);

private:
  void launch(ConversionRequest request);
  void onWorkerFinished();
  using Report = std::function<void(double fraction, const QString &stage, double eta)>;
  using Preview = std::function<void(ConversionResult preview)>;
  static ConversionResult run(ConversionRequest request, const btv::CancelToken *token,
                              const Report &report, const Preview &preview);

  QFutureWatcher<ConversionResult> m_watcher;
  std::unique_ptr<btv::CancelToken> m_token;
  std::optional<ConversionRequest> m_pending;
  QElapsedTimer m_clock;
  threads::Mailbox m_inbox; ///< progress from the worker
};

} // namespace btview

Q_DECLARE_METATYPE(btview::ConversionResult)
