#pragma once
/// @file VtkSurface.h
/// @brief The scan in VTK and VTK's flying edges on it: the one path behind the workstation's
/// marching-cubes reference, its mesh export and btvol's VTK benchmarks.
///
/// Usage:
/// @code
///   vtkSmartPointer<vtkImageData> image = btv::vtk::wrapSamples(scan); // no copy
///   auto contour = btv::vtk::flyingEdges(image, 300.0f);
///   contour->Update();
///   vtkPolyData *mesh = contour->GetOutput(); // lattice coordinates, with normals
/// @endcode

#include "core/ScalarVolume.h"

#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkSmartPointer.h>

namespace btv::vtk {

/// The scan's samples as VTK image data, without a copy: the image refers to `scan.data`, so the
/// scan must outlive it. Sample (i,j,k) lies at (i,j,k) (lattice units), or with `withSpacing`
/// at the scan's spacing (mm), as a conventional viewer shows it.
vtkSmartPointer<vtkImageData> wrapSamples(const ScalarVolume &scan, bool withSpacing = false);

/// vtkFlyingEdges3D on `image` at `isovalue`, with point normals and without scalars; not yet
/// updated (benchmarks time Update()).
vtkSmartPointer<vtkFlyingEdges3D> flyingEdges(vtkImageData *image, float isovalue,
                                              bool normals = true);

} // namespace btv::vtk
