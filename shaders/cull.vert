// Pass 1 (cull): one point per tetrahedron of the active bricks, gl_VertexID =
// (activeIndex * brickVoxels + localVoxel) * uTetCount + h; or, with BTV_CULL_PER_VOXEL, one
// point per voxel, gl_VertexID = activeIndex * brickVoxels + localVoxel. Points past the
// volume's edge (in a partial last brick) become 0xffffffff, which the geometry shader drops.
out uint vId; // the tetrahedron's id, voxel * uTetCount + h (per voxel: the voxel's index)
uniform int uBrickPoints; // points per brick: brickVoxels (* uTetCount per tetrahedron)
void main() {
  int id = gl_VertexID;
  uint brick = activeBrick[id / uBrickPoints];
  int r = id % uBrickPoints;
#ifdef BTV_CULL_PER_VOXEL
  int local = r;
#else
  int local = r / uTetCount;
  int h = r % uTetCount;
#endif
  int mask = (1 << uBrickShift) - 1;
  ivec3 b = ivec3(int(brick) % uVoxelBricks.x, (int(brick) / uVoxelBricks.x) % uVoxelBricks.y,
                  int(brick) / (uVoxelBricks.x * uVoxelBricks.y));
  ivec3 v = (b << uBrickShift) +
            ivec3(local & mask, (local >> uBrickShift) & mask, local >> (2 * uBrickShift));
  uint voxel = uint((v.z * uDims.y + v.y) * uDims.x + v.x);
  if (any(greaterThanEqual(v, uDims)))
    vId = 0xffffffffu;
  else
#ifdef BTV_CULL_PER_VOXEL
    vId = voxel;
#else
    vId = voxel * uint(uTetCount) + uint(h);
#endif
}
