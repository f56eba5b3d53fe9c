#include "Session.h"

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
