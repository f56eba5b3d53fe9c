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

std::array<ViewConfig, Session::kMaxViews>
Session::settingsForNewScan(std::array<ViewConfig, kMaxViews> views, const ConversionResult &result,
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
