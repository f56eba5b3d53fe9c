#pragma once
/// @file MarchingCubes.h
/// @brief The marching-cubes reference: VTK's vtkFlyingEdges3D on the scan's own samples.

#include "render/MeshRenderer.h"

#include "core/ScalarVolume.h"

namespace btview {

/// @brief Extracts the isosurface of the trilinear interpolation of a scan's samples, as
/// conventional viewers show it, so that a view can compare it with the BT volume's exact
/// surface of the same scan and isovalue.
///
/// Usage:
/// @code
///   btv::MeshRenderer::Mesh m = MarchingCubes::extract(scan, 300.0f);
///   renderer->setMesh(0, m);
/// @endcode
class MarchingCubes {
public:
  /// Positions in lattice coordinates (sample (i,j,k) at (i,j,k)), unit normals along the
  /// gradient in lattice units. Empty when the isovalue is outside the data.
  static btv::MeshRenderer::Mesh extract(const btv::ScalarVolume &scan, float isovalue);
};

} // namespace btview
