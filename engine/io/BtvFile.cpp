#include "io/BtvFile.h"

#include "core/Bricks.h"
#include "io/ByteSource.h"

#include <zlib.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace btv {

namespace {

constexpr std::array<unsigned char, 8> kMagic{0x89, 'B', 'T', 'V', '\r', '\n', 0x1a, '\n'};
constexpr std::uint64_t kMaxMetaBytes = 1u << 20;

// ---- writing ---------------------------------------------------------------------------------

class ChunkWriter {
public:
  explicit ChunkWriter(std::ofstream &out) : m_out(out) {}
  void begin(const char tag[4]) {
    std::memcpy(m_tag, tag, 4);
    m_buf.clear();
  }
  template <typename T> void put(const T &v) {
    const auto *p = reinterpret_cast<const unsigned char *>(&v);
    m_buf.insert(m_buf.end(), p, p + sizeof(T));
  }
  void putBytes(const void *p, std::size_t n) {
    const auto *b = static_cast<const unsigned char *>(p);
    m_buf.insert(m_buf.end(), b, b + n);
  }
  void end() { writeChunk(m_tag, m_buf.data(), m_buf.size()); }
  /// A large payload written in pieces: its length first, then stream() them, then endStream().
  void beginStream(const char tag[4], std::uint64_t n) {
    m_out.write(tag, 4);
    m_out.write(reinterpret_cast<const char *>(&n), sizeof n);
    m_crc = crc32(0L, reinterpret_cast<const Bytef *>(tag), 4);
  }
  void stream(const void *data, std::uint64_t n) {
    m_crc = crc32(m_crc, static_cast<const Bytef *>(data), static_cast<uInt>(n));
    m_out.write(static_cast<const char *>(data), static_cast<std::streamsize>(n));
  }
  void endStream() {
    const auto c = static_cast<std::uint32_t>(m_crc);
    m_out.write(reinterpret_cast<const char *>(&c), sizeof c);
  }
  // Large payloads are written straight from their storage.
  void writeChunk(const char tag[4], const void *data, std::uint64_t n) {
    m_out.write(tag, 4);
    m_out.write(reinterpret_cast<const char *>(&n), sizeof n);
    uLong crc = crc32(0L, reinterpret_cast<const Bytef *>(tag), 4);
    const auto *p = static_cast<const unsigned char *>(data);
    std::uint64_t left = n;
    while (left > 0) {
      const auto step = static_cast<uInt>(std::min<std::uint64_t>(left, 1u << 30));
      crc = crc32(crc, p, step);
      m_out.write(reinterpret_cast<const char *>(p), step);
      p += step;
      left -= step;
    }
    const auto c = static_cast<std::uint32_t>(crc);
    m_out.write(reinterpret_cast<const char *>(&c), sizeof c);
  }

private:
  std::ofstream &m_out;
  char m_tag[4]{};
  std::vector<unsigned char> m_buf;
  uLong m_crc = 0;
};

// ---- reading ---------------------------------------------------------------------------------

// Files and memory through the byte source every reader uses: exact reads, seeking skips, and
// the bytes remaining (known for both), which bound every chunk before it is allocated.
using detail::ByteSource;
using detail::readExact;

// Cursor over a small in-memory chunk payload.
class Cursor {
public:
  explicit Cursor(const std::vector<unsigned char> &b) : m_b(b) {}
  template <typename T> bool get(T &v) {
    if (m_pos + sizeof(T) > m_b.size())
      return false;
    std::memcpy(&v, m_b.data() + m_pos, sizeof(T));
    m_pos += sizeof(T);
    return true;
  }

private:
  const std::vector<unsigned char> &m_b;
  std::size_t m_pos = 0;
};

struct Parsed {
  BtvHeader header;
  std::vector<IVec3> points;
  std::vector<std::array<IVec3, 4>> tets;
  std::optional<BTVolume::Pruning> pruning;
  std::optional<BTVolume::Coverage> coverage; ///< BRIK: an on-demand volume (version 2)
  BTVolume volume;
  bool haveWeights = false;
};

std::string tagName(const char t[4]) {
  std::string s(t, 4);
  for (char &c : s)
    if (c < 32 || c > 126)
      c = '?';
  return s;
}

Status parseHead(const std::vector<unsigned char> &b, BtvHeader &h, const std::string &name) {
  Cursor c(b);
  std::uint8_t part = 0, cont = 0, prec = 0, reserved = 0;
  std::uint32_t types = 0, tets = 0;
  bool ok = c.get(h.version);
  for (int i = 0; i < 3; ++i)
    ok = ok && c.get(h.dims[i]);
  for (int i = 0; i < 3; ++i)
    ok = ok && c.get(h.latticeOffset[i]);
  for (int i = 0; i < 3; ++i)
    ok = ok && c.get(h.placement.spacing[i]);
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row)
      ok = ok && c.get(h.placement.direction(row, col));
  for (int i = 0; i < 3; ++i)
    ok = ok && c.get(h.placement.origin[i]);
  ok = ok && c.get(part) && c.get(cont) && c.get(prec) && c.get(reserved) && c.get(types) &&
       c.get(tets) && c.get(h.weightCount);
  if (!ok)
    return makeError("BTV " + name + ": header chunk is too short");
  if (h.version == 0 || h.version > kBtvFormatVersion)
    return makeError("BTV " + name + ": format version " + std::to_string(h.version) +
                     " is not supported (this build reads up to " +
                     std::to_string(kBtvFormatVersion) + ")");
  if (part > 2 || cont > 2 || prec > 1)
    return makeError("BTV " + name + ": unknown partition, continuity or precision code");
  h.partition = static_cast<PartitionKind>(part);
  h.continuity = static_cast<Continuity>(cont);
  h.precision = static_cast<Precision>(prec);
  if ((h.dims.array() < 1).any() || (h.dims.array() > (1 << 16)).any()) {
    std::ostringstream m;
    m << "BTV " << name << ": invalid dims " << h.dims[0] << "x" << h.dims[1] << "x" << h.dims[2];
    return makeError(m.str());
  }
  const Partition &p = Partition::get(h.partition);
  if (static_cast<int>(types) != p.pointTypeCount() || static_cast<int>(tets) != p.tetCount())
    return makeError("BTV " + name + ": point or tetrahedron count does not match partition " +
                     std::string(toString(h.partition)));
  const std::uint64_t expect =
      static_cast<std::uint64_t>(h.dims[0] + 1) * (h.dims[1] + 1) * (h.dims[2] + 1) * types;
  if (h.weightCount != expect)
    return makeError("BTV " + name + ": weight count " + std::to_string(h.weightCount) +
                     " does not match the dims (expected " + std::to_string(expect) + ")");
  return Ok{};
}

void parseMeta(const std::vector<unsigned char> &b, std::map<std::string, std::string> &meta) {
  std::istringstream in(std::string(b.begin(), b.end()));
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos)
      meta[line.substr(0, eq)] = line.substr(eq + 1);
  }
}

Status parsePrune(const std::vector<unsigned char> &b, BTVolume::Pruning &pr, const BtvHeader &h,
                  const std::string &name) {
  Cursor c(b);
  std::int32_t brick = 0;
  bool ok = c.get(pr.background) && c.get(pr.epsilon) && c.get(brick);
  for (int i = 0; i < 3; ++i)
    ok = ok && c.get(pr.brickDims[i]);
  if (!ok || brick < 1 || (pr.brickDims.array() < 1).any())
    return makeError("BTV " + name + ": malformed pruning chunk");
  pr.brickSize = brick;
  if (pr.brickDims != brickGrid(h.dims, brick))
    return makeError("BTV " + name + ": pruning brick grid does not match the dims");
  const std::size_t n =
      static_cast<std::size_t>(pr.brickDims[0]) * pr.brickDims[1] * pr.brickDims[2];
  pr.keep.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    if (!c.get(pr.keep[i]))
      return makeError("BTV " + name + ": pruning chunk is truncated");
  return Ok{};
}

Status parseBricks(const std::vector<unsigned char> &b, BTVolume::Coverage &cov, const BtvHeader &h,
                   const std::string &name) {
  Cursor c(b);
  std::int32_t brick = 0;
  IVec3 grid;
  std::uint32_t isos = 0;
  bool ok = c.get(brick) && c.get(grid[0]) && c.get(grid[1]) && c.get(grid[2]) && c.get(isos);
  if (!ok || brick < 1 || brick > 16 || isos > 64)
    return makeError("BTV " + name + ": malformed brick chunk");
  if (grid != brickGrid(h.dims, brick))
    return makeError("BTV " + name + ": brick grid does not match the dims");
  cov.brickSize = brick;
  cov.isovalues.resize(isos);
  for (float &v : cov.isovalues)
    if (!c.get(v))
      return makeError("BTV " + name + ": brick chunk is truncated");
  auto present = std::make_shared<std::vector<std::uint8_t>>(static_cast<std::size_t>(grid[0]) *
                                                             grid[1] * grid[2]);
  for (auto &p : *present) {
    if (!c.get(p))
      return makeError("BTV " + name + ": brick chunk is truncated");
    cov.converted += p != 0 ? 1 : 0;
  }
  cov.present = std::move(present);
  return Ok{};
}

/// An on-demand volume's weights in the file: the runs of its converted bricks, row by row.
template <typename F>
void forEachStoredRun(const BtvHeader &h, const BTVolume::Coverage &cov, F run) {
  const IVec3 sd = h.dims + IVec3::Ones();
  const IVec3 grid = brickGrid(h.dims, cov.brickSize);
  std::vector<std::pair<int, int>> segments;
  for (int z = 0; z < sd[2]; ++z)
    for (int y = 0; y < sd[1]; ++y) {
      brickRowSegments(*cov.present, grid, cov.brickSize, sd[0], y, z, segments);
      const std::uint64_t row = (static_cast<std::uint64_t>(z) * sd[1] + y) * sd[0];
      for (const auto &[x0, x1] : segments)
        run(row + static_cast<std::uint64_t>(x0), static_cast<std::uint64_t>(x1 - x0));
    }
}

/// Bytes of the weights an on-demand volume stores: its runs' voxels times `types` times `elem`.
std::uint64_t storedWeightBytes(const BtvHeader &h, const BTVolume::Coverage &cov,
                                std::uint64_t types, std::uint64_t elem) {
  std::uint64_t bytes = 0;
  forEachStoredRun(h, cov, [&](std::uint64_t, std::uint64_t n) { bytes += n * types * elem; });
  return bytes;
}

Status parse(ByteSource &src, const std::string &name, Parsed &out, bool headerOnly,
             const ProgressSink &progress) {
  std::array<unsigned char, 8> magic{};
  if (!readExact(src, magic.data(), magic.size()) || magic != kMagic)
    return makeError("BTV " + name + ": not a .btv file (bad signature)");
  bool haveHead = false, haveEnd = false;
  while (!haveEnd) {
    char tag[4];
    std::uint64_t len = 0;
    if (!readExact(src, tag, 4) || !readExact(src, &len, sizeof len))
      return makeError("BTV " + name + ": file is truncated (missing chunk or end marker)");
    const std::string t = tagName(tag);
    const std::uint64_t remaining = src.remaining().value_or(0);
    if (len > remaining || remaining - len < 4)
      return makeError("BTV " + name + ": file is truncated (chunk " + t + " claims " +
                       std::to_string(len) + " bytes, " + std::to_string(remaining) + " remain)");
    if (!haveHead && t != "HEAD")
      return makeError("BTV " + name + ": first chunk is " + t + ", expected HEAD");
    uLong crc = crc32(0L, reinterpret_cast<const Bytef *>(tag), 4);
    std::vector<unsigned char> small;
    if (t == "WGHT") {
      if (headerOnly) {
        if (auto skipped = src.skip(len + 4); !skipped || skipped.value() != len + 4)
          return makeError("BTV " + name + ": cannot skip weights");
        continue;
      }
      const std::uint64_t elem = out.header.precision == Precision::Float16 ? 2 : 4;
      const std::uint64_t types =
          static_cast<std::uint64_t>(Partition::get(out.header.partition).pointTypeCount());
      const std::uint64_t bytes = out.coverage
                                      ? storedWeightBytes(out.header, *out.coverage, types, elem)
                                      : out.header.weightCount * elem;
      if (len != bytes)
        return makeError("BTV " + name + ": weight chunk has " + std::to_string(len) +
                         " bytes, the header implies " + std::to_string(bytes));
      out.volume = BTVolume(out.header.partition, out.header.dims, out.header.latticeOffset,
                            out.header.continuity, out.header.precision);
      auto *dst = out.header.precision == Precision::Float16
                      ? reinterpret_cast<unsigned char *>(out.volume.weights16().data())
                      : reinterpret_cast<unsigned char *>(out.volume.weights32().data());
      if (out.coverage) {
        // Only the converted bricks' runs are stored; the rest stays zero (and unallocated).
        bool whole = true;
        forEachStoredRun(out.header, *out.coverage, [&](std::uint64_t first, std::uint64_t n) {
          unsigned char *at = dst + first * types * elem;
          const std::uint64_t step = n * types * elem;
          if (!whole || !readExact(src, at, step)) {
            whole = false;
            return;
          }
          crc = crc32(crc, at, static_cast<uInt>(step));
        });
        if (!whole)
          return makeError("BTV " + name + ": weight data is truncated");
      }
      std::uint64_t left = out.coverage ? 0 : len;
      while (left > 0) {
        if (progress.cancelled())
          return makeError("BTV " + name + ": cancelled");
        const auto step = static_cast<uInt>(std::min<std::uint64_t>(left, 64u << 20));
        if (!readExact(src, dst, step))
          return makeError("BTV " + name + ": weight data is truncated");
        crc = crc32(crc, dst, step);
        dst += step;
        left -= step;
        progress.report(1.0 - static_cast<double>(left) / static_cast<double>(len));
      }
      out.haveWeights = true;
    } else {
      if (len > kMaxMetaBytes && t != "PRUN" && t != "BRIK")
        return makeError("BTV " + name + ": chunk " + t + " is implausibly large");
      small.resize(len);
      if (!readExact(src, small.data(), len))
        return makeError("BTV " + name + ": chunk " + t + " is truncated");
      if (len > 0) // crc32 with a null buffer would reset the checksum
        crc = crc32(crc, small.data(), static_cast<uInt>(len));
    }
    std::uint32_t stored = 0;
    if (!readExact(src, &stored, sizeof stored))
      return makeError("BTV " + name + ": file is truncated (chunk " + t + " has no checksum)");
    if (stored != static_cast<std::uint32_t>(crc))
      return makeError("BTV " + name + ": checksum mismatch in chunk " + t + " (file is corrupt)");

    if (t == "HEAD") {
      if (auto st = parseHead(small, out.header, name); !st)
        return st;
      haveHead = true;
    } else if (t == "PNTS") {
      Cursor c(small);
      const Partition &p = Partition::get(out.header.partition);
      for (int i = 0; i < p.pointTypeCount(); ++i) {
        IVec3 v;
        if (!c.get(v[0]) || !c.get(v[1]) || !c.get(v[2]))
          return makeError("BTV " + name + ": point table is truncated");
        if (v != p.pointType(i))
          return makeError("BTV " + name + ": point table does not match partition " +
                           std::string(toString(out.header.partition)));
      }
    } else if (t == "META") {
      parseMeta(small, out.header.metadata);
    } else if (t == "PRUN") {
      BTVolume::Pruning pr;
      if (auto st = parsePrune(small, pr, out.header, name); !st)
        return st;
      out.pruning = std::move(pr);
      out.header.pruned = true;
    } else if (t == "BRIK") {
      if (out.haveWeights)
        return makeError("BTV " + name + ": brick chunk after the weights");
      BTVolume::Coverage cov;
      if (auto st = parseBricks(small, cov, out.header, name); !st)
        return st;
      out.coverage = std::move(cov);
    } else if (t == "IEND") {
      haveEnd = true;
    }
    // Unknown chunks (including TETS, which readers can derive) are skipped after their CRC check.
  }
  if (!headerOnly && !out.haveWeights)
    return makeError("BTV " + name + ": no weight chunk");
  return Ok{};
}

Result<BTVolume> finish(Parsed &p) {
  p.volume.placement = p.header.placement;
  p.volume.metadata = std::move(p.header.metadata);
  // The scan's orientation was a guess (Placement::assumed), kept as metadata.
  p.volume.placement.assumed = p.volume.metadata.count("placement.assumed") != 0;
  p.volume.pruning = std::move(p.pruning);
  p.volume.coverage = std::move(p.coverage);
  return std::move(p.volume);
}

} // namespace

Status writeBtv(const BTVolume &v, const std::string &path) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      return makeError("BTV " + path + ": cannot open for writing");
    out.write(reinterpret_cast<const char *>(kMagic.data()), kMagic.size());
    ChunkWriter w(out);
    const Partition &p = v.partition();

    w.begin("HEAD");
    // Version 2 for an on-demand volume (BRIK); a dense one stays readable by version-1 readers.
    w.put(v.coverage ? kBtvFormatVersion : std::uint32_t{1});
    for (int i = 0; i < 3; ++i)
      w.put(v.dims()[i]);
    for (int i = 0; i < 3; ++i)
      w.put(v.latticeOffset()[i]);
    for (int i = 0; i < 3; ++i)
      w.put(v.placement.spacing[i]);
    for (int col = 0; col < 3; ++col)
      for (int row = 0; row < 3; ++row)
        w.put(v.placement.direction(row, col));
    for (int i = 0; i < 3; ++i)
      w.put(v.placement.origin[i]);
    w.put(static_cast<std::uint8_t>(v.partitionKind()));
    w.put(static_cast<std::uint8_t>(v.continuity()));
    w.put(static_cast<std::uint8_t>(v.precision()));
    w.put(static_cast<std::uint8_t>(0));
    w.put(static_cast<std::uint32_t>(p.pointTypeCount()));
    w.put(static_cast<std::uint32_t>(p.tetCount()));
    w.put(static_cast<std::uint64_t>(v.weightCount()));
    w.end();

    w.begin("PNTS");
    for (int t = 0; t < p.pointTypeCount(); ++t)
      for (int c = 0; c < 3; ++c)
        w.put(static_cast<std::int32_t>(p.pointType(t)[c]));
    w.end();

    w.begin("TETS");
    for (int h = 0; h < p.tetCount(); ++h)
      for (int m = 0; m < 4; ++m)
        for (int c = 0; c < 3; ++c)
          w.put(static_cast<std::int32_t>(p.tet(h)[m][c]));
    w.end();

    std::map<std::string, std::string> meta = v.metadata;
    if (v.placement.assumed)
      meta["placement.assumed"] = "1";
    else
      meta.erase("placement.assumed");
    if (!meta.empty()) {
      std::string text;
      for (const auto &[k, val] : meta)
        text += k + "=" + val + "\n";
      w.begin("META");
      w.putBytes(text.data(), text.size());
      w.end();
    }
    if (v.pruning) {
      const auto &pr = *v.pruning;
      w.begin("PRUN");
      w.put(pr.background);
      w.put(pr.epsilon);
      w.put(static_cast<std::int32_t>(pr.brickSize));
      for (int i = 0; i < 3; ++i)
        w.put(static_cast<std::int32_t>(pr.brickDims[i]));
      w.putBytes(pr.keep.data(), pr.keep.size());
      w.end();
    }
    if (v.coverage) {
      const auto &cov = *v.coverage;
      w.begin("BRIK");
      w.put(static_cast<std::int32_t>(cov.brickSize));
      const IVec3 grid = brickGrid(v.dims(), cov.brickSize);
      for (int i = 0; i < 3; ++i)
        w.put(static_cast<std::int32_t>(grid[i]));
      w.put(static_cast<std::uint32_t>(cov.isovalues.size()));
      for (float iso : cov.isovalues)
        w.put(iso);
      w.putBytes(cov.present->data(), cov.present->size());
      w.end();
      BtvHeader h;
      h.dims = v.dims();
      const std::uint64_t elem = v.precision() == Precision::Float16 ? 2 : 4;
      const auto types = static_cast<std::uint64_t>(p.pointTypeCount());
      const auto *base = v.precision() == Precision::Float16
                             ? reinterpret_cast<const unsigned char *>(v.weights16().data())
                             : reinterpret_cast<const unsigned char *>(v.weights32().data());
      w.beginStream("WGHT", storedWeightBytes(h, cov, types, elem));
      forEachStoredRun(h, cov, [&](std::uint64_t first, std::uint64_t n) {
        w.stream(base + first * types * elem, n * types * elem);
      });
      w.endStream();
    } else if (v.precision() == Precision::Float16) {
      w.writeChunk("WGHT", v.weights16().data(), v.weights16().size() * 2);
    } else {
      w.writeChunk("WGHT", v.weights32().data(), v.weights32().size() * 4);
    }
    w.writeChunk("IEND", nullptr, 0);
    out.flush();
    if (!out)
      return makeError("BTV " + path + ": write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec)
    return makeError("BTV " + path + ": cannot replace the file: " + ec.message());
  return Ok{};
}

namespace {
Result<std::uint64_t> openForRead(const std::string &path, std::ifstream &in) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return makeError("BTV " + path + ": no such file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec)
    return makeError("BTV " + path + ": cannot stat: " + ec.message());
  in.open(path, std::ios::binary);
  if (!in)
    return makeError("BTV " + path + ": cannot open for reading");
  return static_cast<std::uint64_t>(size);
}
} // namespace

Result<BTVolume> readBtv(const std::string &path, const ProgressSink &progress) {
  std::ifstream in;
  auto size = openForRead(path, in);
  if (!size)
    return size.error();
  detail::FileSource src(in, size.value());
  Parsed p;
  if (auto st = parse(src, path, p, false, progress); !st)
    return st.error();
  return finish(p);
}

Result<BTVolume> readBtvMemory(std::span<const std::byte> bytes, const std::string &name) {
  detail::MemorySource src(
      std::string_view(reinterpret_cast<const char *>(bytes.data()), bytes.size()));
  Parsed p;
  if (auto st = parse(src, name, p, false, {}); !st)
    return st.error();
  return finish(p);
}

Result<BtvHeader> readBtvHeader(const std::string &path) {
  std::ifstream in;
  auto size = openForRead(path, in);
  if (!size)
    return size.error();
  detail::FileSource src(in, size.value());
  Parsed p;
  if (auto st = parse(src, path, p, true, {}); !st)
    return st.error();
  return p.header;
}

} // namespace btv
