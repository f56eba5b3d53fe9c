// DICOM networking against a real Orthanc (Debian's), started on loopback for these tests: echo,
// find, get (every pixel and the geometry as loading the same files from their folder), a
// retrieve cancelled and resumed, a server stopped in the middle, and the faults: a wrong AE
// title, nothing listening, a server that never answers, one that answers garbage.
#include "OrthancServer.h"

#include "../unit/TestUtil.h"

#include "core/Progress.h"
#include "io/Dicom.h"
#include "io/LoadScan.h"
#include "io/SecondaryCapture.h"
#include "net/Pacs.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <thread>

namespace btv {

namespace fs = std::filesystem;

namespace {

const char *kChest = "lidc-0314-chest-ct-full";
const char *kTilted = "ct-head-ge-tilt-dcmqa";

std::string dataPath(const std::string &rel) {
  return test::sharedDataDir() + "/" + rel;
}

std::vector<fs::path> filesIn(const fs::path &folder) {
  std::vector<fs::path> out;
  for (const auto &e : fs::directory_iterator(folder))
    if (e.is_regular_file() && e.path().extension() == ".dcm")
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// The series UID of the only series of the study with patient ID `patientId`.
std::string seriesOf(const PacsClient &pacs, const std::string &patientId, std::size_t *images) {
  PacsQuery q;
  q.patientId = patientId;
  auto studies = pacs.find(q);
  EXPECT_TRUE(studies) << (studies ? "" : studies.error().message);
  if (!studies || studies->size() != 1 || studies->front().series.size() != 1)
    return {};
  if (images != nullptr)
    *images = static_cast<std::size_t>(studies->front().series.front().images);
  return studies->front().series.front().seriesUid;
}

void expectSameScan(const std::string &retrieved, const std::string &original) {
  auto a = loadScan(retrieved);
  auto b = loadScan(original);
  ASSERT_TRUE(a) << a.error().message;
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_EQ(a->dims, b->dims);
  EXPECT_EQ(a->placement, b->placement);
  EXPECT_TRUE(a->data == b->data) << "the pixels differ";
}

/// A TCP server on loopback that accepts one connection and then either says nothing (`reply`
/// empty) or sends `reply` and closes.
class FakeServer {
public:
  explicit FakeServer(std::string reply) : m_reply(std::move(reply)) {
    m_socket = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(m_socket, reinterpret_cast<sockaddr *>(&a), sizeof a);
    socklen_t n = sizeof a;
    ::getsockname(m_socket, reinterpret_cast<sockaddr *>(&a), &n);
    m_port = ntohs(a.sin_port);
    ::listen(m_socket, 4);
    m_thread = std::thread([this] {
      const int c = ::accept(m_socket, nullptr, nullptr);
      if (c < 0)
        return;
      char buffer[4096];
      (void)::recv(c, buffer, sizeof buffer, 0); // the A-ASSOCIATE-RQ
      if (!m_reply.empty()) {
        (void)::send(c, m_reply.data(), m_reply.size(), 0);
      } else {
        while (!m_done)
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      ::close(c);
    });
  }
  ~FakeServer() {
    m_done = true;
    ::shutdown(m_socket, SHUT_RDWR);
    ::close(m_socket);
    m_thread.join();
  }
  FakeServer(const FakeServer &) = delete;
  FakeServer &operator=(const FakeServer &) = delete;
  [[nodiscard]] int port() const { return m_port; }

private:
  std::string m_reply;
  int m_socket = -1, m_port = 0;
  std::atomic<bool> m_done{false};
  std::thread m_thread;
};

DicomNode localNode(int port) {
  DicomNode n;
  n.calledAeTitle = "ANY";
  n.host = "127.0.0.1";
  n.port = port;
  return n;
}

} // namespace

TEST(DicomNode, ParsesAetAtHostColonPortAndRefusesTheRest) {
  auto n = DicomNode::parse("ORTHANC@pacs.example.org:4242", "WS1");
  ASSERT_TRUE(n) << n.error().message;
  EXPECT_EQ(n->calledAeTitle, "ORTHANC");
  EXPECT_EQ(n->host, "pacs.example.org");
  EXPECT_EQ(n->port, 4242);
  EXPECT_EQ(n->callingAeTitle, "WS1");
  EXPECT_EQ(n->text(), "ORTHANC@pacs.example.org:4242");
  for (const char *bad : {"ORTHANC", "ORTHANC@host", "@host:104", "A@:104", "A@h:0", "A@h:70000",
                          "A@h:12x", "AVERYLONGAETITLE17@h:104", "A\\B@h:104"}) {
    auto r = DicomNode::parse(bad);
    ASSERT_FALSE(r) << bad;
    EXPECT_NE(r.error().message.find(bad), std::string::npos) << r.error().message;
  }
}

TEST(PacsFaults, NothingListening) {
  const int port = test::freePort();
  const auto r = PacsClient(localNode(port)).echo();
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("nothing listens at 127.0.0.1:" + std::to_string(port)),
            std::string::npos)
      << r.error().message;
}

TEST(PacsFaults, ASilentServerTimesOut) {
  FakeServer silent("");
  NetOptions o;
  o.connectTimeoutSeconds = 2;
  o.timeoutSeconds = 2;
  const auto start = std::chrono::steady_clock::now();
  const auto r = PacsClient(localNode(silent.port()), o).echo();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("(timeout)"), std::string::npos) << r.error().message;
  EXPECT_LT(s, 20.0); // it gave up, rather than waiting for ever
}

TEST(PacsFaults, AMalformedAnswerIsNamed) {
  FakeServer garbage("HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\n\r\n");
  NetOptions o;
  o.timeoutSeconds = 5;
  const auto r = PacsClient(localNode(garbage.port()), o).echo();
  ASSERT_FALSE(r);
  const std::string &m = r.error().message;
  EXPECT_TRUE(m.find("malformed") != std::string::npos ||
              m.find("closed the connection") != std::string::npos)
      << m;
}

class PacsTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    s_server = std::make_unique<test::OrthancServer>();
    if (!s_server->start(&s_why))
      return;
    // The shared series go in with our own C-STORE.
    if (fs::exists(dataPath(kTilted))) {
      auto n = PacsClient(s_server->node()).store(filesIn(dataPath(kTilted)));
      s_loaded = n && n.value() == filesIn(dataPath(kTilted)).size();
      if (!n)
        s_why = n.error().message;
    }
  }
  static void TearDownTestSuite() { s_server.reset(); }
  void SetUp() override {
    ASSERT_TRUE(s_server && s_why.empty()) << s_why;
    if (!fs::exists(dataPath(kTilted)))
      GTEST_SKIP() << "../shared/data/" << kTilted << " is not available; skipping";
    ASSERT_TRUE(s_loaded);
  }
  static PacsClient pacs() { return PacsClient(s_server->node()); }

  inline static std::unique_ptr<test::OrthancServer> s_server;
  inline static std::string s_why;
  inline static bool s_loaded = false;
};

TEST_F(PacsTest, EchoAndTheWrongAeTitles) {
  EXPECT_TRUE(pacs().echo());
  DicomNode wrong = s_server->node();
  wrong.calledAeTitle = "NOTORTHANC";
  auto r = PacsClient(wrong).echo();
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("does not know the called AE title 'NOTORTHANC'"),
            std::string::npos)
      << r.error().message;
  // An AE title the server does not list may echo, but not query.
  DicomNode stranger = s_server->node();
  stranger.callingAeTitle = "STRANGER";
  auto f = PacsClient(stranger).find(PacsQuery{});
  ASSERT_FALSE(f);
  EXPECT_NE(f.error().message.find("'STRANGER'"), std::string::npos) << f.error().message;
}

TEST_F(PacsTest, FindsByPatientAndByModality) {
  auto any = pacs().find(PacsQuery{});
  ASSERT_TRUE(any) << any.error().message;
  ASSERT_GE(any->size(), 1u);
  auto tilted = loadScan(dataPath(kTilted));
  ASSERT_TRUE(tilted) << tilted.error().message;
  PacsQuery byId;
  byId.patientId = any->front().patientId;
  auto one = pacs().find(byId);
  ASSERT_TRUE(one);
  for (const PacsStudy &s : one.value())
    EXPECT_EQ(s.patientId, byId.patientId);
  std::size_t images = 0;
  for (const PacsStudy &s : any.value())
    for (const PacsSeries &se : s.series)
      if (se.modality == "CT")
        images += static_cast<std::size_t>(se.images);
  EXPECT_GE(images, filesIn(dataPath(kTilted)).size());
  PacsQuery ct;
  ct.modality = "CT";
  auto cts = pacs().find(ct);
  ASSERT_TRUE(cts);
  EXPECT_EQ(cts->size(), any->size());
  PacsQuery mr;
  mr.modality = "MR";
  auto mrs = pacs().find(mr);
  ASSERT_TRUE(mrs);
  EXPECT_TRUE(mrs->empty());
  // A wildcard on the name, and a name no study has.
  PacsQuery wild;
  wild.patientName = any->front().patientName.substr(0, 2) + "*";
  auto w = pacs().find(wild);
  ASSERT_TRUE(w);
  EXPECT_GE(w->size(), 1u);
  PacsQuery nobody;
  nobody.patientName = "NOBODY^NOWHERE";
  auto none = pacs().find(nobody);
  ASSERT_TRUE(none);
  EXPECT_TRUE(none->empty());
}

TEST_F(PacsTest, GetsTheTiltedSeriesAsItsFolderLoads) {
  auto studies = pacs().find(PacsQuery{});
  ASSERT_TRUE(studies);
  test::TempDir dir;
  bool found = false;
  const std::size_t files = filesIn(dataPath(kTilted)).size();
  for (const PacsStudy &s : studies.value())
    for (const PacsSeries &se : s.series)
      if (static_cast<std::size_t>(se.images) == files) {
        found = true;
        const fs::path folder = dir.path() / "tilted";
        auto got = pacs().get(se.seriesUid, folder);
        ASSERT_TRUE(got) << got.error().message;
        EXPECT_EQ(got->expected, files);
        EXPECT_EQ(got->received, files);
        EXPECT_TRUE(isCompleteRetrieve(folder));
        expectSameScan(folder.string(), dataPath(kTilted));
        // Again: nothing new comes, and it stays complete.
        auto again = pacs().get(se.seriesUid, folder);
        ASSERT_TRUE(again);
        EXPECT_EQ(again->received, 0u);
        EXPECT_EQ(again->kept, files);
      }
  EXPECT_TRUE(found);
}

TEST_F(PacsTest, AStoredSecondaryCaptureIsFoundInItsSourcesStudy) {
  auto scan = loadScan(dataPath(kTilted));
  ASSERT_TRUE(scan) << scan.error().message;
  SecondaryCapture sc;
  sc.width = 64;
  sc.height = 48;
  sc.rgb.assign(64 * 48 * 3, 128);
  sc.source = scan->metadata;
  sc.seriesDescription = "BTView skin over bone";
  sc.imageComments = "skin at -500 HU, bone at 300 HU";
  test::TempDir dir;
  const fs::path path = dir.path() / "shot.dcm";
  auto written = writeSecondaryCapture(sc, path.string());
  ASSERT_TRUE(written) << written.error().message;
  auto sent = pacs().store({path});
  ASSERT_TRUE(sent) << sent.error().message;
  EXPECT_EQ(sent.value(), 1u);
  // In the source's study, as a series of its own: modality OT, one image, our description.
  PacsQuery q;
  q.studyUid = scan->metadata.at("dicom.StudyInstanceUID");
  auto studies = pacs().find(q);
  ASSERT_TRUE(studies) << studies.error().message;
  ASSERT_EQ(studies->size(), 1u);
  EXPECT_EQ(studies->front().patientId, scan->metadata.at("dicom.PatientID"));
  const PacsSeries *ot = nullptr;
  for (const PacsSeries &se : studies->front().series)
    if (se.modality == "OT")
      ot = &se;
  ASSERT_NE(ot, nullptr);
  EXPECT_EQ(ot->description, sc.seriesDescription);
  EXPECT_EQ(ot->images, 1);
  EXPECT_NE(ot->seriesUid, scan->metadata.at("series.uid"));
  // And it comes back as it went.
  auto back = pacs().get(ot->seriesUid, dir.path() / "back");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_TRUE(fs::exists(dir.path() / "back" / (written.value() + ".dcm")));
}

TEST_F(PacsTest, MovesTheTiltedSeriesToOurOwnStorageScp) {
  auto studies = pacs().find(PacsQuery{});
  ASSERT_TRUE(studies);
  const std::size_t files = filesIn(dataPath(kTilted)).size();
  std::string uid;
  for (const PacsStudy &s : studies.value())
    for (const PacsSeries &se : s.series)
      if (static_cast<std::size_t>(se.images) == files)
        uid = se.seriesUid;
  ASSERT_FALSE(uid.empty());
  test::TempDir dir;
  const fs::path folder = dir.path() / "moved";
  auto moved = pacs().move(uid, folder, s_server->movePort());
  ASSERT_TRUE(moved) << moved.error().message;
  EXPECT_EQ(moved->received, files);
  EXPECT_TRUE(isCompleteRetrieve(folder));
  expectSameScan(folder.string(), dataPath(kTilted));
  // Three images gone: a move again brings just those.
  const std::vector<fs::path> in = filesIn(folder);
  for (int i = 0; i < 3; ++i)
    fs::remove(in[static_cast<std::size_t>(i * 5)]);
  auto resumed = pacs().move(uid, folder, s_server->movePort());
  ASSERT_TRUE(resumed) << resumed.error().message;
  EXPECT_EQ(resumed->received, 3u);
  EXPECT_EQ(resumed->kept, files - 3);
  expectSameScan(folder.string(), dataPath(kTilted));
  // A destination the server does not know: its own message.
  DicomNode stranger = s_server->node();
  stranger.callingAeTitle = "STRANGER";
  fs::remove(in[1]);
  auto refused = PacsClient(stranger).move(uid, folder, test::freePort());
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("'STRANGER'"), std::string::npos)
      << refused.error().message;
  EXPECT_FALSE(isCompleteRetrieve(folder));
}

TEST_F(PacsTest, TheFullChestCtComesWholeAndACancelledRetrieveResumes) {
  if (!fs::exists(dataPath(kChest)))
    GTEST_SKIP() << "../shared/data/" << kChest << " is not available; skipping";
  const std::vector<fs::path> files = filesIn(dataPath(kChest));
  auto stored = pacs().store(files);
  ASSERT_TRUE(stored) << stored.error().message;
  ASSERT_EQ(stored.value(), files.size());
  auto scan = loadScan(dataPath(kChest));
  ASSERT_TRUE(scan);
  std::size_t images = 0;
  const std::string uid = seriesOf(
      pacs(),
      scan->metadata.count("patient.id") != 0 ? scan->metadata.at("patient.id") : "LIDC-IDRI-0314",
      &images);
  ASSERT_FALSE(uid.empty());
  ASSERT_EQ(images, files.size());

  test::TempDir dir;
  const fs::path folder = dir.path() / "chest";
  // Cancelled at 40 %: an error that says so, the images so far kept, the folder not complete.
  CancelToken cancel;
  ProgressSink sink;
  sink.cancel = &cancel;
  sink.onProgress = [&](double f) {
    if (f >= 0.4)
      cancel.cancel();
  };
  auto stopped = pacs().get(uid, folder, sink);
  ASSERT_FALSE(stopped);
  EXPECT_NE(stopped.error().message.find("cancelled"), std::string::npos)
      << stopped.error().message;
  EXPECT_FALSE(isCompleteRetrieve(folder));
  const std::size_t kept = filesIn(folder).size();
  EXPECT_GT(kept, files.size() / 4);
  EXPECT_LT(kept, files.size());
  // Resumed: only the rest comes, and the series is the folder's, pixel for pixel.
  const auto start = std::chrono::steady_clock::now();
  auto resumed = pacs().get(uid, folder);
  ASSERT_TRUE(resumed) << resumed.error().message;
  std::printf("the rest of the chest CT (%zu images) retrieved in %.2f s\n", resumed->received,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  EXPECT_GE(resumed->kept, kept - 1);
  EXPECT_EQ(resumed->kept + resumed->received, files.size());
  EXPECT_TRUE(isCompleteRetrieve(folder));
  expectSameScan(folder.string(), dataPath(kChest));
}

TEST(PacsDicomdirTests, FindsEachPatientsStudiesAndSeries) {
  // pydicom's dicomdirtests tree, stored into a server of its own: 2 patients, 6 studies and
  // 13 series, as its DICOMDIRs list them.
  const fs::path tree = fs::path(BTV_BINARY_DIR) /
                        "thirdparty/pydicom/usr/lib/python3/dist-packages/pydicom/data/"
                        "test_files/dicomdirtests";
  if (!fs::exists(tree))
    GTEST_SKIP() << tree << " is not available (tests/thirdparty/fetch-pydicom.sh fetches it)";
  test::OrthancServer server;
  std::string why;
  ASSERT_TRUE(server.start(&why)) << why;
  std::vector<fs::path> files;
  // The images of the patient folders its DICOMDIRs index (not TINY_ALPHA, a set of its own).
  for (const char *patient : {"77654033", "98892001", "98892003"})
    for (const auto &e : fs::recursive_directory_iterator(tree / patient))
      if (e.is_regular_file() && looksLikeDicom(e.path().string()))
        files.push_back(e.path());
  std::sort(files.begin(), files.end());
  const PacsClient pacs(server.node());
  auto stored = pacs.store(files);
  ASSERT_TRUE(stored) << stored.error().message;
  EXPECT_EQ(stored.value(), files.size());
  auto all = pacs.find(PacsQuery{});
  ASSERT_TRUE(all) << all.error().message;
  std::set<std::string> patients;
  std::size_t series = 0, images = 0;
  for (const PacsStudy &s : all.value()) {
    patients.insert(s.patientId);
    series += s.series.size();
    for (const PacsSeries &se : s.series)
      images += static_cast<std::size_t>(std::max(se.images, 0));
  }
  EXPECT_EQ(patients.size(), 2u);
  EXPECT_EQ(all->size(), 6u);
  EXPECT_EQ(series, 13u);
  EXPECT_EQ(images, files.size());
  // One patient's studies only, by ID and by name.
  for (const std::string &id : patients) {
    PacsQuery byId;
    byId.patientId = id;
    auto mine = pacs.find(byId);
    ASSERT_TRUE(mine);
    ASSERT_FALSE(mine->empty());
    for (const PacsStudy &s : mine.value())
      EXPECT_EQ(s.patientId, id);
    PacsQuery byName;
    byName.patientName = mine->front().patientName;
    auto named = pacs.find(byName);
    ASSERT_TRUE(named);
    EXPECT_EQ(named->size(), mine->size());
  }
  // By modality: the studies holding such a series, with only those series.
  std::size_t byModality = 0;
  for (const char *m : {"CT", "MR", "CR"}) {
    PacsQuery q;
    q.modality = m;
    auto found = pacs.find(q);
    ASSERT_TRUE(found);
    for (const PacsStudy &s : found.value())
      for (const PacsSeries &se : s.series) {
        EXPECT_EQ(se.modality, m);
        ++byModality;
      }
  }
  EXPECT_GT(byModality, 0u);
  EXPECT_LE(byModality, series);
}

TEST(PacsServerStops, InTheMiddleOfARetrieve) {
  // A server of its own, stopped at once (as a crash) when half the images are in: a clear
  // error, and the partial folder is not taken for a series.
  if (!fs::exists(dataPath(kTilted)))
    GTEST_SKIP() << "../shared/data/" << kTilted << " is not available; skipping";
  test::OrthancServer server;
  std::string why;
  ASSERT_TRUE(server.start(&why)) << why;
  const std::vector<fs::path> files = filesIn(dataPath(kTilted));
  ASSERT_TRUE(PacsClient(server.node()).store(files));
  auto studies = PacsClient(server.node()).find(PacsQuery{});
  ASSERT_TRUE(studies && studies->size() == 1 && studies->front().series.size() == 1);
  test::TempDir dir;
  ProgressSink sink;
  bool killed = false;
  sink.onProgress = [&](double f) {
    if (f >= 0.5 && !killed) {
      killed = true;
      server.stop(true);
    }
  };
  NetOptions o;
  o.timeoutSeconds = 5;
  auto got = PacsClient(server.node(), o)
                 .get(studies->front().series.front().seriesUid, dir.path() / "s", sink);
  ASSERT_TRUE(killed);
  ASSERT_FALSE(got);
  EXPECT_NE(got.error().message.find("not a complete series"), std::string::npos)
      << got.error().message;
  EXPECT_FALSE(isCompleteRetrieve(dir.path() / "s"));
}

} // namespace btv

namespace btv {

TEST(RetrieveCache, EvictsTheLeastRecentlyUsedSeriesButNeverTheOneKept) {
  test::TempDir root;
  const auto make = [&](const std::string &name, std::size_t bytes) {
    const fs::path folder = root.path() / name;
    fs::create_directories(folder);
    std::ofstream(folder / "1.dcm") << std::string(bytes, 'x');
    std::ofstream(folder / kCompleteMarker) << "series " << name << "\nimages 1\n";
    return folder;
  };
  const fs::path a = make("1.1", 1000), b = make("1.2", 1000), c = make("1.3", 1000);
  EXPECT_TRUE(isCompleteRetrieve(a));
  // Used in the order b, a, c: b is the oldest.
  const auto t0 = fs::file_time_type::clock::now() - std::chrono::hours(3);
  for (const auto &[f, h] : {std::pair{b, 0}, std::pair{a, 1}, std::pair{c, 2}}) {
    fs::last_write_time(f / kCompleteMarker, t0 + std::chrono::hours(h));
    fs::last_write_time(f, t0 + std::chrono::hours(h));
  }
  EXPECT_TRUE(trimRetrieveCache(root.path(), 10000).empty()); // under the cap: nothing goes
  auto removed = trimRetrieveCache(root.path(), 2500, b);     // b is kept, a goes
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_EQ(removed.front(), a);
  EXPECT_TRUE(fs::exists(b) && fs::exists(c) && !fs::exists(a));
  touchRetrieve(b); // now the newest: c is the least recently used
  removed = trimRetrieveCache(root.path(), 1500);
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_EQ(removed.front(), c);
  // A folder whose image count is not the marker's is not complete.
  std::ofstream(b / "2.dcm") << "y";
  EXPECT_FALSE(isCompleteRetrieve(b));
}

} // namespace btv
