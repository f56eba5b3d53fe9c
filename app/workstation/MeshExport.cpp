#include "MeshExport.h"

#include "mesh/VtkSurface.h"

#include <vtkClipPolyData.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>

#include <QFileInfo>

#include <atomic>
#include <cmath>

namespace btview {

btv::Result<std::size_t> MeshExport::write(const btv::BTVolume &volume, float isovalue,
                                           const QString &path, int refinement,
                                           const btv::ProgressSink &progress,
                                           const btv::Clipping &clipping) {
  const std::string name = path.toStdString();
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext != QLatin1String("stl") && ext != QLatin1String("ply") && ext != QLatin1String("obj"))
    return btv::makeError("mesh export: " + name + ": use a .stl, .ply or .obj file name");
  refinement = std::max(1, refinement);
  const btv::IVec3 n = volume.dims() * refinement + btv::IVec3::Ones();
  const double h = 1.0 / refinement;
  const Eigen::Vector3d offset = volume.latticeOffset().cast<double>();

  vtkNew<vtkImageData> image;
  image->SetDimensions(n[0], n[1], n[2]);
  image->SetOrigin(offset.x(), offset.y(), offset.z());
  image->SetSpacing(h, h, h);
  vtkNew<vtkFloatArray> values;
  values->SetName("value");
  values->SetNumberOfTuples(static_cast<vtkIdType>(n[0]) * n[1] * n[2]);
  float *out = values->GetPointer(0);
  std::atomic<int> rows{0};
  std::atomic<bool> stop{false};
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < n[2]; ++k) {
    if (stop.load(std::memory_order_relaxed))
      continue;
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        // Stay a hair inside the closed domain so the border samples are defined.
        const Eigen::Vector3d p =
            offset + Eigen::Vector3d(std::min(i * h, volume.dims()[0] - 1e-9),
                                     std::min(j * h, volume.dims()[1] - 1e-9),
                                     std::min(k * h, volume.dims()[2] - 1e-9));
        const double v = volume.value(p);
        out[(static_cast<std::size_t>(k) * n[1] + j) * n[0] + i] =
            std::isfinite(v) ? static_cast<float>(v) : isovalue - 1.0f;
      }
    const int done = ++rows;
    if (progress.cancelled())
      stop = true;
#pragma omp critical
    progress.report(0.9 * done / n[2]);
  }
  if (stop)
    return btv::makeError("cancelled");
  image->GetPointData()->SetScalars(values);

  // Normals are dropped below (the writers' consumers recompute them from the faces).
  vtkSmartPointer<vtkFlyingEdges3D> contour = btv::vtk::flyingEdges(image, isovalue, false);
  contour->Update();
  vtkSmartPointer<vtkPolyData> mesh = contour->GetOutput();
  if (mesh->GetNumberOfPolys() == 0)
    return btv::makeError("mesh export: the isosurface at " + std::to_string(isovalue) +
                          " is empty");
  // Lattice coordinates to patient space (mm).
  vtkPoints *points = mesh->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    double q[3];
    points->GetPoint(i, q);
    const Eigen::Vector3d p = volume.placement.toPatient(Eigen::Vector3d(q[0], q[1], q[2]));
    points->SetPoint(i, p.data());
  }
  mesh->GetPointData()->SetNormals(nullptr);
  // The clipping's planes cut the triangles: what stays is n · x <= offset.
  vtkSmartPointer<vtkPolyData> kept = mesh;
  for (const btv::ClipPlane &p : clipping.planes()) {
    vtkNew<vtkPlane> plane;
    const Eigen::Vector3d origin = p.normal * p.offset;
    plane->SetOrigin(origin.data());
    plane->SetNormal(p.normal.x(), p.normal.y(), p.normal.z());
    vtkNew<vtkClipPolyData> clip;
    clip->SetInputData(kept);
    clip->SetClipFunction(plane);
    clip->InsideOutOn(); // keeps the negative side
    clip->Update();
    kept = clip->GetOutput();
  }
  if (kept->GetNumberOfPolys() == 0)
    return btv::makeError("mesh export: the clipping keeps none of the isosurface at " +
                          std::to_string(isovalue));
  mesh = kept;

  int ok = 0;
  if (ext == QLatin1String("stl")) {
    vtkNew<vtkSTLWriter> w;
    w->SetFileName(name.c_str());
    w->SetInputData(mesh);
    w->SetFileTypeToBinary();
    ok = w->Write();
  } else if (ext == QLatin1String("ply")) {
    vtkNew<vtkPLYWriter> w;
    w->SetFileName(name.c_str());
    w->SetInputData(mesh);
    w->SetFileTypeToBinary();
    ok = w->Write();
  } else {
    vtkNew<vtkOBJWriter> w;
    w->SetFileName(name.c_str());
    w->SetInputData(mesh);
    ok = w->Write();
  }
  if (ok != 1)
    return btv::makeError("mesh export: cannot write " + name);
  progress.report(1.0);
  return static_cast<std::size_t>(mesh->GetNumberOfPolys());
}

} // namespace btview
