// Pass 1 (cull): one point per tetrahedron of the active bricks; gl_VertexID =
// (activeIndex * brickVoxels + localVoxel) * uTetCount + h. Points past the volume's edge (in a
// partial last brick) become 0xffffffff, which the geometry shader drops.
out uint vTet;
uniform int uBrickTets; // uTetCount << (3 * uBrickShift)
void main() {
  int id = gl_VertexID;
  uint brick = activeBrick[id / uBrickTets];
  int r = id % uBrickTets;
  int local = r / uTetCount;
  int h = r % uTetCount;
  int mask = (1 << uBrickShift) - 1;
  ivec3 b = ivec3(int(brick) % uVoxelBricks.x, (int(brick) / uVoxelBricks.x) % uVoxelBricks.y,
                  int(brick) / (uVoxelBricks.x * uVoxelBricks.y));
  ivec3 v = (b << uBrickShift) +
            ivec3(local & mask, (local >> uBrickShift) & mask, local >> (2 * uBrickShift));
  if (any(greaterThanEqual(v, uDims)))
    vTet = 0xffffffffu;
  else
    vTet = uint(((v.z * uDims.y + v.y) * uDims.x + v.x) * uTetCount + h);
}
