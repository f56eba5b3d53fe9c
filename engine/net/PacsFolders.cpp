#include "net/Pacs.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>
#include <string>
#include <system_error>

namespace btv {

// --- DicomNode ----------------------------------------------------------------------------------
Result<DicomNode> DicomNode::parse(std::string_view text, std::string_view callingAeTitle) {
  const std::string quoted = "'" + std::string(text) + "'";
  const std::size_t at = text.find('@');
  const std::size_t colon = text.rfind(':');
  if (at == std::string_view::npos || colon == std::string_view::npos || colon < at)
    return makeError("DICOM node " + quoted + ": write it as AET@HOST:PORT");
  DicomNode n;
  n.calledAeTitle = std::string(text.substr(0, at));
  n.host = std::string(text.substr(at + 1, colon - at - 1));
  n.callingAeTitle = std::string(callingAeTitle);
  const std::string_view port = text.substr(colon + 1);
  int p = 0;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), p);
  if (ec != std::errc{} || end != port.data() + port.size() || p < 1 || p > 65535)
    return makeError("DICOM node " + quoted + ": the port must be a number from 1 to 65535");
  n.port = p;
  for (const std::string *aet : {&n.calledAeTitle, &n.callingAeTitle})
    if (aet->empty() || aet->size() > 16 || aet->find('\\') != std::string::npos ||
        std::any_of(aet->begin(), aet->end(),
                    [](char c) { return static_cast<unsigned char>(c) < 0x20; }))
      return makeError("DICOM node " + quoted + ": AE title '" + *aet +
                       "' must have 1 to 16 characters, without a backslash");
  if (n.host.empty())
    return makeError("DICOM node " + quoted + ": the host is missing");
  return n;
}

std::string DicomNode::text() const {
  return calledAeTitle + "@" + host + ":" + std::to_string(port);
}

bool isCompleteRetrieve(const std::filesystem::path &folder) {
  std::ifstream in(folder / kCompleteMarker);
  std::string word;
  std::size_t images = 0;
  std::string series;
  while (in >> word) {
    if (word == "images")
      in >> images;
    else if (word == "series")
      in >> series;
  }
  return in.eof() && !series.empty() && images > 0 && retrievedImages(folder, nullptr) == images;
}

void touchRetrieve(const std::filesystem::path &folder) {
  std::error_code ec;
  const auto now = std::filesystem::file_time_type::clock::now();
  if (std::filesystem::exists(folder / kCompleteMarker, ec))
    std::filesystem::last_write_time(folder / kCompleteMarker, now, ec);
  std::filesystem::last_write_time(folder, now, ec);
}

std::vector<std::filesystem::path> trimRetrieveCache(const std::filesystem::path &root,
                                                     std::uint64_t maxBytes,
                                                     const std::filesystem::path &keep) {
  struct Entry {
    std::filesystem::path folder;
    std::filesystem::file_time_type used;
    std::uint64_t bytes = 0;
  };
  std::vector<Entry> entries;
  std::uint64_t total = 0;
  std::error_code ec;
  for (const auto &e : std::filesystem::directory_iterator(root, ec)) {
    if (!e.is_directory(ec))
      continue;
    Entry en{e.path(), std::filesystem::last_write_time(e.path(), ec), 0};
    if (std::filesystem::exists(e.path() / kCompleteMarker, ec))
      en.used = std::max(en.used, std::filesystem::last_write_time(e.path() / kCompleteMarker, ec));
    for (const auto &f : std::filesystem::recursive_directory_iterator(e.path(), ec))
      if (f.is_regular_file(ec))
        en.bytes += f.file_size(ec);
    total += en.bytes;
    entries.push_back(std::move(en));
  }
  std::sort(entries.begin(), entries.end(),
            [](const Entry &a, const Entry &b) { return a.used < b.used; });
  std::vector<std::filesystem::path> removed;
  const std::filesystem::path kept = keep.empty() ? keep : keep.lexically_normal();
  for (const Entry &en : entries) {
    if (total <= maxBytes)
      break;
    if (!kept.empty() && en.folder.lexically_normal() == kept)
      continue;
    std::filesystem::remove_all(en.folder, ec);
    if (!ec) {
      total -= en.bytes;
      removed.push_back(en.folder);
    }
  }
  return removed;
}

// --- retrieve folders --------------------------------------------------------------------------
std::size_t retrievedImages(const std::filesystem::path &folder, std::set<std::string> *sops) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto &e : std::filesystem::directory_iterator(folder, ec)) {
    if (!e.is_regular_file() || e.path().extension() != ".dcm")
      continue;
    ++n;
    if (sops != nullptr)
      sops->insert(e.path().stem().string());
  }
  return n;
}

} // namespace btv
