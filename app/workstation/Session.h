#pragma once
/// @file Session.h
/// @brief The workstation's model: the scan on screen and where it came from, its converted
/// volumes, the views and the layout. It holds no widget: MainWindow shows it, and each
/// ViewWidget draws one of its btv::ViewStates.

#include "Converter.h"
#include "ScanStats.h"
#include "ViewConfig.h"
#include "VolumeCache.h"

#include "core/ScalarVolume.h"
#include "render/Renderer.h"
#include "scene/ViewState.h"

#include <QString>
#include <QStringList>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

namespace btview {

/// @brief The scan the views show.
struct SessionScan {
  ScanSource source;                                  ///< where it was read from
  std::shared_ptr<const btv::ScalarVolume> samples;   ///< null for a .btv file
  std::shared_ptr<const btv::ScalarVolume> uncropped; ///< what `samples` was cropped from
  std::shared_ptr<const ScanStats> stats;
  QString name;         ///< shown in captions, the title and the frames ("chest (cropped to …)")
  QString baseName;     ///< the name without its crop
  QStringList warnings; ///< the import's warnings (tilt, uneven spacing, missing slices)
  /// Counts the scans loaded in this session: frames carry it (FrameIdentity), so that no
  /// frame of one scan can pass for another's.
  std::uint64_t id = 0;
};

/// @brief What a view shows, as the window names it: a scan's converted volume, the scan itself
/// (for the marching-cubes reference and the interactive preview), the scan's identity and the
/// filter the volume was converted with. It changes as one: a view never pairs one scan's name
/// with another scan's volume.
struct ViewContent {
  std::shared_ptr<const btv::BTVolume> volume;
  std::shared_ptr<const btv::ScalarVolume> scan;
  std::uint64_t scanId = 0;
  QString scanName;
  FilterChoice choice;
};

/// @brief What a ConversionRequest made by the session is for (its `tag`).
enum ConversionPurpose { NewScan = 1, Refilter = 2 };

/// @brief The limits a conversion is planned within.
struct ConversionBudgets {
  std::uint64_t gpuBytes = 0;   ///< the most weight bytes of one upload (0: not checked)
  std::uint64_t brickBytes = 0; ///< the most converted bricks of an on-demand volume (0: none)
  /// The most memory the process may hold while it converts on demand (0: no limit).
  std::uint64_t memoryBytes = 0;
  bool gpuInProcessMemory = false; ///< software OpenGL: the GPU's buffers are process memory
  bool streamBricks = false;       ///< ConversionRequest::streamBricks
  btv::RenderBackend backend = btv::RenderBackend::Gl; ///< ConversionRequest::backend
};

/// @brief Scan, volumes, views and layout of one workstation window.
///
/// Usage:
/// @code
///   Session s;
///   s.setScan(result, tr("chest"));           // a new identity; other scans' volumes go
///   if (auto v = s.volume(choice)) show(v);
///   s.setLayout(4);
///   s.setActive(3);
/// @endcode
class Session {
public:
  /// The 3D views a layout may show (views 0 .. kMaxViews - 1).
  static constexpr int kMaxViews = 4;

  [[nodiscard]] const SessionScan &scan() const { return m_scan; }
  /// Makes the loaded scan of `result` the session's, named `name`: a new scan id, and the
  /// cached volumes of every other source dropped.
  void setScan(const ConversionResult &result, const QString &name);
  /// The views' settings for the new scan of `result`, from their settings `views` now: each
  /// view's own filter again (not the previous scan's replacement), a `.btv` file's own, the
  /// plan's replacements for this scan, and new isosurfaces in four slots: `surfaces` (--iso)
  /// when given, else the preset skin over bone from the scan's statistics.
  static std::vector<ViewConfig>
  settingsForNewScan(std::vector<ViewConfig> views, const ConversionResult &result,
                     const std::optional<std::vector<Surface>> &surfaces);
  /// The conversion that opens `source` (`inMemory`: the whole scan already read, cropped to the
  /// source's crop instead of reading the file again): the shown views' filters as the user
  /// asked them (not a previous scan's replacements) converted, the hidden views' only planned,
  /// and a scan too large to convert whole converted on demand for `surfaces` (--iso; none: the
  /// preset's), its preview first.
  [[nodiscard]] ConversionRequest
  newScanRequest(const ScanSource &source, std::shared_ptr<const btv::ScalarVolume> inMemory,
                 const std::optional<std::vector<Surface>> &surfaces,
                 const ConversionBudgets &budgets) const;
  /// What the shown views still need converted: the filters no volume is converted with (a
  /// refilter, tag Refilter; on demand, for the isovalues of the views that wait for them), or
  /// else the bricks an on-demand volume lacks for a shown view's
  /// isovalues (an extension: `base` set, `isovalues` those of every shown view of the volume,
  /// so that under the brick budget none of them loses its surface). A volume a view shows of
  /// this scan with its filter counts even when the cache has let it go. Nothing when every
  /// shown view has what it draws.
  [[nodiscard]] std::optional<ConversionRequest>
  missingConversion(const ConversionBudgets &budgets);
  /// Whether `result` was made from the scan the session shows (a refilter of a scan that has
  /// since been replaced is not).
  [[nodiscard]] bool isCurrent(const ConversionResult &result) const;
  /// The scan's name without a crop (what a new crop is named after).
  [[nodiscard]] QString uncroppedName() const {
    return m_scan.baseName.isEmpty() ? m_scan.name : m_scan.baseName;
  }

  /// The converted volumes, per (source, filter), least recently used first out.
  [[nodiscard]] VolumeCache &volumes() { return m_cache; }
  [[nodiscard]] VolumeKey keyFor(const FilterChoice &choice) const {
    return VolumeKey{m_scan.source.id().toStdString(), choice};
  }
  [[nodiscard]] std::shared_ptr<const btv::BTVolume> volume(const FilterChoice &choice) {
    return m_cache.find(keyFor(choice));
  }

  /// View `index`'s state. Mutable only for the ViewWidget that draws it (which re-renders on
  /// each change); everyone else edits it through that widget.
  [[nodiscard]] btv::ViewState &viewState(int index) {
    return m_views.at(static_cast<std::size_t>(index));
  }
  [[nodiscard]] const btv::ViewState &view(int index) const {
    return m_views.at(static_cast<std::size_t>(index));
  }
  /// What view `index` shows. Mutable only for the ViewWidget that draws it (ViewWidget::
  /// setContent); everyone else reads it.
  [[nodiscard]] ViewContent &content(int index) {
    return m_content.at(static_cast<std::size_t>(index));
  }
  [[nodiscard]] const ViewContent &content(int index) const {
    return m_content.at(static_cast<std::size_t>(index));
  }
  /// The filter view `index`'s volume was converted with (none while it waits for one).
  [[nodiscard]] std::optional<FilterChoice> shownChoice(int index) const {
    const ViewContent &c = m_content.at(index);
    return c.volume ? std::optional<FilterChoice>(c.choice) : std::nullopt;
  }

  [[nodiscard]] int layout() const { return m_layout; }
  /// 1, 2 (side by side) or 4 (2x2) views (3 counts as 2); the active view stays among them.
  void setLayout(int views);
  [[nodiscard]] int active() const { return m_active; }
  void setActive(int index);
  [[nodiscard]] bool linked() const { return m_linked; }
  void setLinked(bool linked) { m_linked = linked; }

  /// How every view's volume is uploaded (the pruning).
  [[nodiscard]] const btv::UploadOptions &upload() const { return m_upload; }
  void setUpload(const btv::UploadOptions &options) { m_upload = options; }

private:
  SessionScan m_scan;
  VolumeCache m_cache;
  // The 3D views, kMaxViews of them, made once: their widgets draw them by reference.
  std::vector<btv::ViewState> m_views = std::vector<btv::ViewState>(kMaxViews);
  std::vector<ViewContent> m_content = std::vector<ViewContent>(kMaxViews);
  int m_layout = 1, m_active = 0;
  bool m_linked = true;
  btv::UploadOptions m_upload;
};

} // namespace btview
