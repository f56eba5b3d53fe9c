#pragma once
/// @file PacsLink.h
/// @brief The workstation's side of a PACS (no widgets): the node and the retrieve cache as the
/// settings keep them, where a retrieved series goes, and a screenshot as the Secondary Capture
/// that goes back, naming the isosurfaces and the filter.
///
/// Usage:
/// @code
///   PacsSettings s = PacsSettings::load();
///   btv::PacsClient pacs(s.node);
///   auto got = pacs.get(uid, s.folderFor(uid).toStdString());
///   btv::SecondaryCapture sc = secondaryCapture(image, scan.metadata, {config});
/// @endcode

#include "ViewConfig.h"

#include "io/SecondaryCapture.h"
#include "net/Pacs.h"

#include <QImage>
#include <QString>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace btview {

/// @brief The DICOM node and the retrieve cache (QSettings "pacs/…").
struct PacsSettings {
  btv::DicomNode node{"ORTHANC", "localhost", 4242, "BTVIEW"}; ///< the node in use
  /// Every node set up (the one in use among them), in the order they were added.
  std::vector<btv::DicomNode> nodes;
  QString cacheFolder;    ///< where retrieved series go (default: the user's cache folder)
  qint64 cacheMiB = 4096; ///< the most the cache holds; the least recently used series go
  QString sentFolder;     ///< where sent Secondary Captures are kept too
  /// Retrieve by C-MOVE to our own storage SCP on this port (the server must know our AE title
  /// with this host and port); 0: by C-GET.
  int movePort = 0;

  static PacsSettings load();
  void save() const;
  /// The folder of series `seriesUid` in the cache.
  [[nodiscard]] QString folderFor(const QString &seriesUid) const;
};

/// The series description (at most 64 characters) and the image comments of a screenshot of
/// `views`: their isosurfaces (values and opacities, in the scan's units) and filters.
std::pair<std::string, std::string> describeScreenshot(const std::vector<ViewConfig> &views,
                                                       const std::string &units);

/// `image` as a Secondary Capture of the scan whose metadata is `metadata` (its patient and
/// study), described by describeScreenshot; transparent pixels come out black.
btv::SecondaryCapture secondaryCapture(const QImage &image,
                                       const std::map<std::string, std::string> &metadata,
                                       const std::vector<ViewConfig> &views);

} // namespace btview
