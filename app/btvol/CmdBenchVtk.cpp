// btvol bench mc / bench quality: the VTK baselines of the renderer benchmark (not tests).
//  - mc: vtkFlyingEdges3D extraction, re-extraction after an isovalue change, and mesh rendering
//    at 640x480 and 1600x1200 with the same framing as `bench render` (orthographic, anterior,
//    azimuth 30, elevation 15).
//  - quality: on the Marschner-Lobb signal at 41^3 and isovalue 0.5, the distance of the
//    rendered isosurface from the analytic one along each pixel's view ray, for every library
//    filter, partition and continuity, beside trilinear marching cubes from the same samples.
#include "Common.h"

#include "core/Convolve.h"
#include "core/RootScan.h"
#include "filters/FilterLibrary.h"
#include "io/Synthetic.h"
#include "render/HeadlessContext.h"
#include "render/Renderer.h"

#include <Eigen/LU>

#include "mesh/VtkSurface.h"
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkFloatArray.h>

#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOBBTree.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace btvol {

namespace {

using clock = std::chrono::steady_clock;
double ms(clock::time_point a, clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

struct McCli {
  ScanInput scan;
  std::vector<float> iso;
  int frames = 5;
};

int runMc(const McCli &o) {
  // Debian's VTK renders through GLX: it needs an X display (Xvfb will do).
  if (const char *d = std::getenv("DISPLAY"); d == nullptr || *d == '\0')
    return fail("bench mc: VTK's render window needs an X display; run it under xvfb-run");
  auto opts = loadOptions(o.scan);
  if (!opts)
    return fail(opts.error().message, 2);
  auto scan = btv::loadScan(o.scan.input, opts.value());
  if (!scan)
    return fail(scan.error().message);
  // With the scan's spacing: the same shape on screen as `bench render` gives.
  vtkSmartPointer<vtkImageData> img = btv::vtk::wrapSamples(scan.value(), true);
  vtkSmartPointer<vtkFlyingEdges3D> fe = btv::vtk::flyingEdges(img, o.iso.front());
  std::vector<double> extract;
  for (int f = 0; f < o.frames; ++f) {
    fe->Modified();
    const auto t0 = clock::now();
    fe->Update();
    extract.push_back(ms(t0, clock::now()));
  }
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(fe->GetOutput());
  const vtkIdType triangles = mesh->GetNumberOfCells();
  std::vector<double> reextract;
  for (int f = 0; f < o.frames; ++f) {
    const float iso = o.iso[static_cast<std::size_t>(f + 1) % o.iso.size()] +
                      (o.iso.size() == 1 ? 1e-3f * static_cast<float>(f + 1) : 0.0f);
    fe->SetValue(0, iso);
    const auto t0 = clock::now();
    fe->Update();
    reextract.push_back(ms(t0, clock::now()));
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.85, 0.75);
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->AddRenderer(ren);
  double frame[2] = {0, 0};
  int k = 0;
  for (auto [w, h] : {std::pair{640, 480}, std::pair{1600, 1200}}) {
    win->SetSize(w, h);
    ren->ResetCamera();
    vtkCamera *cam = ren->GetActiveCamera();
    cam->ParallelProjectionOn();
    cam->SetPosition(0, -1, 0); // anterior: looking along +y (LPS: towards posterior)
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 0, 1);
    ren->ResetCamera();
    cam->Azimuth(30);
    cam->Elevation(15);
    cam->OrthogonalizeViewUp();
    win->Render(); // first frame: context and buffer set-up
    std::vector<double> times;
    for (int f = 0; f < o.frames; ++f) {
      cam->Azimuth(1e-3); // a new view each frame, as an interactive rotation would give
      const auto t0 = clock::now();
      win->Render();
      win->WaitForCompletion();
      times.push_back(ms(t0, clock::now()));
    }
    frame[k++] = median(times);
  }
  const std::string renderer = btv::currentContextDescription();
  std::printf("%-5s %-22s %10s %10lld %12.1f %12.1f %10.1f\n", "VTK", "flying edges + mesh", "",
              static_cast<long long>(triangles), frame[0], frame[1], median(reextract));
  std::printf("      (survivors column: triangles; cull column: re-extraction after an isovalue "
              "change; first extraction %.1f ms; %s)\n",
              median(extract), renderer.c_str());
  return 0;
}

// --- quality ---------------------------------------------------------------------------------

/// Error statistics of one method against the analytic surface, over the pixels where both hit.
/// Along the ray: only where both hits lie on the same sheet (within one voxel); a ray that meets
/// another sheet first (a ripple the reconstruction flattened or invented) is counted apart.
/// Geometric: the first-order distance |rho - 0.5| / |grad rho| of the hit from the analytic
/// isosurface, in voxels. Value: |rho - 0.5| at the hit, in signal units (as Rossl et al. 2003).
struct Errors {
  double sumD2 = 0, maxD = 0, sumG2 = 0, maxG = 0, sumV2 = 0, maxV = 0;
  int n = 0, same = 0;
  void add(double alongRay, double geometric, double value) {
    ++n;
    if (std::abs(alongRay) < 1.0) {
      ++same;
      sumD2 += alongRay * alongRay;
      maxD = std::max(maxD, std::abs(alongRay));
    }
    sumG2 += geometric * geometric;
    maxG = std::max(maxG, std::abs(geometric));
    sumV2 += value * value;
    maxV = std::max(maxV, std::abs(value));
  }
  void print(const std::string &label) const {
    auto rms = [](double s, int k) { return k ? std::sqrt(s / k) : 0.0; };
    std::printf("%-32s %6d %6.2f%% %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f\n", label.c_str(), n,
                n ? 100.0 * (n - same) / n : 0.0, rms(sumD2, same), maxD, rms(sumG2, n), maxG,
                rms(sumV2, n), maxV);
  }
};

int runQuality(int size) {
  constexpr int kN = 41;
  constexpr double kIso = 0.5;
  auto scan = btv::makeSynthetic("ml:41");
  if (!scan)
    return fail(scan.error().message);
  const double h = 2.0 / (kN - 1);
  auto ml = [&](const Eigen::Vector3d &lattice) {
    const Eigen::Vector3d p = Eigen::Vector3d::Constant(-1.0) + h * lattice;
    return btv::marschnerLobb(p.x(), p.y(), p.z());
  };
  // Rays in lattice coordinates (sample i at i), and the analytic signal along one, inside the
  // sampled cube only (the analytic signal continues beyond it).
  auto shifted = [](btv::PixelRay r, const Eigen::Vector3d &offset) {
    r.origin += glm::dvec3(offset.x(), offset.y(), offset.z());
    return r;
  };
  auto analyticFirstHit = [&](const btv::PixelRay &ray) {
    auto f = [&](double t) {
      const Eigen::Vector3d q = ray.at(t);
      if ((q.array() < 0).any() || (q.array() > kN - 1).any())
        return std::nan("");
      return ml(q) - kIso;
    };
    return btv::firstCrossing(f, 0.0, ray.length, 0.01);
  };
  auto geometric = [&](const Eigen::Vector3d &q) { // first-order distance, voxels
    Eigen::Vector3d g;
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[c] = 1e-4;
      g[c] = (ml(q + e) - ml(q - e)) / 2e-4;
    }
    return (ml(q) - kIso) / std::max(g.norm(), 1e-12);
  };
  auto ctx = btv::HeadlessContext::create();
  if (!ctx)
    return fail("bench quality: " + ctx.error().message);
  std::printf("device: %s; ML %d^3, isovalue %.2f, %dx%d, orthographic anterior, azimuth 30, "
              "elevation 20\n",
              ctx.value()->description().c_str(), kN, kIso, size, size);
  std::printf("pixels: hit by the method and the analytic surface; other: the ray meets another "
              "sheet first (|along| >= 1 voxel)\nalong: distance along the view ray on the same "
              "sheet (voxels); geom: |rho-0.5|/|grad rho| (voxels); value: |rho-0.5|\n");
  std::printf("%-32s %6s %7s %8s %8s %8s %8s %8s %8s\n", "method", "pixels", "other", "RMSalong",
              "maxalong", "RMSgeom", "maxgeom", "RMSvalue", "maxvalue");
  auto measure = [&](const btv::BTVolume &v, const std::string &label) -> int {
    auto r = btv::Renderer::create();
    if (!r)
      return fail(r.error().message);
    btv::UploadOptions up;
    up.prune = false;
    if (auto s = r.value()->upload(v, up); !s)
      return fail(s.error().message);
    btv::RenderOptions ro;
    ro.width = ro.height = size;
    ro.surfaces = {btv::IsoSurface{static_cast<float>(kIso)}};
    const btv::Camera cam = btv::Camera::standard(v, btv::StandardView::Anterior, 30, 20);
    auto img = r.value()->render(cam, ro);
    if (!img)
      return fail(img.error().message);
    const btv::ViewMatrices vm = btv::viewMatrices(cam, v, size, size);
    const Eigen::Vector3d off = v.latticeOffset().cast<double>();
    Errors e;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const float d = img->distance[static_cast<std::size_t>(y) * size + x];
        if (std::isnan(d))
          continue;
        const btv::PixelRay ray = shifted(btv::pixelRay(vm, x, y, size, size), off);
        const double ta = analyticFirstHit(ray);
        if (std::isnan(ta))
          continue;
        const Eigen::Vector3d hit = ray.at(static_cast<double>(d));
        e.add(d - ta, geometric(hit), ml(hit) - kIso);
      }
    e.print(label);
    return 0;
  };
  for (btv::FilterKind fk : btv::kAllFilters)
    for (btv::PartitionKind pk : btv::kAllPartitions)
      for (btv::Continuity c :
           {btv::Continuity::C0, btv::Continuity::C1Soft, btv::Continuity::C1}) {
        auto f = btv::FilterLibrary::get(fk, pk, c);
        if (!f)
          continue; // exact C1 is unusable on Freudenthal and face-divided
        auto v = btv::convolve(scan.value(), *f.value(), {});
        if (!v)
          return fail(v.error().message);
        const std::string label = btv::FilterLibrary::name(fk, pk, c);
        if (int rc = measure(v.value(), label); rc != 0)
          return rc;
      }
  // Trilinear marching cubes (VTK flying edges) on the same samples, through the same rays (the
  // B-spline face-centred volume's camera; the mesh is in sample coordinates).
  auto bs = btv::FilterLibrary::get(btv::FilterKind::BSpline, btv::PartitionKind::FaceCentered,
                                    btv::Continuity::C0);
  if (!bs)
    return fail(bs.error().message);
  auto v = btv::convolve(scan.value(), *bs.value(), {});
  if (!v)
    return fail(v.error().message);
  // In lattice units: a point of the mesh is directly a lattice point of the BT volume.
  vtkSmartPointer<vtkImageData> image = btv::vtk::wrapSamples(scan.value());
  vtkSmartPointer<vtkFlyingEdges3D> fe = btv::vtk::flyingEdges(image, kIso);
  fe->Update();
  vtkNew<vtkOBBTree> tree;
  tree->SetDataSet(fe->GetOutput());
  tree->BuildLocator();
  const btv::Camera cam = btv::Camera::standard(v.value(), btv::StandardView::Anterior, 30, 20);
  const btv::ViewMatrices vm = btv::viewMatrices(cam, v.value(), size, size);
  const Eigen::Vector3d off = v->latticeOffset().cast<double>();
  Errors e;
  vtkNew<vtkPoints> hits;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const btv::PixelRay ray = shifted(btv::pixelRay(vm, x, y, size, size), off);
      const Eigen::Vector3d end = ray.at(ray.length);
      double a[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
      double b[3] = {end.x(), end.y(), end.z()};
      if (tree->IntersectWithLine(a, b, hits, nullptr) == 0 || hits->GetNumberOfPoints() == 0)
        continue;
      double tm = 1e300;
      for (vtkIdType i = 0; i < hits->GetNumberOfPoints(); ++i) {
        double p[3];
        hits->GetPoint(i, p);
        tm = std::min(tm, (Eigen::Vector3d(p[0], p[1], p[2]) - ray.at(0.0)).norm());
      }
      const double ta = analyticFirstHit(ray);
      if (std::isnan(ta))
        continue;
      const Eigen::Vector3d hit = ray.at(tm);
      e.add(tm - ta, geometric(hit), ml(hit) - kIso);
    }
  e.print("trilinear marching cubes (VTK)");
  return 0;
}

} // namespace

void addBenchVtk(CLI::App *bench, Action &action) {
  auto mc = std::make_shared<McCli>();
  auto *cmd = bench->add_subcommand("mc", "Time VTK's flying edges and mesh rendering on a scan");
  addScanInput(cmd, mc->scan);
  cmd->add_option("--iso", mc->iso, "Isovalue (repeat for the re-extraction latency)")->required();
  cmd->add_option("--frames", mc->frames, "Frames per measurement")->capture_default_str();
  cmd->callback([mc, &action] { action = [mc] { return runMc(*mc); }; });

  auto size = std::make_shared<int>(256);
  auto *q = bench->add_subcommand(
      "quality", "Distance from the analytic Marschner-Lobb isosurface, every filter and "
                 "partition, beside trilinear marching cubes");
  q->add_option("--size", *size, "Image size (square)")->capture_default_str();
  q->callback([size, &action] { action = [size] { return runQuality(*size); }; });
}

} // namespace btvol
