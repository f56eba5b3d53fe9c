// The GPU depth against the CPU reference for every combination the renderer supports: three
// signals (sphere, Marschner-Lobb, a block of real CT) x three partitions x C0/C1 x fp32/fp16
// (label "gl").
#include "GLTestSupport.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"
#include "io/LoadScan.h"

#include <tuple>

namespace btv {
namespace {

enum class Signal { Sphere, MarschnerLobb, HeadCt };

struct Case {
  Signal signal;
  PartitionKind partition;
  Continuity continuity;
  Precision precision;
};

std::string caseName(const testing::TestParamInfo<Case> &info) {
  const Case &c = info.param;
  const char *sig[] = {"Sphere", "MarschnerLobb", "HeadCt"};
  std::string p(toString(c.partition));
  p.erase(std::remove(p.begin(), p.end(), '-'), p.end());
  return std::string(sig[static_cast<int>(c.signal)]) + "_" + p + "_" +
         std::string(c.continuity == Continuity::C0   ? "C0"
                     : c.continuity == Continuity::C1 ? "C1"
                                                      : "C1soft") +
         "_" + (c.precision == Precision::Float16 ? "fp16" : "fp32");
}

class RendererMatrixTest : public RendererTest, public testing::WithParamInterface<Case> {};

TEST_P(RendererMatrixTest, DepthMatchesCpu) {
  const Case c = GetParam();
  ScalarVolume scan;
  float iso = 0.0f;
  switch (c.signal) {
  case Signal::Sphere:
    scan = loadScan("sphere:14").value();
    iso = 4.5f;
    break;
  case Signal::MarschnerLobb:
    scan = loadScan("ml:41").value();
    iso = 0.5f;
    break;
  case Signal::HeadCt:
    scan = headScan(20, {6, 22, 32}); // around the skin of the cheek
    iso = 500.0f;
    break;
  }
  const BTVolume v = convertScan(scan, FilterKind::BSpline, c.partition, c.continuity, c.precision);
  // A different oblique view per case, so that rays cross faces, edges and vertices differently.
  const int k = static_cast<int>(c.partition) * 4 + (c.continuity == Continuity::C0 ? 0 : 2) +
                (c.precision == Precision::Float16 ? 1 : 0);
  const Camera cam =
      Camera::standard(v, static_cast<StandardView>(k % 6), 17.0 + 11.0 * k, -20.0 + 7.0 * k);
  compareWithCpu(v, iso, cam, c.signal == Signal::Sphere ? 40 : 56);
}

std::vector<Case> allCases() {
  std::vector<Case> out;
  for (Signal s : {Signal::Sphere, Signal::MarschnerLobb, Signal::HeadCt})
    for (PartitionKind p : kAllPartitions)
      // C1: exact C1 where the partition admits it (face-centred); elsewhere exact C1 with zero
      // borders leaves only the zero function, and the library's C1 fit is the soft one.
      for (Continuity c :
           {Continuity::C0, p == PartitionKind::FaceCentered ? Continuity::C1 : Continuity::C1Soft})
        for (Precision q : {Precision::Float32, Precision::Float16})
          out.push_back({s, p, c, q});
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllCombinations, RendererMatrixTest, testing::ValuesIn(allCases()),
                         caseName);

} // namespace
} // namespace btv
