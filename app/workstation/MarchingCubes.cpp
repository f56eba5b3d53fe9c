#include "MarchingCubes.h"

#include "mesh/VtkSurface.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cstring>

namespace btview {

btv::MeshRenderer::Mesh MarchingCubes::extract(const btv::ScalarVolume &scan, float isovalue) {
  btv::MeshRenderer::Mesh mesh;
  if (scan.sampleCount() == 0)
    return mesh;
  vtkSmartPointer<vtkImageData> image = btv::vtk::wrapSamples(scan);
  vtkSmartPointer<vtkFlyingEdges3D> contour = btv::vtk::flyingEdges(image, isovalue);
  contour->Update();
  vtkPolyData *out = contour->GetOutput();
  const vtkIdType n = out->GetNumberOfPoints();
  vtkDataArray *normals = out->GetPointData()->GetNormals();
  mesh.positions.resize(static_cast<std::size_t>(n) * 3);
  mesh.normals.resize(static_cast<std::size_t>(n) * 3);
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3], q[3] = {0.0, 0.0, 1.0};
    out->GetPoint(i, p);
    if (normals)
      normals->GetTuple(i, q);
    for (int c = 0; c < 3; ++c) {
      mesh.positions[static_cast<std::size_t>(i) * 3 + c] = static_cast<float>(p[c]);
      mesh.normals[static_cast<std::size_t>(i) * 3 + c] = static_cast<float>(q[c]);
    }
  }
  vtkCellArray *polys = out->GetPolys();
  mesh.indices.reserve(static_cast<std::size_t>(polys->GetNumberOfCells()) * 3);
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
    if (ids->GetNumberOfIds() == 3)
      for (int c = 0; c < 3; ++c)
        mesh.indices.push_back(static_cast<std::uint32_t>(ids->GetId(c)));
  return mesh;
}

btv::Result<std::vector<std::size_t>>
ScanMeshes::prepare(const std::shared_ptr<const btv::ScalarVolume> &scan,
                    const std::vector<btv::IsoSurface> &surfaces) {
  if (!m_renderer) {
    auto r = btv::MeshRenderer::create();
    if (!r)
      return r.error();
    m_renderer = std::move(r).value();
    m_slots = 0;
  }
  if (m_scan.lock() != scan)
    m_slots = 0;
  m_scan = scan;
  std::vector<std::size_t> triangles;
  for (std::size_t k = 0; k < surfaces.size() && k < m_iso.size(); ++k) {
    if (static_cast<int>(k) >= m_slots || m_iso[k] != surfaces[k].value) {
      const btv::MeshRenderer::Mesh mesh = MarchingCubes::extract(*scan, surfaces[k].value);
      m_renderer->setMesh(static_cast<int>(k), mesh);
      m_iso[k] = surfaces[k].value;
      m_triangles[k] = mesh.triangles();
    }
    triangles.push_back(m_triangles[k]);
  }
  m_slots = std::max(m_slots, static_cast<int>(triangles.size()));
  return triangles;
}

void ScanMeshes::reset() {
  m_renderer.reset();
  m_slots = 0;
}

} // namespace btview
