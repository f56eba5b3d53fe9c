// btvol pacs: DICOM networking from scripts (echo, find, get, store), the node as AET@HOST:PORT.
#include "Common.h"

#include "io/Dicom.h"
#include "net/Pacs.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace btvol {

namespace {

struct PacsOpts {
  std::string node;
  std::string aet = "BTVIEW";
  int timeout = 30;
  // find
  std::string patient, patientId, modality, date, accession;
  // get
  std::string series, out;
  int movePort = 0;
  // store
  std::vector<std::string> files;
};

void addNodeOptions(CLI::App *cmd, PacsOpts &o) {
  cmd->add_option("node", o.node, "The server, as AET@HOST:PORT")->required();
  cmd->add_option("--aet", o.aet, "Our (calling) AE title")->capture_default_str();
  cmd->add_option("--timeout", o.timeout, "Seconds to wait for the connection and each answer")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
}

/// The client for `o`'s node, or the exit status 2 with the message printed.
std::optional<btv::PacsClient> client(const PacsOpts &o) {
  auto node = btv::DicomNode::parse(o.node, o.aet);
  if (!node) {
    fail("pacs: " + node.error().message, 2);
    return std::nullopt;
  }
  btv::NetOptions net;
  net.timeoutSeconds = o.timeout;
  net.connectTimeoutSeconds = std::min(o.timeout, 10);
  return btv::PacsClient(node.value(), net);
}

/// Tabs and line breaks in a value would break the lines: spaces instead.
std::string field(std::string s) {
  for (char &c : s)
    if (c == '\t' || c == '\n' || c == '\r')
      c = ' ';
  return s;
}

} // namespace

void addPacs(CLI::App &app, Action &action) {
  auto *pacs = app.add_subcommand(
      "pacs",
      "DICOM networking with a PACS: echo, find, get and store (the node as AET@HOST:PORT)");
  pacs->require_subcommand(1);

  auto o = std::make_shared<PacsOpts>();
  auto *echo = pacs->add_subcommand("echo", "C-ECHO: whether the node answers");
  addNodeOptions(echo, *o);
  echo->callback([o, &action] {
    action = [o]() -> int {
      auto pacs = client(*o);
      if (!pacs)
        return 2;
      if (auto s = pacs->echo(); !s)
        return fail(s.error().message);
      std::printf("%s answers\n", pacs->node().text().c_str());
      return 0;
    };
  });

  auto *find = pacs->add_subcommand(
      "find", "C-FIND (Study Root): one tab-separated line per study, then one per series:\n"
              "  study  UID  patient name  patient ID  date  accession  description\n"
              "  series  UID  modality  number  images  date  description");
  addNodeOptions(find, *o);
  find->add_option("--patient", o->patient, "Patient name (wildcards * and ?)");
  find->add_option("--patient-id", o->patientId, "Patient ID");
  find->add_option("--modality", o->modality, "Only series of this modality (CT, MR, …)");
  find->add_option("--date", o->date, "Study dates FROM-TO (YYYYMMDD; either may be left out)");
  find->add_option("--accession", o->accession, "Accession number");
  find->callback([o, &action] {
    action = [o]() -> int {
      auto pacs = client(*o);
      if (!pacs)
        return 2;
      btv::PacsQuery q;
      q.patientName = o->patient;
      q.patientId = o->patientId;
      q.modality = o->modality;
      q.accessionNumber = o->accession;
      if (!o->date.empty()) {
        const std::size_t dash = o->date.find('-');
        q.dateFrom = o->date.substr(0, dash);
        q.dateTo = dash == std::string::npos ? q.dateFrom : o->date.substr(dash + 1);
        for (const std::string *d : {&q.dateFrom, &q.dateTo})
          if (!d->empty() &&
              (d->size() != 8 || d->find_first_not_of("0123456789") != std::string::npos))
            return fail("pacs find: --date takes YYYYMMDD-YYYYMMDD, not '" + o->date + "'", 2);
      }
      auto studies = pacs->find(q);
      if (!studies)
        return fail(studies.error().message);
      for (const btv::PacsStudy &s : studies.value()) {
        std::printf("study\t%s\t%s\t%s\t%s\t%s\t%s\n", s.studyUid.c_str(),
                    field(s.patientName).c_str(), field(s.patientId).c_str(), s.date.c_str(),
                    field(s.accessionNumber).c_str(), field(s.description).c_str());
        for (const btv::PacsSeries &se : s.series)
          std::printf("series\t%s\t%s\t%s\t%d\t%s\t%s\n", se.seriesUid.c_str(),
                      field(se.modality).c_str(), field(se.number).c_str(), se.images,
                      se.date.c_str(), field(se.description).c_str());
      }
      return 0;
    };
  });

  auto *get = pacs->add_subcommand(
      "get", "C-GET of a series into a folder (resumes an interrupted one; the folder is marked "
             "complete only with every image in)");
  addNodeOptions(get, *o);
  get->add_option("series", o->series, "The SeriesInstanceUID")->required();
  get->add_option("-o,--output", o->out, "The folder")->required();
  get->add_option("--move-port", o->movePort,
                  "Retrieve by C-MOVE to our own storage SCP on this port instead (the server "
                  "must know our AE title with this host and port)")
      ->check(CLI::Range(1, 65535));
  get->callback([o, &action] {
    action = [o]() -> int {
      auto pacs = client(*o);
      if (!pacs)
        return 2;
      btv::ProgressSink sink;
      int shown = -1;
      sink.onProgress = [&shown](double f) {
        if (const int pct = static_cast<int>(f * 100.0); pct / 10 != shown / 10) {
          shown = pct;
          std::fprintf(stderr, "btvol: pacs get: %d %%\n", pct);
        }
      };
      auto got = o->movePort > 0 ? pacs->move(o->series, o->out, o->movePort, sink)
                                 : pacs->get(o->series, o->out, sink);
      if (!got)
        return fail(got.error().message);
      std::printf("%s: %zu images (%zu received, %zu kept from before)\n", o->out.c_str(),
                  got->expected, got->received, got->kept);
      return 0;
    };
  });

  auto *store =
      pacs->add_subcommand("store", "C-STORE of DICOM files (folders: every file in them)");
  addNodeOptions(store, *o);
  store->add_option("files", o->files, "Files or folders")->required();
  store->callback([o, &action] {
    action = [o]() -> int {
      auto pacs = client(*o);
      if (!pacs)
        return 2;
      std::vector<std::filesystem::path> files;
      std::size_t skipped = 0;
      for (const std::string &f : o->files) {
        std::error_code ec;
        if (std::filesystem::is_directory(f, ec)) {
          // A folder's DICOM files; the others (checksums, notes) are left out, and counted.
          for (const auto &e : std::filesystem::recursive_directory_iterator(f, ec)) {
            if (!e.is_regular_file() || e.path().filename().string().front() == '.')
              continue;
            if (btv::looksLikeDicom(e.path().string()))
              files.push_back(e.path());
            else
              ++skipped;
          }
        } else if (std::filesystem::exists(f, ec)) {
          files.push_back(f);
        } else {
          return fail("pacs store: " + f + " does not exist", 2);
        }
      }
      if (skipped > 0)
        std::fprintf(stderr, "btvol: pacs store: left out %zu files that are not DICOM\n", skipped);
      std::sort(files.begin(), files.end());
      auto sent = pacs->store(files);
      if (!sent)
        return fail(sent.error().message);
      std::printf("stored %zu files on %s\n", sent.value(), pacs->node().text().c_str());
      return 0;
    };
  });
}

} // namespace btvol
