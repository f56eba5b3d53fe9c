#pragma once
/// @file Pacs.h
/// @brief DICOM networking with a PACS: C-ECHO, C-FIND (Study Root), C-GET of a series into a
/// folder (resumable, never taken for complete before every image is in) and C-STORE. DCMTK's
/// dcmnet (DcmSCU) does the protocol; it is private to this module, so nothing above it talks
/// DICOM. Every failure is one clear message that names the node and the case: nothing listens,
/// the server does not know the called AE title, or not ours, it rejected the association (with
/// its reason), it did not answer in time, or it answered something malformed.
///
/// Usage:
/// @code
///   auto node = DicomNode::parse("ORTHANC@localhost:4242");
///   PacsClient pacs(node.value());
///   if (auto ok = pacs.echo(); !ok) report(ok.error().message);
///   auto studies = pacs.find(PacsQuery{.patientName = "DOE^*"});
///   auto got = pacs.get(studies->front().series.front().seriesUid, "cache/1.2.3");
/// @endcode

#include "core/Progress.h"
#include "core/Result.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace btv {

/// @brief A DICOM node: the server's AE title, host and port, and the AE title we call it with.
struct DicomNode {
  std::string calledAeTitle;
  std::string host;
  int port = 104;
  std::string callingAeTitle = "BTVIEW";

  /// "AET@HOST:PORT" (as btvol pacs takes it). Fails, naming the text, for a missing part, a
  /// port outside 1..65535 or an AE title longer than 16 characters or with a backslash.
  static Result<DicomNode> parse(std::string_view text, std::string_view callingAeTitle = "BTVIEW");
  /// "AET@HOST:PORT".
  [[nodiscard]] std::string text() const;
  bool operator==(const DicomNode &) const = default;
};

/// @brief How long to wait: for the TCP connection, and for each answer (ACSE and DIMSE).
struct NetOptions {
  int connectTimeoutSeconds = 10;
  int timeoutSeconds = 30;
};

/// @brief A C-FIND's keys (empty: any). Patient name and ID take DICOM wildcards (* and ?).
struct PacsQuery {
  std::string patientName;
  std::string patientId;
  std::string dateFrom, dateTo; ///< the study date range, YYYYMMDD (either may be empty)
  std::string modality;         ///< only series of this modality (and the studies holding them)
  std::string accessionNumber;
  std::string studyUid;
};

/// @brief One series found.
struct PacsSeries {
  std::string seriesUid;
  std::string modality;
  std::string description;
  std::string number;
  std::string date;
  int images = -1; ///< NumberOfSeriesRelatedInstances (-1: the server did not say)
};

/// @brief One study found, with its series.
struct PacsStudy {
  std::string studyUid;
  std::string patientName, patientId;
  std::string date, description, accessionNumber;
  std::vector<PacsSeries> series;
};

/// @brief What a retrieve left in its folder.
struct RetrieveStats {
  std::size_t expected = 0; ///< the images the series holds (by an IMAGE-level C-FIND)
  std::size_t received = 0; ///< received by this call
  std::size_t kept = 0;     ///< already in the folder from an earlier, interrupted, call
  std::filesystem::path folder;
};

/// The name of the marker file that a complete retrieve writes into its folder (isComplete).
inline constexpr const char *kCompleteMarker = ".btview-complete";
/// Whether `folder` holds a complete retrieve (every image the series holds, its marker
/// written after the last one). An interrupted retrieve's folder is not.
bool isCompleteRetrieve(const std::filesystem::path &folder);
/// The images a retrieve's folder holds (its `<SOPInstanceUID>.dcm` files, never a `.part`
/// being written), and their UIDs into `sops` when given.
std::size_t retrievedImages(const std::filesystem::path &folder,
                            std::set<std::string> *sops = nullptr);
/// Marks a retrieve's folder as used now (the cache keeps the most recently used).
void touchRetrieve(const std::filesystem::path &folder);
/// Removes the least recently used series folders under `root` (touchRetrieve, else their own
/// time) until those left hold at most `maxBytes`; `keep` is never removed. Returns the folders
/// removed.
std::vector<std::filesystem::path> trimRetrieveCache(const std::filesystem::path &root,
                                                     std::uint64_t maxBytes,
                                                     const std::filesystem::path &keep = {});

class PacsClient {
public:
  explicit PacsClient(DicomNode node, NetOptions options = {});

  /// C-ECHO ("Test connection").
  [[nodiscard]] Status echo() const;
  /// C-FIND at the study level, then each study's series (Study Root).
  [[nodiscard]] Result<std::vector<PacsStudy>> find(const PacsQuery &query) const;
  /// The SOP Instance UIDs of a series (an IMAGE-level C-FIND).
  [[nodiscard]] Result<std::vector<std::string>> instances(const std::string &studyUid,
                                                           const std::string &seriesUid) const;
  /// C-GET of series `seriesUid` into `folder` (made if missing), one file per image named by
  /// its SOP Instance UID, each written whole before it is named. Images already there (an
  /// interrupted retrieve) are kept and only the others asked for. The folder is marked complete
  /// (isCompleteRetrieve) only when every image of the series is in it. Progress is the fraction
  /// of the images in; a cancel stops at the next image and leaves what arrived.
  [[nodiscard]] Result<RetrieveStats> get(const std::string &seriesUid,
                                          const std::filesystem::path &folder,
                                          const ProgressSink &progress = {}) const;
  /// C-MOVE of series `seriesUid` to our own storage SCP, which listens on `ourPort` (for our
  /// AE title) while the server sends the images: for a server that is set up to send to this
  /// workstation (it knows our AE title, host and port). The folder is kept as get() keeps it:
  /// complete only with every image in, resumed where images are already there.
  [[nodiscard]] Result<RetrieveStats> move(const std::string &seriesUid,
                                           const std::filesystem::path &folder, int ourPort,
                                           const ProgressSink &progress = {}) const;
  /// C-STORE of `files`, on one association; returns how many the server took. Fails, naming
  /// the file, for a file that is not DICOM or that the server refused.
  [[nodiscard]] Result<std::size_t> store(const std::vector<std::filesystem::path> &files,
                                          const ProgressSink &progress = {}) const;

  [[nodiscard]] const DicomNode &node() const { return m_node; }

private:
  /// The series' study, its images and those `folder` lacks; `finish` checks that every image is
  /// in and marks the folder complete.
  [[nodiscard]] Result<struct RetrievePlan> plan(const std::string &seriesUid,
                                                 const std::filesystem::path &folder,
                                                 const std::string &what) const;
  [[nodiscard]] Result<RetrieveStats> finish(const struct RetrievePlan &plan,
                                             const std::string &seriesUid,
                                             const std::filesystem::path &folder,
                                             const std::string &what,
                                             const ProgressSink &progress) const;
  DicomNode m_node;
  NetOptions m_options;
};

} // namespace btv
