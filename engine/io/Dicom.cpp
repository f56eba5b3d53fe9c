#include "io/Dicom.h"
#include "io/DicomPixels.h"
#include "io/DicomSupport.h"
#include "io/DicomVolumes.h"

#include "core/Orientation.h"
#include "io/RawReader.h"
#include "io/ReaderSupport.h"

#include <dcmtk/config/osconfig.h> // must come first

#include <dcmtk/dcmdata/dccodec.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcmetinf.h>
#include <dcmtk/dcmdata/dcpixel.h>
#include <dcmtk/dcmdata/dcpixseq.h>
#include <dcmtk/dcmdata/dcpxitem.h>
#include <dcmtk/dcmdata/dcrledrg.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmdata/dcvr.h>
#include <dcmtk/dcmdata/dcxfer.h>
#include <dcmtk/dcmjpeg/djdecode.h>
#include <dcmtk/dcmjpls/djdecode.h>
#include <dcmtk/oflog/oflog.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>

namespace btv {

namespace fs = std::filesystem;

namespace {

using dicom::integer;
using dicom::number;
using dicom::sequenceItem;
using dicom::str;
using dicom::vec3;
using dicom::xferName;

/// Registers DCMTK's decoders once and silences its console logger (errors reach the user through
/// our own messages, which name the file).
void initDcmtk() {
  static std::once_flag once;
  std::call_once(once, [] {
    OFLog::configure(OFLogger::OFF_LOG_LEVEL);
    // Attributes stored with VR "UN" (after passing through systems that did not know them) are
    // read with their dictionary VR, so that their values can be used.
    dcmEnableUnknownVRConversion.set(OFTrue);
    DJDecoderRegistration::registerCodecs();
    DJLSDecoderRegistration::registerCodecs();
    DcmRLEDecoderRegistration::registerCodecs();
  });
}

/// Looks an attribute up in a functional group (per-frame first, then shared), then at the top
/// level of the dataset.
struct FrameGroups {
  DcmItem *perFrame = nullptr;
  DcmItem *shared = nullptr;
  DcmItem *top = nullptr;

  template <typename F> bool find(const DcmTagKey &macro, F &&get) const {
    for (DcmItem *g : {perFrame, shared})
      if (DcmItem *m = sequenceItem(g, macro, 0); m != nullptr && get(m))
        return true;
    return false;
  }
};

std::string sopClassName(const std::string &uid) {
  if (uid.empty())
    return "unknown SOP class";
  const char *name = dcmFindNameOfUID(uid.c_str(), nullptr);
  return name != nullptr ? std::string(name) + " (" + uid + ")" : uid;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// The patient and study attributes an image derived from a series carries (DicomSeries::
/// patientStudy), by keyword.
const std::vector<std::pair<std::string, DcmTagKey>> &patientStudyTags() {
  static const std::vector<std::pair<std::string, DcmTagKey>> tags{
      {"SpecificCharacterSet", DCM_SpecificCharacterSet},
      {"PatientName", DCM_PatientName},
      {"PatientID", DCM_PatientID},
      {"IssuerOfPatientID", DCM_IssuerOfPatientID},
      {"PatientBirthDate", DCM_PatientBirthDate},
      {"PatientSex", DCM_PatientSex},
      {"StudyInstanceUID", DCM_StudyInstanceUID},
      {"StudyDate", DCM_StudyDate},
      {"StudyTime", DCM_StudyTime},
      {"StudyID", DCM_StudyID},
      {"AccessionNumber", DCM_AccessionNumber},
      {"ReferringPhysicianName", DCM_ReferringPhysicianName},
      {"StudyDescription", DCM_StudyDescription},
  };
  return tags;
}

/// Series-level attributes taken from the first file of a series.
void readSeriesAttributes(DcmDataset *ds, DicomSeries &s) {
  s.seriesUid = str(ds, DCM_SeriesInstanceUID);
  s.studyUid = str(ds, DCM_StudyInstanceUID);
  s.sopClassUid = str(ds, DCM_SOPClassUID);
  s.modality = str(ds, DCM_Modality);
  s.description = str(ds, DCM_SeriesDescription);
  s.date = str(ds, DCM_SeriesDate);
  if (s.date.empty())
    s.date = str(ds, DCM_StudyDate);
  s.time = str(ds, DCM_SeriesTime);
  s.patientPosition = str(ds, DCM_PatientPosition);
  s.bodyPart = str(ds, DCM_BodyPartExamined);
  s.patientId = str(ds, DCM_PatientID);
  s.patientName = str(ds, DCM_PatientName);
  s.seriesNumber = integer(ds, DCM_SeriesNumber, 0);
  double center = 0.0, width = 0.0;
  if (number(ds, DCM_WindowCenter, 0, center) && number(ds, DCM_WindowWidth, 0, width) &&
      width > 0.0 && std::isfinite(center) && std::isfinite(width)) {
    s.windowCenter = center;
    s.windowWidth = width;
  }
  s.transferSyntax = xferName(ds->getOriginalXfer());
  for (const auto &[keyword, tag] : patientStudyTags())
    if (std::string v = str(ds, tag); !v.empty())
      s.patientStudy[keyword] = v;
}

/// The image planes of one dataset (one per frame), with per-frame geometry and rescale from the
/// enhanced functional groups where present. `notes` receives what had to be assumed.
Result<std::vector<DicomSlice>> extractSlices(DcmDataset *ds, const std::string &file,
                                              std::vector<std::string> &notes) {
  const std::string where = "DICOM " + file + ": ";
  const std::string sop = str(ds, DCM_SOPClassUID);
  if (!ds->tagExists(DCM_PixelData) && !ds->tagExists(DCM_FloatPixelData) &&
      !ds->tagExists(DCM_DoubleFloatPixelData))
    return makeError(where + "no pixel data (" + sopClassName(sop) + "); not an image");
  Uint16 rows = 0, cols = 0;
  ds->findAndGetUint16(DCM_Rows, rows);
  ds->findAndGetUint16(DCM_Columns, cols);
  if (rows == 0 || cols == 0)
    return makeError(where + "missing or zero Rows/Columns");
  if (!ds->tagExists(DCM_PixelData))
    return makeError(where + "float pixel data (FloatPixelData) is not supported");
  Uint16 spp = 1;
  if (ds->findAndGetUint16(DCM_SamplesPerPixel, spp).good() && spp != 1)
    return makeError(where + "colour image (" + std::to_string(spp) +
                     " samples per pixel); only greyscale images form volumes");
  const int frames = std::max(1, integer(ds, DCM_NumberOfFrames, 1));
  if (frames > 100000)
    return makeError(where + "implausible NumberOfFrames " + std::to_string(frames));

  DcmItem *shared = sequenceItem(ds, DCM_SharedFunctionalGroupsSequence, 0);
  DicomSlice base;
  base.file = file;
  base.rows = rows;
  base.columns = cols;
  base.instanceNumber = integer(ds, DCM_InstanceNumber, 0);
  base.hasPosition = vec3(ds, DCM_ImagePositionPatient, 0, base.position);
  Eigen::Vector3d r, c;
  if (vec3(ds, DCM_ImageOrientationPatient, 0, r) && vec3(ds, DCM_ImageOrientationPatient, 3, c)) {
    base.rowDir = r;
    base.columnDir = c;
    base.hasOrientation = true;
  }
  double ps0 = 0, ps1 = 0;
  if (number(ds, DCM_PixelSpacing, 0, ps0) && number(ds, DCM_PixelSpacing, 1, ps1))
    base.pixelSpacing = {ps1, ps0};
  else if (number(ds, DCM_ImagerPixelSpacing, 0, ps0) && number(ds, DCM_ImagerPixelSpacing, 1, ps1))
    base.pixelSpacing = {ps1, ps0};
  number(ds, DCM_RescaleSlope, 0, base.slope);
  number(ds, DCM_RescaleIntercept, 0, base.intercept);
  base.echo = integer(ds, DCM_EchoNumbers, -1);
  number(ds, DCM_EchoTime, 0, base.echoTime);
  base.temporal = integer(ds, DCM_TemporalPositionIdentifier, -1);
  number(ds, DCM_TriggerTime, 0, base.triggerTime);
  if (OFString kind; ds->findAndGetOFString(DCM_ImageType, kind, 2).good())
    base.imageKind = kind.c_str();
  if (double scale = 0; sop == UID_RTDoseStorage && number(ds, DCM_DoseGridScaling, 0, scale))
    base.slope = scale;

  // Legacy multi-frame stacks: RT dose grid offsets, or a uniform stack at the slice spacing.
  std::vector<double> frameOffsets;
  if (frames > 1) {
    for (unsigned long f = 0; f < static_cast<unsigned long>(frames); ++f) {
      double o = 0;
      if (!number(ds, DCM_GridFrameOffsetVector, f, o))
        break;
      frameOffsets.push_back(o);
    }
    if (frameOffsets.size() != static_cast<std::size_t>(frames))
      frameOffsets.clear();
  }

  std::vector<DicomSlice> out;
  out.reserve(static_cast<std::size_t>(frames));
  bool stackedWithoutPosition = false;
  double stackSpacing = 0;
  for (int f = 0; f < frames; ++f) {
    DicomSlice s = base;
    s.frame = f;
    FrameGroups g{sequenceItem(ds, DCM_PerFrameFunctionalGroupsSequence, f), shared, ds};
    g.find(DCM_PlanePositionSequence, [&](DcmItem *m) {
      return s.hasPosition = vec3(m, DCM_ImagePositionPatient, 0, s.position);
    });
    g.find(DCM_PlaneOrientationSequence, [&](DcmItem *m) {
      Eigen::Vector3d fr, fc;
      if (!vec3(m, DCM_ImageOrientationPatient, 0, fr) ||
          !vec3(m, DCM_ImageOrientationPatient, 3, fc))
        return false;
      s.rowDir = fr;
      s.columnDir = fc;
      return s.hasOrientation = true;
    });
    g.find(DCM_PixelMeasuresSequence, [&](DcmItem *m) {
      double a = 0, b = 0;
      if (!number(m, DCM_PixelSpacing, 0, a) || !number(m, DCM_PixelSpacing, 1, b))
        return false;
      s.pixelSpacing = {b, a};
      return true;
    });
    // Enhanced objects: the echo, the frame type and the temporal position of each frame.
    g.find(DCM_MREchoSequence,
           [&](DcmItem *m) { return number(m, DCM_EffectiveEchoTime, 0, s.echoTime); });
    for (const DcmTagKey &frameType : {DCM_MRImageFrameTypeSequence, DCM_CTImageFrameTypeSequence})
      g.find(frameType, [&](DcmItem *m) {
        OFString kind;
        if (m->findAndGetOFString(DCM_FrameType, kind, 2).bad())
          return false;
        s.imageKind = kind.c_str();
        return true;
      });
    g.find(DCM_FrameContentSequence, [&](DcmItem *m) {
      for (unsigned long i = 0;; ++i) {
        Uint32 v = 0;
        if (m->findAndGetUint32(DCM_DimensionIndexValues, v, i).bad())
          break;
        s.dimensionIndex.push_back(static_cast<int>(v));
      }
      Uint32 t = 0;
      if (m->findAndGetUint32(DCM_TemporalPositionIndex, t).bad())
        return !s.dimensionIndex.empty();
      s.temporal = static_cast<int>(t);
      return true;
    });
    g.find(DCM_PixelValueTransformationSequence, [&](DcmItem *m) {
      double slope = 1, icpt = 0;
      if (!number(m, DCM_RescaleSlope, 0, slope))
        return false;
      number(m, DCM_RescaleIntercept, 0, icpt);
      s.slope = slope;
      s.intercept = icpt;
      return true;
    });
    if (frames > 1 && g.perFrame == nullptr && base.hasPosition) {
      // No per-frame positions: offset each frame along the normal.
      const Eigen::Vector3d n = base.rowDir.cross(base.columnDir).normalized();
      if (!frameOffsets.empty()) {
        s.position = base.position + frameOffsets[static_cast<std::size_t>(f)] * n;
      } else {
        if (stackSpacing == 0 && !number(ds, DCM_SpacingBetweenSlices, 0, stackSpacing) &&
            !number(ds, DCM_SliceThickness, 0, stackSpacing))
          stackSpacing = 1.0;
        s.position = base.position + f * stackSpacing * n;
        stackedWithoutPosition = true;
      }
    }
    out.push_back(s);
  }
  if (stackedWithoutPosition) {
    std::ostringstream m;
    m << file << ": " << frames << " frames carry no positions; stacked " << stackSpacing
      << " mm apart along the slice normal";
    notes.push_back(m.str());
  }
  return out;
}

OFCondition loadFull(DcmFileFormat &ff, const std::string &file) {
  return ff.loadFile(file.c_str(), EXS_Unknown, EGL_noChange, DCM_MaxReadLength, ERM_autoDetect);
}

/// The referenced image files of a DICOMDIR, resolved against its folder.
Result<std::vector<std::string>> dicomdirFiles(const std::string &path) {
  DcmFileFormat ff;
  OFCondition c = ff.loadFile(path.c_str());
  if (c.bad())
    return makeError("DICOMDIR " + path + ": cannot read (" + std::string(c.text()) + ")");
  DcmDataset *ds = ff.getDataset();
  const fs::path dir = fs::path(path).parent_path();
  std::vector<std::string> files;
  DcmSequenceOfItems *seq = nullptr;
  if (ds->findAndGetSequence(DCM_DirectoryRecordSequence, seq).bad() || seq == nullptr)
    return makeError("DICOMDIR " + path + ": no directory records");
  for (unsigned long i = 0; i < seq->card(); ++i) {
    DcmItem *rec = seq->getItem(i);
    OFString id;
    if (rec == nullptr || rec->findAndGetOFStringArray(DCM_ReferencedFileID, id).bad() ||
        id.empty())
      continue;
    std::string rel(id.c_str());
    std::replace(rel.begin(), rel.end(), '\\', '/');
    fs::path p = dir / rel;
    std::error_code ec;
    if (!fs::exists(p, ec)) {
      // Media written on case-insensitive systems: try the other case.
      for (const std::string &alt : {lower(rel), std::string()}) {
        if (alt.empty())
          break;
        if (fs::exists(dir / alt, ec)) {
          p = dir / alt;
          break;
        }
      }
    }
    files.push_back(p.string());
  }
  if (files.empty())
    return makeError("DICOMDIR " + path + ": references no files");
  return files;
}

bool isDicomdir(const std::string &path) {
  const std::string name = fs::path(path).filename().string();
  if (lower(name) == "dicomdir")
    return true;
  return false;
}

} // namespace

bool looksLikeDicom(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return false;
  char head[132] = {};
  in.read(head, sizeof head);
  const auto got = in.gcount();
  if (got >= 132 && std::memcmp(head + 128, "DICM", 4) == 0)
    return true;
  // No preamble: a dataset starting with a group 0002 or 0008 element, little endian.
  if (got >= 8) {
    const auto group = static_cast<unsigned>(static_cast<unsigned char>(head[0])) |
                       (static_cast<unsigned>(static_cast<unsigned char>(head[1])) << 8u);
    const auto groupBE = (static_cast<unsigned>(static_cast<unsigned char>(head[0])) << 8u) |
                         static_cast<unsigned>(static_cast<unsigned char>(head[1]));
    return group == 0x0002 || group == 0x0008 || groupBE == 0x0008;
  }
  return false;
}

Result<DicomScan> scanDicom(const std::string &path, const ProgressSink &progress) {
  initDcmtk();
  std::error_code ec;
  if (!fs::exists(path, ec))
    return makeError("DICOM " + path + ": no such file or folder");
  std::vector<std::string> files;
  DicomScan scan;
  scan.path = path;
  if (fs::is_directory(path, ec)) {
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, ec);
    if (ec)
      return makeError("DICOM " + path + ": cannot list folder (" + ec.message() + ")");
    for (const fs::recursive_directory_iterator end; it != end; it.increment(ec)) {
      if (ec) {
        scan.skipped.push_back(path + ": " + ec.message());
        break;
      }
      std::error_code sec;
      const fs::path p = it->path();
      if (it->is_directory(sec))
        continue;
      if (!it->is_regular_file(sec)) {
        scan.skipped.push_back(p.string() + ": not a regular file");
        continue;
      }
      if (isDicomdir(p.string()))
        continue; // the files it references are found by the walk itself
      if (p.filename().string().front() == '.')
        continue; // hidden: a retrieve's marker, a file system's own (.DS_Store, ._*)
      files.push_back(p.string());
    }
    std::sort(files.begin(), files.end());
  } else if (isDicomdir(path)) {
    auto listed = dicomdirFiles(path);
    if (!listed)
      return listed.error();
    files = std::move(listed).value();
  } else {
    files.push_back(path);
  }

  std::map<std::string, DicomSeries> bySeries;
  std::map<std::string, std::vector<std::string>> notes;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (progress.cancelled())
      return makeError("cancelled");
    progress.report(static_cast<double>(i) / static_cast<double>(files.size()));
    const std::string &file = files[i];
    ++scan.filesExamined;
    std::error_code sec;
    const auto size = fs::file_size(file, sec);
    if (sec) {
      scan.skipped.push_back(file + ": cannot read (" + sec.message() + ")");
      continue;
    }
    if (size == 0) {
      scan.skipped.push_back(file + ": empty file");
      continue;
    }
    if (!looksLikeDicom(file)) {
      std::ifstream probe(file, std::ios::binary);
      scan.skipped.push_back(file + (probe ? ": not a DICOM file" : ": cannot be opened"));
      continue;
    }
    DcmFileFormat ff;
    OFCondition c = ff.loadFile(file.c_str(), EXS_Unknown, EGL_noChange, 4096, ERM_autoDetect);
    if (c.bad()) {
      scan.skipped.push_back(file + ": unreadable DICOM (" + std::string(c.text()) + ")");
      continue;
    }
    DcmDataset *ds = ff.getDataset();
    if (str(ff.getMetaInfo(), DCM_MediaStorageSOPClassUID) == UID_MediaStorageDirectoryStorage)
      continue;
    std::vector<std::string> fileNotes;
    auto slices = extractSlices(ds, file, fileNotes);
    if (!slices) {
      std::string msg = slices.error().message;
      if (msg.rfind("DICOM ", 0) == 0)
        msg = msg.substr(6);
      scan.skipped.push_back(msg);
      continue;
    }
    std::string uid = str(ds, DCM_SeriesInstanceUID);
    const std::string key = uid.empty() ? "(no SeriesInstanceUID) " + file : uid;
    auto [entry, inserted] = bySeries.try_emplace(key);
    if (inserted)
      readSeriesAttributes(ds, entry->second);
    for (DicomSlice &s : slices.value())
      entry->second.slices.push_back(std::move(s));
    for (std::string &n : fileNotes)
      notes[key].push_back(std::move(n));
  }
  for (auto &[key, whole] : bySeries)
    for (DicomSeries &s : splitVolumes(std::move(whole))) {
      s.geometry = planGeometry(s.slices);
      if (s.geometry)
        for (const std::string &n : notes[key])
          s.geometry.value().warnings.push_back(n);
      scan.series.push_back(std::move(s));
    }
  std::stable_sort(scan.series.begin(), scan.series.end(),
                   [](const DicomSeries &x, const DicomSeries &y) {
                     if (x.studyUid != y.studyUid)
                       return x.studyUid < y.studyUid;
                     if (x.seriesNumber != y.seriesNumber)
                       return x.seriesNumber < y.seriesNumber;
                     return x.description < y.description;
                   });
  progress.report(1.0);
  if (scan.series.empty()) {
    std::string msg = "DICOM " + path + ": no image series found (" +
                      std::to_string(scan.filesExamined) + " file(s) examined)";
    for (std::size_t i = 0; i < scan.skipped.size() && i < 5; ++i)
      msg += "\n  " + scan.skipped[i];
    if (scan.skipped.size() > 5)
      msg += "\n  ... and " + std::to_string(scan.skipped.size() - 5) + " more";
    return makeError(msg);
  }
  return scan;
}

Result<const DicomSeries *> selectSeries(const DicomScan &scan, std::string_view selector,
                                         int volume) {
  const auto entry = [](std::size_t i, const DicomSeries &s) {
    return "\n  " + std::to_string(i + 1) + ": " + s.modality + " \"" + s.description + "\"" +
           (s.volumes > 1 ? " volume " + std::to_string(s.volume) + " of " +
                                std::to_string(s.volumes) + " (" + s.volumeLabel + ")"
                          : std::string{}) +
           ", " + std::to_string(s.slices.size()) + " slice(s), " + s.seriesUid;
  };
  // Volume `volume` of the series of `s` (itself without a volume asked for).
  const auto pick = [&](const DicomSeries *s) -> Result<const DicomSeries *> {
    if (volume <= 0 || (s->volumes == 1 && volume == 1))
      return s;
    for (const DicomSeries &v : scan.series)
      if (v.seriesUid == s->seriesUid && v.volume == volume)
        return &v;
    return makeError("DICOM " + scan.path + ": series " + s->seriesUid + " has " +
                     std::to_string(s->volumes) + " volume(s), not a volume " +
                     std::to_string(volume));
  };
  if (selector.empty()) {
    if (scan.series.size() == 1)
      return pick(&scan.series.front());
    // One series split into its volumes: --volume chooses.
    const bool oneSeries =
        std::all_of(scan.series.begin(), scan.series.end(),
                    [&](const DicomSeries &s) { return s.seriesUid == scan.series[0].seriesUid; });
    if (oneSeries && volume > 0)
      return pick(&scan.series.front());
    std::string msg = "DICOM " + scan.path + ": holds " + std::to_string(scan.series.size()) +
                      (oneSeries ? " volumes of one series; choose one with --volume N or "
                                   "--series INDEX:"
                                 : " series; choose one with --series INDEX or UID:");
    for (std::size_t i = 0; i < scan.series.size(); ++i)
      msg += entry(i, scan.series[i]);
    return makeError(msg);
  }
  for (const DicomSeries &s : scan.series)
    if (s.seriesUid == selector) {
      if (s.volumes > 1 && volume <= 0) {
        std::string msg = "DICOM " + scan.path + ": series " + s.seriesUid + " holds " +
                          std::to_string(s.volumes) + " volumes; choose one with --volume N:";
        for (std::size_t i = 0; i < scan.series.size(); ++i)
          if (scan.series[i].seriesUid == s.seriesUid)
            msg += entry(i, scan.series[i]);
        return makeError(msg);
      }
      return pick(&s);
    }
  const std::string sel(selector);
  if (std::all_of(sel.begin(), sel.end(), [](unsigned char ch) { return std::isdigit(ch); }) &&
      sel.size() < 6) {
    const std::size_t index = std::stoul(sel);
    if (index >= 1 && index <= scan.series.size())
      return pick(&scan.series[index - 1]);
  }
  return makeError("DICOM " + scan.path + ": no series '" + sel + "' (there are " +
                   std::to_string(scan.series.size()) + "; give an index 1.." +
                   std::to_string(scan.series.size()) + " or a SeriesInstanceUID)");
}

Result<std::vector<float>> readDicomFrame(const std::string &file, int frame) {
  initDcmtk();
  DcmFileFormat ff;
  OFCondition c = loadFull(ff, file);
  if (c.bad())
    return makeError("DICOM " + file + ": unreadable (" + std::string(c.text()) + ")");
  std::vector<std::string> notes;
  auto slices = extractSlices(ff.getDataset(), file, notes);
  if (!slices)
    return slices.error();
  if (frame < 0 || static_cast<std::size_t>(frame) >= slices.value().size())
    return makeError("DICOM " + file + ": no frame " + std::to_string(frame + 1));
  return decodeDicomFrame(ff.getDataset(), slices.value()[static_cast<std::size_t>(frame)], file);
}

Result<ScalarVolume> loadDicomSeries(const DicomSeries &series, const ProgressSink &progress) {
  initDcmtk();
  // Messages name the file when the series is one (multi-frame) file, else its folder.
  const bool oneFile =
      !series.slices.empty() &&
      std::all_of(series.slices.begin(), series.slices.end(),
                  [&](const DicomSlice &x) { return x.file == series.slices[0].file; });
  const std::string name = series.slices.empty() ? std::string("(empty series)")
                           : oneFile             ? series.slices[0].file
                                     : fs::path(series.slices[0].file).parent_path().string();
  const std::string where = "DICOM series " + series.seriesUid + " in " + name + ": ";
  if (!series.geometry)
    return makeError(where + series.geometry.error().message);
  const DicomGeometry &g = series.geometry.value();
  auto samples = checkedSampleCount(g.dims);
  if (!samples)
    return makeError(where + samples.error().message);

  ScalarVolume vol;
  vol.dims = g.dims;
  vol.placement = g.placement;
  vol.source = name;
  vol.warnings = g.warnings;
  if (Status a = detail::allocateSamples(vol.data, samples.value()); !a)
    return makeError(where + a.error().message);
  std::fill(vol.data.begin(), vol.data.end(), std::numeric_limits<float>::quiet_NaN());
  vol.metadata["modality"] = series.modality;
  vol.metadata["series.description"] = series.description;
  vol.metadata["series.uid"] = series.seriesUid;
  if (series.volumes > 1) {
    vol.metadata["series.volume"] =
        std::to_string(series.volume) + "/" + std::to_string(series.volumes);
    vol.metadata["series.volume.label"] = series.volumeLabel;
  }
  vol.metadata["series.date"] = series.date;
  vol.metadata["patient.position"] = series.patientPosition;
  if (series.windowWidth > 0.0) {
    vol.metadata["window.center"] = std::to_string(series.windowCenter);
    vol.metadata["window.width"] = std::to_string(series.windowWidth);
  }
  vol.metadata["transfer.syntax"] = series.transferSyntax;
  for (const auto &[keyword, v] : series.patientStudy)
    vol.metadata["dicom." + keyword] = v;
  if (series.modality == "CT")
    vol.metadata["units"] = "HU";

  // Decoded-slice cache: the two slices bracketing the current output plane, and one loaded file.
  std::map<std::size_t, std::vector<float>> cache;
  std::string loadedFile;
  auto fileFormat = std::make_unique<DcmFileFormat>();
  auto slice = [&](std::size_t k) -> Result<const std::vector<float> *> {
    if (auto it = cache.find(k); it != cache.end())
      return &it->second;
    const DicomSlice &s = series.slices[k];
    if (s.file != loadedFile) {
      fileFormat = std::make_unique<DcmFileFormat>();
      loadedFile.clear();
      OFCondition c = loadFull(*fileFormat, s.file);
      if (c.bad())
        return makeError("DICOM " + s.file + ": unreadable (" + std::string(c.text()) + ")");
      loadedFile = s.file;
    }
    auto px = decodeDicomFrame(fileFormat->getDataset(), s, s.file);
    if (!px)
      return px.error();
    while (cache.size() >= 2)
      cache.erase(cache.begin());
    return &cache.emplace(k, std::move(px).value()).first->second;
  };

  const std::size_t nx = static_cast<std::size_t>(g.dims[0]);
  const std::size_t ny = static_cast<std::size_t>(g.dims[1]);
  const std::size_t plane = nx * ny;
  const int cols = series.slices[0].columns, rows = series.slices[0].rows;
  const Eigen::Vector3d r = g.placement.direction.col(0), c = g.placement.direction.col(1),
                        n = g.placement.direction.col(2);
  // Slice frames relative to the grid origin, in millimetres along r, c and n.
  std::vector<Eigen::Vector3d> at(series.slices.size());
  for (std::size_t k = 0; k < at.size(); ++k) {
    const Eigen::Vector3d d = series.slices[k].position - g.placement.origin;
    at[k] = {d.dot(r), d.dot(c), d.dot(n)};
  }
  const double dx = g.placement.spacing[0], dy = g.placement.spacing[1],
               dz = g.placement.spacing[2];
  float lowest = std::numeric_limits<float>::infinity();
  std::size_t k = 0;
  for (int z = 0; z < g.dims[2]; ++z) {
    if (progress.cancelled())
      return makeError("cancelled");
    progress.report(static_cast<double>(z) / g.dims[2]);
    float *out = vol.data.data() + static_cast<std::size_t>(z) * plane;
    if (!g.resampled) {
      auto px = slice(static_cast<std::size_t>(z));
      if (!px)
        return px.error();
      std::copy(px.value()->begin(), px.value()->end(), out);
      for (float v : *px.value())
        lowest = std::min(lowest, v);
      continue;
    }
    const double wz = z * dz;
    while (k + 2 < at.size() && at[k + 1][2] <= wz)
      ++k;
    const double span = at[k + 1][2] - at[k][2];
    const double t = std::clamp((wz - at[k][2]) / span, 0.0, 1.0);
    const std::size_t ks[2] = {k, k + 1};
    const double weights[2] = {1.0 - t, t};
    std::fill(out, out + plane, 0.0f);
    std::vector<float> coverage(plane, 0.0f);
    for (int e = 0; e < 2; ++e) {
      if (weights[e] == 0.0)
        continue;
      auto px = slice(ks[e]);
      if (!px)
        return px.error();
      const std::vector<float> &img = *px.value();
      for (float v : img)
        lowest = std::min(lowest, v);
      const Eigen::Vector3d &o = at[ks[e]];
      const double we = weights[e];
#pragma omp parallel for schedule(static)
      for (std::size_t y = 0; y < ny; ++y) {
        const double fy = (static_cast<double>(y) * dy - o[1]) / dy;
        if (fy < -1e-6 || fy > rows - 1 + 1e-6)
          continue;
        const int y0 = std::clamp(static_cast<int>(std::floor(fy)), 0, std::max(rows - 2, 0));
        const double ty = std::clamp(fy - y0, 0.0, 1.0);
        for (std::size_t x = 0; x < nx; ++x) {
          const double fx = (static_cast<double>(x) * dx - o[0]) / dx;
          if (fx < -1e-6 || fx > cols - 1 + 1e-6)
            continue;
          const int x0 = std::clamp(static_cast<int>(std::floor(fx)), 0, std::max(cols - 2, 0));
          const double tx = std::clamp(fx - x0, 0.0, 1.0);
          const std::size_t i00 = static_cast<std::size_t>(y0) * cols + x0;
          const int x1 = std::min(x0 + 1, cols - 1), y1 = std::min(y0 + 1, rows - 1);
          const double v0 =
              img[i00] * (1 - tx) + img[static_cast<std::size_t>(y0) * cols + x1] * tx;
          const double v1 = img[static_cast<std::size_t>(y1) * cols + x0] * (1 - tx) +
                            img[static_cast<std::size_t>(y1) * cols + x1] * tx;
          out[y * nx + x] += static_cast<float>(we * (v0 * (1 - ty) + v1 * ty));
          coverage[y * nx + x] += static_cast<float>(we);
        }
      }
    }
    for (std::size_t i = 0; i < plane; ++i)
      out[i] =
          coverage[i] > 0.999f ? out[i] : std::numeric_limits<float>::quiet_NaN(); // filled below
  }
  // Grid points that no slice covers (the wedges a tilt correction opens) get the background.
  for (float &v : vol.data)
    if (std::isnan(v))
      v = lowest;
  progress.report(1.0);
  return vol;
}

} // namespace btv
