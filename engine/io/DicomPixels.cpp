#include "io/DicomPixels.h"

#include "io/DicomSupport.h"

#include <dcmtk/dcmdata/dccodec.h>
#include <dcmtk/dcmdata/dcdatset.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcpixel.h>
#include <dcmtk/dcmdata/dcpixseq.h>
#include <dcmtk/dcmdata/dcpxitem.h>
#include <dcmtk/dcmdata/dcvr.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace btv {

namespace {

using dicom::str;
using dicom::xferName;

/// Largest decoded frame accepted: 16384 x 16384 pixels of 32 bits. A compressed frame is
/// decoded into a buffer of this size before its data can be checked.
constexpr std::uint32_t kMaxFrameBytes = 1u << 30;

/// Checks the RLE header of a frame before DCMTK decodes it: DCMTK's RLE decoder trusts the
/// segment offsets and reads out of bounds when they point past the fragment.
Status checkRleFrame(DcmPixelData *pixels, int frame, unsigned bytesPerSample) {
  DcmPixelSequence *seq = nullptr;
  if (pixels->getEncapsulatedRepresentation(EXS_RLELossless, nullptr, seq).bad() || seq == nullptr)
    return makeError("RLE pixel data has no fragments");
  DcmPixelItem *item = nullptr;
  if (seq->card() < static_cast<unsigned long>(frame) + 2 ||
      seq->getItem(item, static_cast<unsigned long>(frame) + 1).bad() || item == nullptr)
    return makeError("RLE pixel data has no fragment for frame " + std::to_string(frame + 1));
  Uint8 *data = nullptr;
  const Uint32 length = item->getLength();
  if (length < 64 || item->getUint8Array(data).bad() || data == nullptr)
    return makeError("RLE fragment of frame " + std::to_string(frame + 1) +
                     " is shorter than its 64-byte header");
  auto le32 = [&](std::size_t at) {
    return static_cast<std::uint32_t>(data[at]) | (static_cast<std::uint32_t>(data[at + 1]) << 8) |
           (static_cast<std::uint32_t>(data[at + 2]) << 16) |
           (static_cast<std::uint32_t>(data[at + 3]) << 24);
  };
  const std::uint32_t segments = le32(0);
  if (segments != bytesPerSample)
    return makeError("RLE frame " + std::to_string(frame + 1) + " has " + std::to_string(segments) +
                     " segments where " + std::to_string(bytesPerSample) + " are expected");
  std::uint32_t previous = 0;
  for (std::uint32_t i = 0; i < segments; ++i) {
    const std::uint32_t offset = le32(4 + 4 * i);
    if (offset < 64 || offset >= length || (i > 0 && offset <= previous) ||
        (i == 0 && offset != 64))
      return makeError("RLE frame " + std::to_string(frame + 1) +
                       " has a corrupt segment offset (" + std::to_string(offset) + " in a " +
                       std::to_string(length) + "-byte fragment)");
    previous = offset;
  }
  return Ok{};
}

/// Decodes frame `frame` of a loaded dataset to float (rescaled, MONOCHROME1 inverted).
} // namespace

Result<std::vector<float>> decodeDicomFrame(DcmDataset *ds, const DicomSlice &s,
                                            const std::string &file) {
  const std::string where = "DICOM " + file + ": ";
  const E_TransferSyntax xs = ds->getOriginalXfer();
  DcmXfer xfer(xs);
  if (xfer.isEncapsulated() && !DcmCodecList::canChangeCoding(xs, EXS_LittleEndianExplicit))
    return makeError(where + "transfer syntax " + xferName(xs) +
                     " cannot be decoded (no decoder for it in this build); convert the file "
                     "to an uncompressed or JPEG/JPEG-LS/RLE syntax first");
  Uint16 bitsAllocated = 0, bitsStored = 0, highBit = 0, pixelRep = 0;
  ds->findAndGetUint16(DCM_BitsAllocated, bitsAllocated);
  if (ds->findAndGetUint16(DCM_BitsStored, bitsStored).bad())
    bitsStored = bitsAllocated;
  if (ds->findAndGetUint16(DCM_HighBit, highBit).bad())
    highBit = static_cast<Uint16>(bitsStored - 1);
  ds->findAndGetUint16(DCM_PixelRepresentation, pixelRep);
  if (bitsAllocated != 8 && bitsAllocated != 16 && bitsAllocated != 32)
    return makeError(where + "BitsAllocated " + std::to_string(bitsAllocated) +
                     " is not supported (8, 16 and 32 are)");
  if (bitsStored == 0 || bitsStored > bitsAllocated || highBit >= bitsAllocated ||
      highBit + 1 < bitsStored)
    return makeError(where + "inconsistent BitsStored " + std::to_string(bitsStored) +
                     " / HighBit " + std::to_string(highBit) + " for BitsAllocated " +
                     std::to_string(bitsAllocated));
  const std::string photometric = str(ds, DCM_PhotometricInterpretation);
  if (!photometric.empty() && photometric != "MONOCHROME1" && photometric != "MONOCHROME2")
    return makeError(where + "photometric interpretation " + photometric +
                     " is not supported (greyscale MONOCHROME1/2 only)");

  DcmElement *element = nullptr;
  if (ds->findAndGetElement(DCM_PixelData, element).bad() || element == nullptr)
    return makeError(where + "no pixel data");
  // A damaged file can carry (7FE0,0010) with a VR other than OB/OW (OL, say); DCMTK then
  // parses it as a plain element, not a DcmPixelData, and it has no frames to decode.
  auto *pixels = dynamic_cast<DcmPixelData *>(element);
  if (pixels == nullptr)
    return makeError(where + "pixel data has value representation " +
                     std::string(DcmVR(element->getVR()).getVRName()) +
                     ", not OB or OW; the file is damaged or not an image");
  const std::size_t count = static_cast<std::size_t>(s.rows) * static_cast<std::size_t>(s.columns);
  const std::size_t bytesPer = bitsAllocated / 8u;
  Uint32 frameSize = 0;
  if (pixels->getUncompressedFrameSize(ds, frameSize).bad() || frameSize < count * bytesPer)
    return makeError(where + "cannot work out the frame size");
  if (frameSize > kMaxFrameBytes)
    return makeError(where + "a frame of " + std::to_string(s.columns) + "x" +
                     std::to_string(s.rows) + " pixels (" + std::to_string(frameSize >> 20) +
                     " MiB) is larger than this reader accepts (" +
                     std::to_string(kMaxFrameBytes >> 20) + " MiB)");
  if (!xfer.isEncapsulated()) {
    const std::uint64_t need = static_cast<std::uint64_t>(s.frame + 1) * count * bytesPer;
    if (element->getLength() < need)
      return makeError(where + "pixel data is truncated: " + std::to_string(element->getLength()) +
                       " bytes where frame " + std::to_string(s.frame + 1) + " needs " +
                       std::to_string(need));
  }
  if (xs == EXS_RLELossless)
    if (Status ok = checkRleFrame(pixels, s.frame, static_cast<unsigned>(bytesPer)); !ok)
      return makeError(where + ok.error().message);
  std::vector<unsigned char> buffer(frameSize + 1u);
  Uint32 startFragment = 0;
  OFString colorModel;
  OFCondition cond = pixels->getUncompressedFrame(ds, static_cast<Uint32>(s.frame), startFragment,
                                                  buffer.data(), frameSize, colorModel);
  if (cond.bad())
    return makeError(where + "cannot decode frame " + std::to_string(s.frame + 1) + " (" +
                     xferName(xs) + "): " + cond.text());

  const unsigned shift = static_cast<unsigned>(highBit + 1 - bitsStored);
  const std::uint32_t mask =
      bitsStored >= 32 ? 0xffffffffu : ((std::uint32_t{1} << bitsStored) - 1u);
  const bool isSigned = pixelRep == 1;
  const double storedMin = isSigned ? -std::ldexp(1.0, bitsStored - 1) : 0.0;
  const double storedMax =
      isSigned ? std::ldexp(1.0, bitsStored - 1) - 1.0 : std::ldexp(1.0, bitsStored) - 1.0;
  const bool invert = photometric == "MONOCHROME1";
  std::vector<float> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t raw = 0;
    if (bytesPer == 1) {
      raw = buffer[i];
    } else if (bytesPer == 2) {
      Uint16 v;
      std::memcpy(&v, buffer.data() + 2 * i, 2);
      raw = v;
    } else {
      Uint32 v;
      std::memcpy(&v, buffer.data() + 4 * i, 4);
      raw = v;
    }
    std::uint32_t bits = (raw >> shift) & mask;
    double v;
    if (isSigned && bitsStored < 32 && (bits & (std::uint32_t{1} << (bitsStored - 1))) != 0)
      v = static_cast<double>(bits) - std::ldexp(1.0, bitsStored);
    else if (isSigned && bitsStored == 32)
      v = static_cast<double>(static_cast<std::int32_t>(bits));
    else
      v = static_cast<double>(bits);
    if (invert)
      v = storedMax + storedMin - v;
    out[i] = static_cast<float>(s.slope * v + s.intercept);
  }
  return out;
}

} // namespace btv
