#include "Session.h"

#include "scene/SurfacePresets.h"

#include <algorithm>

namespace btview {

void Session::setScan(const ConversionResult &result, const QString &name) {
  m_scan.source = result.request.source;
  m_scan.samples = result.scan;
  m_scan.uncropped = result.uncropped;
  m_scan.stats = result.stats;
  m_scan.name = name;
  if (!result.request.source.load.crop)
    m_scan.baseName = name;
  m_scan.warnings = result.warnings;
  ++m_scan.id;
  m_cache.retainSource(m_scan.source.id().toStdString());
}

std::vector<ViewConfig>
Session::settingsForNewScan(std::vector<ViewConfig> views, const ConversionResult &result,
                            const std::optional<std::vector<Surface>> &surfaces) {
  for (ViewConfig &c : views)
    c = c.forNewScan();
  if (result.request.source.isBtv() && !result.request.choices.empty()) {
    // A .btv holds one conversion: every view shows it.
    for (ViewConfig &c : views)
      if (const btv::FilterSpec file = result.request.choices.front(); c.choice != file) {
        c.requested = c.askedChoice(); // the user's filter for the next scan
        c.choice = file;
      }
  }
  // Choices too large for this GPU or memory were replaced before converting.
  for (const auto &[asked, used] : result.substitutions)
    for (ViewConfig &c : views)
      c.substitute(asked, used);
  std::vector<Surface> fresh;
  if (surfaces)
    fresh = *surfaces;
  else if (result.stats)
    fresh = btv::SurfacePresets::make(btv::SurfacePresets::SkinOverBone, *result.stats);
  if (!fresh.empty())
    for (ViewConfig &c : views)
      c.surfaces = btv::SurfacePresets::inFourSlots(fresh);
  return views;
}

namespace {
// The limits `budgets` set on a conversion the session asks for.
void withBudgets(ConversionRequest &r, const ConversionBudgets &budgets) {
  r.gpuBytes = budgets.gpuBytes;
  r.brickBudgetBytes = budgets.brickBytes;
  r.memoryBudgetBytes = budgets.memoryBytes;
  r.gpuInProcessMemory = budgets.gpuInProcessMemory;
  r.streamBricks = budgets.streamBricks;
  r.backend = budgets.backend;
}
} // namespace

ConversionRequest Session::newScanRequest(const ScanSource &source,
                                          std::shared_ptr<const btv::ScalarVolume> inMemory,
                                          const std::optional<std::vector<Surface>> &surfaces,
                                          const ConversionBudgets &budgets) const {
  ConversionRequest r;
  r.source = source;
  r.uncropped = std::move(inMemory);
  r.tag = NewScan;
  r.previewFirst = true;
  withBudgets(r, budgets);
  r.adaptChoices = true;
  auto absent = [](const std::vector<FilterChoice> &list, const FilterChoice &c) {
    return std::find(list.begin(), list.end(), c) == list.end();
  };
  for (int i = 0; i < m_layout; ++i)
    if (const FilterChoice c = m_views[static_cast<std::size_t>(i)].settings.askedChoice();
        absent(r.choices, c))
      r.choices.push_back(c);
  for (int i = m_layout; i < kMaxViews; ++i)
    if (const FilterChoice c = m_views[static_cast<std::size_t>(i)].settings.askedChoice();
        absent(r.choices, c) && absent(r.planOnly, c))
      r.planOnly.push_back(c);
  if (surfaces)
    for (const Surface &s : *surfaces)
      if (s.visible)
        r.isovalues.push_back(s.value);
  return r;
}

std::optional<ConversionRequest> Session::missingConversion(const ConversionBudgets &budgets) {
  ConversionRequest r;
  r.source = m_scan.source;
  r.scan = m_scan.samples;
  r.stats = m_scan.stats;
  r.tag = Refilter;
  withBudgets(r, budgets);
  // Converted on demand, the bricks stream to the views as they convert (an extension's kept
  // ones with them).
  r.previewFirst = r.streamBricks;
  ConversionRequest more = r; // the bricks an on-demand volume lacks for a new isovalue
  for (int i = 0; i < m_layout; ++i) {
    const ViewConfig &view = m_views[static_cast<std::size_t>(i)].settings;
    std::shared_ptr<const btv::BTVolume> have = volume(view.choice);
    if (const ViewContent &shown = m_content[static_cast<std::size_t>(i)];
        !have && shown.scanId == m_scan.id && shown.choice == view.choice)
      have = shown.volume; // the cache may have let it go; the view still shows it
    if (!have) {
      if (std::find(r.choices.begin(), r.choices.end(), view.choice) == r.choices.end())
        r.choices.push_back(view.choice);
      continue;
    }
    if (!have->coverage || more.base)
      continue;
    const auto surfaces = view.renderSurfaces();
    if (std::all_of(surfaces.begin(), surfaces.end(),
                    [&](const btv::IsoSurface &s) { return have->coverage->covers(s.value); }))
      continue;
    more.base = have;
    more.choices = {view.choice};
  }
  // The isovalues of every shown view of the request's filters, each once.
  auto shownIsovalues = [this](ConversionRequest &q) {
    for (int i = 0; i < m_layout; ++i)
      if (const ViewConfig &view = m_views[static_cast<std::size_t>(i)].settings;
          std::find(q.choices.begin(), q.choices.end(), view.choice) != q.choices.end())
        for (const btv::IsoSurface &s : view.renderSurfaces())
          if (std::find(q.isovalues.begin(), q.isovalues.end(), s.value) == q.isovalues.end())
            q.isovalues.push_back(s.value);
  };
  if (!r.choices.empty()) {
    // Converted on demand, for the isosurfaces of the views that wait for those filters (not a
    // new scan's preset).
    shownIsovalues(r);
    return r;
  }
  if (!more.base)
    return std::nullopt;
  // The extension keeps the bricks of every shown view of that volume: under a memory budget
  // it drops only bricks that none of them draws (one view's new isovalue must not evict
  // another's surface).
  shownIsovalues(more);
  return more;
}

bool Session::isCurrent(const ConversionResult &result) const {
  return result.request.source.id() == m_scan.source.id() &&
         (result.scan == m_scan.samples || result.request.source.isBtv());
}

void Session::setLayout(int views) {
  m_layout = views >= 4 ? 4 : (views >= 2 ? 2 : 1);
  m_active = std::clamp(m_active, 0, m_layout - 1);
}

void Session::setActive(int index) {
  m_active = std::clamp(index, 0, m_layout - 1);
}

} // namespace btview
