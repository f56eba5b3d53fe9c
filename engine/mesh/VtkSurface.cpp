#include "mesh/VtkSurface.h"

#include <vtkFloatArray.h>
#include <vtkPointData.h>

namespace btv::vtk {

vtkSmartPointer<vtkImageData> wrapSamples(const ScalarVolume &scan, bool withSpacing) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(scan.dims[0], scan.dims[1], scan.dims[2]);
  image->SetOrigin(0.0, 0.0, 0.0);
  const Eigen::Vector3d sp =
      withSpacing ? scan.placement.spacing : Eigen::Vector3d(Eigen::Vector3d::Ones());
  image->SetSpacing(sp.x(), sp.y(), sp.z());
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName("value");
  // VTK only reads the samples; the array does not take ownership (save flag 1).
  values->SetArray(const_cast<float *>(scan.data.data()), static_cast<vtkIdType>(scan.data.size()),
                   1);
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkSmartPointer<vtkFlyingEdges3D> flyingEdges(vtkImageData *image, float isovalue, bool normals) {
  auto contour = vtkSmartPointer<vtkFlyingEdges3D>::New();
  contour->SetInputData(image);
  contour->SetValue(0, isovalue);
  contour->SetComputeNormals(normals ? 1 : 0);
  contour->ComputeScalarsOff();
  return contour;
}

} // namespace btv::vtk
