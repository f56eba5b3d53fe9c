#include "net/Pacs.h"

#include "net/PacsLog.h"

#include <dcmtk/config/osconfig.h> // first: DCMTK's configuration

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmnet/diutil.h>
#include <dcmtk/dcmnet/dstorscp.h>
#include <dcmtk/dcmnet/scu.h>
#include <dcmtk/oflog/oflog.h>
#include <dcmtk/oflog/spi/logevent.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

namespace btv {

namespace {

std::string statusText(Uint16 status) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "%04X", status);
  return std::string("status 0x") + hex;
}

bool pending(Uint16 status) {
  return status == STATUS_Pending || status == STATUS_FIND_Pending_WarningUnsupportedOptionalKeys;
}

// --- the association ----------------------------------------------------------------------------
const OFList<OFString> &uncompressed() {
  static const OFList<OFString> ts = [] {
    OFList<OFString> l;
    l.push_back(UID_LittleEndianExplicitTransferSyntax);
    l.push_back(UID_LittleEndianImplicitTransferSyntax);
    return l;
  }();
  return ts;
}

/// What the DICOM import decodes: the uncompressed syntaxes, and JPEG, JPEG-LS, RLE and
/// deflate (DCMTK's codecs).
const OFList<OFString> &decodable() {
  static const OFList<OFString> ts = [] {
    OFList<OFString> l = uncompressed();
    for (const char *uid :
         {UID_BigEndianExplicitTransferSyntax, UID_DeflatedExplicitVRLittleEndianTransferSyntax,
          UID_JPEGProcess14SV1TransferSyntax, UID_JPEGProcess14TransferSyntax,
          UID_JPEGProcess1TransferSyntax, UID_JPEGProcess2_4TransferSyntax,
          UID_JPEGLSLosslessTransferSyntax, UID_JPEGLSLossyTransferSyntax,
          UID_RLELosslessTransferSyntax})
      l.push_back(uid);
    return l;
  }();
  return ts;
}

/// Whether `sop` can name a file: a UID of digits and dots, 1 to 64 characters.
bool validSop(const std::string &sop) {
  return !sop.empty() && sop.size() <= 64 &&
         std::all_of(sop.begin(), sop.end(), [](char c) { return c == '.' || std::isdigit(c); });
}

/// Keeps a received image in `folder` as <sop>.dcm, in its own transfer syntax, written whole
/// before it is named (.part, then renamed): a C-GET's and a C-MOVE's alike. Returns why it could
/// not, or nothing.
std::string keepImage(DcmFileFormat &file, const std::string &sop,
                      const std::filesystem::path &folder) {
  const std::filesystem::path done = folder / (sop + ".dcm");
  const std::filesystem::path part = folder / (sop + ".dcm.part");
  const E_TransferSyntax xfer = file.getDataset()->getOriginalXfer();
  if (OFCondition c =
          file.saveFile(part.c_str(), xfer == EXS_Unknown ? EXS_LittleEndianExplicit : xfer);
      c.bad())
    return "cannot write " + part.string() + ": " + c.text();
  std::error_code ec;
  std::filesystem::rename(part, done, ec);
  if (ec)
    return "cannot name " + done.string() + ": " + ec.message();
  return {};
}

/// DcmSCU, set up for one node, that stores the images a C-GET brings into a folder.
class Scu final : public DcmSCU {
public:
  Scu(const DicomNode &node, const NetOptions &o) {
    setAETitle(node.callingAeTitle.c_str());
    setPeerAETitle(node.calledAeTitle.c_str());
    setPeerHostName(node.host.c_str());
    setPeerPort(static_cast<Uint16>(node.port));
    setConnectionTimeout(o.connectTimeoutSeconds);
    setACSETimeout(static_cast<Uint32>(o.timeoutSeconds));
    setDIMSETimeout(static_cast<Uint32>(o.timeoutSeconds));
    setDIMSEBlockingMode(DIMSE_NONBLOCKING);
    // The largest PDU DCMTK takes (ASC_MAXIMUMPDUSIZE): a 512 × 512 CT image in 4 PDUs, not 32.
    setMaxReceivePDULength(ASC_MAXIMUMPDUSIZE);
    setVerbosePCMode(OFFalse);
  }
  ~Scu() override {
    if (isConnected())
      releaseAssociation();
  }
  Scu(const Scu &) = delete;
  Scu &operator=(const Scu &) = delete;

  // A C-GET's images: where they go, and how many have come.
  std::filesystem::path folder;
  std::size_t expected = 0, have = 0, received = 0;
  const ProgressSink *progress = nullptr;
  std::string storeError;
  bool stopped = false;

  OFCondition handleSTORERequest(const T_ASC_PresentationContextID /*presID*/, DcmDataset *incoming,
                                 OFBool &continueCGETSession, Uint16 &status) override {
    const std::unique_ptr<DcmDataset> dataset(incoming); // ours to delete
    continueCGETSession = OFTrue;
    status = STATUS_Success;
    if (progress != nullptr && progress->cancelled()) {
      stopped = true;
      continueCGETSession = OFFalse;
      status = STATUS_STORE_Refused_OutOfResources;
      return EC_Normal;
    }
    OFString sop;
    if (!dataset || dataset->findAndGetOFString(DCM_SOPInstanceUID, sop).bad() ||
        !validSop(sop.c_str())) {
      storeError = "an image without a valid SOP Instance UID";
      status = STATUS_STORE_Error_CannotUnderstand;
      return EC_Normal;
    }
    DcmFileFormat ff(dataset.get());
    if (std::string why = keepImage(ff, sop.c_str(), folder); !why.empty()) {
      storeError = why;
      status = STATUS_STORE_Refused_OutOfResources;
      continueCGETSession = OFFalse;
      return EC_Normal;
    }
    ++received;
    if (progress != nullptr && expected > 0)
      progress->report(
          std::min(1.0, static_cast<double>(have + received) / static_cast<double>(expected)));
    return EC_Normal;
  }
};

/// Opens `scu`'s association with the contexts added; the error names the case. DcmSCU gives a
/// rejection's reason at the debug level only: that level holds while it negotiates.
Status open(Scu &scu, const DicomNode &node, const NetOptions &o, const std::string &what) {
  captureDcmnetLog();
  const Captured log;
  if (OFCondition c = scu.initNetwork(); c.bad())
    return networkError(node, o, what, c, log.text());
  OFCondition c;
  {
    const DebugWhileNegotiating debug;
    c = scu.negotiateAssociation();
  }
  if (c.bad())
    return networkError(node, o, what, c, log.text());
  return Ok{};
}

/// The presentation context of `abstractSyntax`, or an error naming the service refused.
Result<T_ASC_PresentationContextID> contextFor(Scu &scu, const char *abstractSyntax,
                                               const DicomNode &node, const std::string &what) {
  const T_ASC_PresentationContextID id = scu.findAnyPresentationContextID(abstractSyntax, "");
  if (id == 0)
    return makeError(what + ": the server at " + node.host + ":" + std::to_string(node.port) +
                     " does not offer the service (" + dcmFindNameOfUID(abstractSyntax, "?") + ")");
  return id;
}

/// An association for C-FIND (Study Root), open.
struct FindAssociation {
  std::unique_ptr<Scu> scu;
  T_ASC_PresentationContextID pc = 0;
};
Result<FindAssociation> openFind(const DicomNode &node, const NetOptions &o,
                                 const std::string &what) {
  FindAssociation a{std::make_unique<Scu>(node, o), 0};
  a.scu->addPresentationContext(UID_FINDStudyRootQueryRetrieveInformationModel, uncompressed());
  if (auto s = open(*a.scu, node, o, what); !s)
    return s.error();
  auto pc = contextFor(*a.scu, UID_FINDStudyRootQueryRetrieveInformationModel, node, what);
  if (!pc)
    return pc.error();
  a.pc = pc.value();
  return a;
}

std::string value(DcmDataset *d, const DcmTagKey &tag) {
  OFString s;
  if (d != nullptr && d->findAndGetOFStringArray(tag, s).good())
    return s.c_str();
  return {};
}

/// Runs one C-FIND; `take` gets each match.
Status runFind(Scu &scu, T_ASC_PresentationContextID pc, DcmDataset &query, const DicomNode &node,
               const NetOptions &o, const std::string &what,
               const std::function<void(DcmDataset *)> &take) {
  const Captured log;
  OFList<QRResponse *> responses;
  const OFCondition c = scu.sendFINDRequest(pc, &query, &responses);
  Status result = Ok{};
  Uint16 final = STATUS_Success;
  for (QRResponse *r : responses) {
    if (pending(r->m_status) && r->m_dataset != nullptr)
      take(r->m_dataset);
    else if (!pending(r->m_status))
      final = r->m_status;
    delete r;
  }
  if (c.bad())
    return networkError(node, o, what, c, log.text());
  if (final != STATUS_Success)
    return makeError(what + ": the server at " + node.host + ":" + std::to_string(node.port) +
                     " refused the query (" + statusText(final) + ")");
  return result;
}

void put(DcmDataset &d, const DcmTagKey &tag, const std::string &v) {
  d.putAndInsertOFStringArray(tag, v.c_str());
}

} // namespace

// --- PacsClient ---------------------------------------------------------------------------------
PacsClient::PacsClient(DicomNode node, NetOptions options)
    : m_node(std::move(node)), m_options(options) {}

Status PacsClient::echo() const {
  const std::string what = "C-ECHO to " + m_node.text();
  Scu scu(m_node, m_options);
  scu.addPresentationContext(UID_VerificationSOPClass, uncompressed());
  if (auto s = open(scu, m_node, m_options, what); !s)
    return s;
  auto pc = contextFor(scu, UID_VerificationSOPClass, m_node, what);
  if (!pc)
    return pc.error();
  const Captured log;
  if (OFCondition c = scu.sendECHORequest(pc.value()); c.bad())
    return networkError(m_node, m_options, what, c, log.text());
  return Ok{};
}

Result<std::vector<PacsStudy>> PacsClient::find(const PacsQuery &q) const {
  const std::string what = "C-FIND on " + m_node.text();
  auto assoc = openFind(m_node, m_options, what);
  if (!assoc)
    return assoc.error();
  DcmDataset study;
  put(study, DCM_QueryRetrieveLevel, "STUDY");
  put(study, DCM_StudyInstanceUID, q.studyUid);
  put(study, DCM_PatientName, q.patientName);
  put(study, DCM_PatientID, q.patientId);
  put(study, DCM_StudyDate,
      q.dateFrom.empty() && q.dateTo.empty() ? "" : q.dateFrom + "-" + q.dateTo);
  put(study, DCM_AccessionNumber, q.accessionNumber);
  put(study, DCM_StudyDescription, "");
  put(study, DCM_ModalitiesInStudy, q.modality);
  std::vector<PacsStudy> studies;
  if (auto s = runFind(*assoc->scu, assoc->pc, study, m_node, m_options, what,
                       [&](DcmDataset *d) {
                         PacsStudy st;
                         st.studyUid = value(d, DCM_StudyInstanceUID);
                         st.patientName = value(d, DCM_PatientName);
                         st.patientId = value(d, DCM_PatientID);
                         st.date = value(d, DCM_StudyDate);
                         st.description = value(d, DCM_StudyDescription);
                         st.accessionNumber = value(d, DCM_AccessionNumber);
                         if (!st.studyUid.empty())
                           studies.push_back(std::move(st));
                       });
      !s)
    return s.error();
  for (PacsStudy &st : studies) {
    DcmDataset series;
    put(series, DCM_QueryRetrieveLevel, "SERIES");
    put(series, DCM_StudyInstanceUID, st.studyUid);
    put(series, DCM_SeriesInstanceUID, "");
    put(series, DCM_Modality, q.modality);
    put(series, DCM_SeriesDescription, "");
    put(series, DCM_SeriesNumber, "");
    put(series, DCM_SeriesDate, "");
    put(series, DCM_NumberOfSeriesRelatedInstances, "");
    if (auto s =
            runFind(*assoc->scu, assoc->pc, series, m_node, m_options, what,
                    [&](DcmDataset *d) {
                      PacsSeries se;
                      se.seriesUid = value(d, DCM_SeriesInstanceUID);
                      se.modality = value(d, DCM_Modality);
                      se.description = value(d, DCM_SeriesDescription);
                      se.number = value(d, DCM_SeriesNumber);
                      se.date = value(d, DCM_SeriesDate);
                      const std::string n = value(d, DCM_NumberOfSeriesRelatedInstances);
                      int images = -1;
                      if (!n.empty() &&
                          std::from_chars(n.data(), n.data() + n.size(), images).ec != std::errc{})
                        images = -1;
                      se.images = images;
                      if (!se.seriesUid.empty())
                        st.series.push_back(std::move(se));
                    });
        !s)
      return s.error();
  }
  // A modality asked for: only the studies that hold such a series.
  if (!q.modality.empty())
    std::erase_if(studies, [](const PacsStudy &s) { return s.series.empty(); });
  return studies;
}

Result<std::vector<std::string>> PacsClient::instances(const std::string &studyUid,
                                                       const std::string &seriesUid) const {
  const std::string what = "C-FIND of the images of series " + seriesUid + " on " + m_node.text();
  auto assoc = openFind(m_node, m_options, what);
  if (!assoc)
    return assoc.error();
  DcmDataset q;
  put(q, DCM_QueryRetrieveLevel, "IMAGE");
  put(q, DCM_StudyInstanceUID, studyUid);
  put(q, DCM_SeriesInstanceUID, seriesUid);
  put(q, DCM_SOPInstanceUID, "");
  std::vector<std::string> sops;
  if (auto s = runFind(*assoc->scu, assoc->pc, q, m_node, m_options, what,
                       [&](DcmDataset *d) {
                         if (std::string sop = value(d, DCM_SOPInstanceUID); !sop.empty())
                           sops.push_back(std::move(sop));
                       });
      !s)
    return s.error();
  std::sort(sops.begin(), sops.end());
  sops.erase(std::unique(sops.begin(), sops.end()), sops.end());
  return sops;
}

namespace {

/// The keys of a C-GET or C-MOVE: the whole series (`sopList` empty), or the images listed
/// (UID list matching, backslash-separated).
void retrieveKeys(DcmDataset &q, const std::string &study, const std::string &series,
                  const std::string &sopList) {
  put(q, DCM_QueryRetrieveLevel, sopList.empty() ? "SERIES" : "IMAGE");
  put(q, DCM_StudyInstanceUID, study);
  put(q, DCM_SeriesInstanceUID, series);
  if (!sopList.empty())
    put(q, DCM_SOPInstanceUID, sopList);
}

/// The final status of a C-GET or C-MOVE and its failed sub-operations; frees the responses.
std::pair<Uint16, unsigned> finalStatus(OFList<RetrieveResponse *> &responses) {
  std::pair<Uint16, unsigned> out{STATUS_Success, 0};
  for (RetrieveResponse *r : responses) {
    if (r->m_status != STATUS_Pending)
      out = {r->m_status, r->m_numberOfFailedSubops};
    delete r;
  }
  responses.clear();
  return out;
}

} // namespace

/// What a retrieve of a series into a folder starts from: its study, its images on the server,
/// those the folder lacks, and the folder made (and marked incomplete until the end).
struct RetrievePlan {
  std::string study;
  std::vector<std::string> sops, missing;
  RetrieveStats stats;
};

Result<RetrievePlan> PacsClient::plan(const std::string &seriesUid,
                                      const std::filesystem::path &folder,
                                      const std::string &what) const {
  // Which study holds it, and which images it has.
  auto found = [&]() -> Result<std::string> {
    auto assoc = openFind(m_node, m_options, what);
    if (!assoc)
      return assoc.error();
    DcmDataset q;
    put(q, DCM_QueryRetrieveLevel, "SERIES");
    put(q, DCM_StudyInstanceUID, "");
    put(q, DCM_SeriesInstanceUID, seriesUid);
    std::string study;
    if (auto s = runFind(*assoc->scu, assoc->pc, q, m_node, m_options, what,
                         [&](DcmDataset *d) { study = value(d, DCM_StudyInstanceUID); });
        !s)
      return s.error();
    if (study.empty())
      return makeError(what + ": the server has no such series");
    return study;
  }();
  if (!found)
    return found.error();
  auto sops = instances(found.value(), seriesUid);
  if (!sops)
    return sops.error();
  if (sops->empty())
    return makeError(what + ": the series has no images on the server");

  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec)
    return makeError(what + ": cannot make the folder " + folder.string() + ": " + ec.message());
  std::filesystem::remove(folder / kCompleteMarker, ec); // until every image is in
  std::set<std::string> there;
  retrievedImages(folder, &there);
  std::vector<std::string> missing;
  for (const std::string &sop : sops.value())
    if (there.count(sop) == 0)
      missing.push_back(sop);
  RetrieveStats stats;
  stats.expected = sops->size();
  stats.kept = sops->size() - missing.size();
  stats.folder = folder;

  return RetrievePlan{found.value(), std::move(sops).value(), std::move(missing), stats};
}

Result<RetrieveStats> PacsClient::finish(const RetrievePlan &plan, const std::string &seriesUid,
                                         const std::filesystem::path &folder,
                                         const std::string &what,
                                         const ProgressSink &progress) const {
  RetrieveStats stats = plan.stats;
  // Complete only with every image in.
  std::set<std::string> now;
  retrievedImages(folder, &now);
  std::size_t in = 0;
  for (const std::string &sop : plan.sops)
    in += now.count(sop);
  if (in != stats.expected)
    return makeError(what + ": " + std::to_string(in) + " of " + std::to_string(stats.expected) +
                     " images arrived; the folder is not a complete series");
  {
    std::ofstream marker(folder / kCompleteMarker);
    marker << "series " << seriesUid << "\nimages " << stats.expected << "\n";
    if (!marker)
      return makeError(what + ": cannot write " + (folder / kCompleteMarker).string());
  }
  touchRetrieve(folder);
  progress.report(1.0);
  return stats;
}

Result<RetrieveStats> PacsClient::get(const std::string &seriesUid,
                                      const std::filesystem::path &folder,
                                      const ProgressSink &progress) const {
  const std::string what = "C-GET of series " + seriesUid + " from " + m_node.text();
  auto planned = plan(seriesUid, folder, what);
  if (!planned)
    return planned.error();
  RetrievePlan &p = planned.value();
  const std::vector<std::string> &missing = p.missing;
  RetrieveStats &stats = p.stats;
  if (!missing.empty()) {
    Scu scu(m_node, m_options);
    scu.addPresentationContext(UID_GETStudyRootQueryRetrieveInformationModel, uncompressed());
    // The images come back as C-STOREs on this association, in the SCP role.
    for (int i = 0; i < numberOfDcmLongSCUStorageSOPClassUIDs && i < 120; ++i)
      scu.addPresentationContext(dcmLongSCUStorageSOPClassUIDs[i], decodable(), ASC_SC_ROLE_SCP);
    if (auto s = open(scu, m_node, m_options, what); !s)
      return s.error();
    auto pc = contextFor(scu, UID_GETStudyRootQueryRetrieveInformationModel, m_node, what);
    if (!pc)
      return pc.error();
    scu.folder = folder;
    scu.expected = stats.expected;
    scu.have = stats.kept;
    scu.progress = &progress;
    progress.report(static_cast<double>(stats.kept) / static_cast<double>(stats.expected));
    // One C-GET: the whole series (`sops` empty), or the images listed (UID list matching).
    const auto run = [&](const std::string &sopList) -> Status {
      DcmDataset q;
      retrieveKeys(q, p.study, seriesUid, sopList);
      const Captured log;
      OFList<RetrieveResponse *> responses;
      const OFCondition c = scu.sendCGETRequest(pc.value(), &q, &responses);
      const auto [final, failed] = finalStatus(responses);
      stats.received = scu.received;
      if (scu.stopped || progress.cancelled()) {
        scu.abortAssociation();
        return makeError(what + ": cancelled after " + std::to_string(stats.kept + scu.received) +
                         " of " + std::to_string(stats.expected) +
                         " images (the folder keeps them; a retrieve again resumes)");
      }
      if (!scu.storeError.empty())
        return makeError(what + ": " + scu.storeError);
      if (c.bad()) {
        Error e = networkError(m_node, m_options, what, c, log.text());
        e.message += " after " + std::to_string(stats.kept + scu.received) + " of " +
                     std::to_string(stats.expected) +
                     " images; the folder is not a complete series";
        return e;
      }
      if (final != STATUS_Success &&
          final != STATUS_GET_Warning_SubOperationsCompleteOneOrMoreFailures)
        return makeError(what + ": the server ended the retrieve with " + statusText(final) +
                         (failed > 0 ? " (" + std::to_string(failed) + " images failed)" : ""));
      return Ok{};
    };
    if (stats.kept == 0) {
      if (auto st = run(""); !st)
        return st.error();
    } else {
      // The missing images, 200 to a request; then, for a server that matches one UID per
      // request only, one request per image still missing.
      for (std::size_t i = 0; i < missing.size(); i += 200) {
        std::string list;
        for (std::size_t j = i; j < std::min(missing.size(), i + 200); ++j)
          list += (j > i ? "\\" : "") + missing[j];
        if (auto st = run(list); !st)
          return st.error();
      }
      std::set<std::string> now;
      retrievedImages(folder, &now);
      for (const std::string &m : missing)
        if (now.count(m) == 0)
          if (auto st = run(m); !st)
            return st.error();
    }
  }
  return finish(p, seriesUid, folder, what, progress);
}

namespace {

/// Our storage SCP for a C-MOVE: it takes the images into the folder (each written whole before
/// it is named, as a C-GET's) and stops once told.
class Receiver final : public DcmStorageSCP {
public:
  Receiver(const DicomNode &node, int port, std::filesystem::path folder,
           const ProgressSink &progress, std::size_t expected, std::size_t have)
      : m_folder(std::move(folder)), m_progress(progress), m_expected(expected), m_have(have) {
    setAETitle(node.callingAeTitle.c_str());
    setPort(static_cast<Uint16>(port));
    setConnectionBlockingMode(DUL_NOBLOCK);
    setConnectionTimeout(1);
    setVerbosePCMode(OFFalse);
    // The storage classes, at most 120 (more make DCMTK refuse the profile).
    for (int i = 0; i < numberOfDcmLongSCUStorageSOPClassUIDs && i < 120; ++i)
      addPresentationContext(dcmLongSCUStorageSOPClassUIDs[i], decodable());
    if (OFCondition c = setAndCheckAssociationProfile("DEFAULT"); c.bad())
      profileError = c.text();
  }
  std::string profileError; ///< why the presentation contexts cannot be offered
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> received{0};
  std::atomic<bool> cancelled{false};

protected:
  OFBool stopAfterConnectionTimeout() override { return stop.load(); }
  OFBool stopAfterCurrentAssociation() override { return stop.load(); }
  Uint16 checkAndProcessSTORERequest(const T_DIMSE_C_StoreRQ &req, DcmFileFormat &file) override {
    if (m_progress.cancelled()) {
      cancelled = true;
      return STATUS_STORE_Refused_OutOfResources; // the server gives up the rest
    }
    const std::string sop = req.AffectedSOPInstanceUID;
    if (!validSop(sop))
      return STATUS_STORE_Error_CannotUnderstand;
    if (!keepImage(file, sop, m_folder).empty())
      return STATUS_STORE_Refused_OutOfResources;
    const std::size_t n = ++received;
    if (m_expected > 0)
      m_progress.report(
          std::min(1.0, static_cast<double>(m_have + n) / static_cast<double>(m_expected)));
    return STATUS_Success;
  }

private:
  std::filesystem::path m_folder;
  const ProgressSink &m_progress;
  std::size_t m_expected, m_have;
};

} // namespace

Result<RetrieveStats> PacsClient::move(const std::string &seriesUid,
                                       const std::filesystem::path &folder, int ourPort,
                                       const ProgressSink &progress) const {
  const std::string what = "C-MOVE of series " + seriesUid + " from " + m_node.text() + " to " +
                           m_node.callingAeTitle + " (port " + std::to_string(ourPort) + ")";
  if (ourPort < 1 || ourPort > 65535)
    return makeError(what + ": our port must be a number from 1 to 65535");
  auto planned = plan(seriesUid, folder, what);
  if (!planned)
    return planned.error();
  RetrievePlan &p = planned.value();
  if (!p.missing.empty()) {
    captureDcmnetLog();
    Receiver receiver(m_node, ourPort, folder, progress, p.stats.expected, p.stats.kept);
    std::string listenError = receiver.profileError;
    std::thread listening([&] {
      if (!listenError.empty())
        return;
      const Captured log;
      if (OFCondition c = receiver.listen(); c.bad() && !receiver.stop.load())
        listenError = c.text();
    });
    const auto stopListening = [&] {
      receiver.stop = true;
      listening.join();
    };
    Scu scu(m_node, m_options);
    scu.addPresentationContext(UID_MOVEStudyRootQueryRetrieveInformationModel, uncompressed());
    if (auto s = open(scu, m_node, m_options, what); !s) {
      stopListening();
      return s.error();
    }
    auto pc = contextFor(scu, UID_MOVEStudyRootQueryRetrieveInformationModel, m_node, what);
    if (!pc) {
      stopListening();
      return pc.error();
    }
    progress.report(static_cast<double>(p.stats.kept) / static_cast<double>(p.stats.expected));
    std::string list;
    for (std::size_t j = 0; j < p.missing.size() && p.stats.kept > 0; ++j)
      list += (j > 0 ? "\\" : "") + p.missing[j];
    DcmDataset q;
    retrieveKeys(q, p.study, seriesUid, list);
    const Captured log;
    OFList<RetrieveResponse *> responses;
    const OFCondition c =
        scu.sendMOVERequest(pc.value(), m_node.callingAeTitle.c_str(), &q, &responses);
    const auto [final, failed] = finalStatus(responses);
    stopListening();
    p.stats.received = receiver.received.load();
    if (receiver.cancelled || progress.cancelled())
      return makeError(what + ": cancelled after " +
                       std::to_string(p.stats.kept + p.stats.received) + " of " +
                       std::to_string(p.stats.expected) +
                       " images (the folder keeps them; a retrieve again resumes)");
    if (!listenError.empty())
      return makeError(what + ": our storage SCP could not listen on port " +
                       std::to_string(ourPort) + " (" + listenError + ")");
    if (c.bad()) {
      Error e = networkError(m_node, m_options, what, c, log.text());
      e.message += " after " + std::to_string(p.stats.kept + p.stats.received) + " of " +
                   std::to_string(p.stats.expected) +
                   " images; the folder is not a complete series";
      return e;
    }
    if (final == STATUS_MOVE_Failed_MoveDestinationUnknown)
      return makeError(what + ": the server does not know our AE title '" + m_node.callingAeTitle +
                       "' as a move destination; add it with this host and port");
    if (final != STATUS_Success &&
        final != STATUS_MOVE_Warning_SubOperationsCompleteOneOrMoreFailures)
      return makeError(what + ": the server ended the retrieve with " + statusText(final) +
                       (failed > 0 ? " (" + std::to_string(failed) + " images failed)" : ""));
  }
  return finish(p, seriesUid, folder, what, progress);
}

Result<std::size_t> PacsClient::store(const std::vector<std::filesystem::path> &files,
                                      const ProgressSink &progress) const {
  const std::string what = "C-STORE to " + m_node.text();
  if (files.empty())
    return std::size_t{0};
  // Each file's SOP class and transfer syntax, from its meta header.
  struct Item {
    std::filesystem::path path;
    std::string sopClass, transferSyntax;
  };
  std::vector<Item> items;
  std::map<std::string, std::set<std::string>> syntaxes; // per SOP class
  for (const std::filesystem::path &f : files) {
    DcmFileFormat ff;
    if (OFCondition c =
            ff.loadFile(f.c_str(), EXS_Unknown, EGL_noChange, DCM_MaxReadLength, ERM_metaOnly);
        c.bad())
      return makeError(what + ": " + f.string() + " is not a DICOM file (" + c.text() + ")");
    OFString sopClass, ts;
    ff.getMetaInfo()->findAndGetOFString(DCM_MediaStorageSOPClassUID, sopClass);
    ff.getMetaInfo()->findAndGetOFString(DCM_TransferSyntaxUID, ts);
    if (sopClass.empty() || ts.empty())
      return makeError(what + ": " + f.string() +
                       " has no SOP class or transfer syntax in its meta header");
    items.push_back({f, sopClass.c_str(), ts.c_str()});
    syntaxes[sopClass.c_str()].insert(ts.c_str());
  }
  if (syntaxes.size() > 120)
    return makeError(what + ": the files hold more than 120 SOP classes; send them in parts");
  Scu scu(m_node, m_options);
  for (const auto &[sopClass, tss] : syntaxes) {
    OFList<OFString> l;
    for (const std::string &ts : tss)
      l.push_back(ts.c_str());
    for (const OFString &ts : uncompressed())
      if (tss.count(ts.c_str()) == 0)
        l.push_back(ts);
    scu.addPresentationContext(sopClass.c_str(), l);
  }
  if (auto s = open(scu, m_node, m_options, what); !s)
    return s.error();
  std::size_t sent = 0;
  for (const Item &item : items) {
    if (progress.cancelled())
      return makeError(what + ": cancelled after " + std::to_string(sent) + " of " +
                       std::to_string(items.size()) + " files");
    T_ASC_PresentationContextID pc =
        scu.findPresentationContextID(item.sopClass.c_str(), item.transferSyntax.c_str());
    if (pc == 0)
      pc = scu.findAnyPresentationContextID(item.sopClass.c_str(), "");
    if (pc == 0)
      return makeError(what + ": the server takes no " +
                       dcmFindNameOfUID(item.sopClass.c_str(), item.sopClass.c_str()) + " (" +
                       item.path.string() + ")");
    const Captured log;
    Uint16 status = 0;
    const OFCondition c = scu.sendSTORERequest(pc, item.path.c_str(), nullptr, status);
    if (c.bad())
      return networkError(m_node, m_options, what + " of " + item.path.string(), c, log.text());
    if ((status & 0xF000) != 0xB000 && status != STATUS_Success)
      return makeError(what + ": the server refused " + item.path.string() + " (" +
                       statusText(status) + ")");
    ++sent;
    progress.report(static_cast<double>(sent) / static_cast<double>(items.size()));
  }
  return sent;
}

} // namespace btv
