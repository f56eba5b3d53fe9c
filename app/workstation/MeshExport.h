#pragma once
/// @file MeshExport.h
/// @brief Isosurface meshes to STL, PLY or OBJ, extracted from the BT volume itself.

#include "core/BTVolume.h"
#include "core/Progress.h"
#include "core/Result.h"
#include "render/Frame.h"

#include <QString>

namespace btview {

/// @brief Samples the BT volume (the piecewise cubic the renderer ray-casts, not the trilinear
/// scan) on a grid `refinement` times finer than its voxels, runs VTK's vtkFlyingEdges3D on
/// those samples and writes the triangles in patient coordinates (mm, LPS) with VTK's writer for
/// the file's extension. The finer grid is what keeps the mesh close to the exact surface.
/// `clipping` (the view's crop box and plane) cuts the triangles at its planes (vtkClipPolyData):
/// no vertex lies beyond them.
///
/// Usage:
/// @code
///   auto n = MeshExport::write(volume, 300.0f, "bone.stl", 2);   // triangle count
/// @endcode
class MeshExport {
public:
  static btv::Result<std::size_t> write(const btv::BTVolume &volume, float isovalue,
                                        const QString &path, int refinement = 2,
                                        const btv::ProgressSink &progress = {},
                                        const btv::Clipping &clipping = {});
};

} // namespace btview
