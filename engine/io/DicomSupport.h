#pragma once
/// @file DicomSupport.h
/// @brief Small readers of DCMTK datasets that the DICOM import's files share: an attribute as
/// text, a number, a vector, an integer, a sequence's item, a transfer syntax's name. Internal
/// to the import; include after DCMTK's osconfig.h.

#include <dcmtk/config/osconfig.h> // must come first

#include <dcmtk/dcmdata/dcitem.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include <Eigen/Core>

#include <cmath>
#include <string>

namespace btv::dicom {

inline std::string str(DcmItem *item, const DcmTagKey &tag) {
  OFString s;
  if (item != nullptr && item->findAndGetOFStringArray(tag, s).good())
    return std::string(s.c_str());
  return {};
}

inline bool number(DcmItem *item, const DcmTagKey &tag, unsigned long pos, double &out) {
  Float64 v = 0;
  if (item == nullptr || item->findAndGetFloat64(tag, v, pos).bad() || !std::isfinite(v))
    return false;
  out = v;
  return true;
}

inline bool vec3(DcmItem *item, const DcmTagKey &tag, unsigned long first, Eigen::Vector3d &out) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i)
    if (!number(item, tag, first + static_cast<unsigned long>(i), v[i]))
      return false;
  out = v;
  return true;
}

inline int integer(DcmItem *item, const DcmTagKey &tag, int fallback) {
  Sint32 i = 0;
  if (item != nullptr && item->findAndGetSint32(tag, i).good())
    return static_cast<int>(i);
  double v = 0;
  if (!number(item, tag, 0, v) || std::abs(v) > 2.0e9)
    return fallback;
  return static_cast<int>(v);
}

inline DcmItem *sequenceItem(DcmItem *item, const DcmTagKey &seq, long index) {
  DcmItem *out = nullptr;
  if (item == nullptr || item->findAndGetSequenceItem(seq, out, index).bad())
    return nullptr;
  return out;
}

inline std::string xferName(E_TransferSyntax xs) {
  DcmXfer x(xs);
  return std::string(x.getXferName()) + " (" + x.getXferID() + ")";
}

} // namespace btv::dicom
