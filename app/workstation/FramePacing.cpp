#include "FramePacing.h"

#include <algorithm>
#include <cmath>

namespace btview {

FramePacing::Next FramePacing::next(bool interacting, bool canPreview) const {
  Next n;
  n.proxy = interacting && m_fullFrameMs > kProxyAboveMs && canPreview;
  // Exact frames: from the latest one, at whatever resolution (a reduced frame costs more per
  // pixel than the full one, which a drag's own frames measure).
  const double frameMs = n.proxy ? m_proxyFrameMs : m_exactFrameMs;
  if (interacting && frameMs > kInteractiveMs)
    n.scale = std::clamp(std::sqrt(kInteractiveMs / frameMs),
                         n.proxy || canPreview ? kSmallestScale : kSmallestExactScale, 1.0);
  n.previewFirst = m_previewFirst && !n.proxy && canPreview;
  return n;
}

void FramePacing::newContent(bool softwareRendering, bool canPreview) {
  const bool slow = m_fullFrameMs > kProxyAboveMs || (m_fullFrameMs == 0.0 && softwareRendering);
  m_previewFirst = slow && canPreview;
}

void FramePacing::shown(bool proxy, double refined, double milliseconds, double scale) {
  if (proxy) {
    m_proxyFrameMs = milliseconds / (scale * scale);
    return;
  }
  m_previewFirst = false; // the exact frame of this content is here, or part of it
  if (refined == 1.0 && scale == 1.0)
    m_fullFrameMs = milliseconds;
  if (refined == 1.0 && scale > 0.0)
    m_exactFrameMs = milliseconds / (scale * scale);
}

} // namespace btview
