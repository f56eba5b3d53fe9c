// Shared declarations for the BT volume passes. The host prepends "#version 430 core" and the
// generated tables (BTV_TETS, BTV_CUBIC_UP, BTV_QUAD_UP) before this file.

// Weights: the C0/C1-shared storage grid, (N+1)^3 storage voxels x T point types, fp32 or fp16,
// uploaded in bricks of 2^uBrickShift storage voxels per axis (the last brick on an axis may be
// smaller). Bricks that no kept voxel brick reads are not uploaded (near-background pruning).
// The weights are split over up to 8 buffers (whole bricks each); fp32 as bits, fp16 two to a
// word (the first in the low half).
layout(std430, binding = 6) readonly buffer Weights0 { uint weights0[]; };
layout(std430, binding = 7) readonly buffer Weights1 { uint weights1[]; };
layout(std430, binding = 8) readonly buffer Weights2 { uint weights2[]; };
layout(std430, binding = 9) readonly buffer Weights3 { uint weights3[]; };
layout(std430, binding = 10) readonly buffer Weights4 { uint weights4[]; };
layout(std430, binding = 11) readonly buffer Weights5 { uint weights5[]; };
layout(std430, binding = 12) readonly buffer Weights6 { uint weights6[]; };
layout(std430, binding = 13) readonly buffer Weights7 { uint weights7[]; };
// Per canonical tetrahedron h: 20 codes, type * 8 + dx + 2 dy + 4 dz: the weight of multi-index a
// is point type `type` of storage voxel voxel + (dx, dy, dz).
layout(std430, binding = 2) readonly buffer Gather { int gatherCode[]; };
// Per canonical tetrahedron h, 8 vec4: its four vertices (xyz, voxel units), then the four rows
// of its barycentric gradient G, so that lambda = G (q - v0) + e0.
layout(std430, binding = 3) readonly buffer TetGeometry { vec4 tetGeom[]; };
// Per storage brick: the index of its first storage voxel in the uploaded weights.
layout(std430, binding = 4) readonly buffer BrickOffsets { uint brickOffset[]; };
// The voxel bricks the cull pass visits (kept, and whose range contains the isovalue).
layout(std430, binding = 5) readonly buffer ActiveBricks { uint activeBrick[]; };

uniform ivec3 uDims;        // voxels per axis
uniform int uTetCount;      // tetrahedra per voxel (6, 12 or 24)
uniform int uTypeCount;     // point types per storage voxel
uniform bool uHalf;         // weights stored as fp16
uniform int uBrickShift;    // log2 of the brick edge
uniform ivec3 uVoxelBricks; // voxel bricks per axis
uniform ivec3 uSlotBricks;  // storage bricks per axis

uint fetchWord(uint chunk, uint i) {
  // Constant block names in each branch: arrays of buffer blocks need uniform indices.
  if (chunk == 0u) return weights0[i];
  if (chunk == 1u) return weights1[i];
  if (chunk == 2u) return weights2[i];
  if (chunk == 3u) return weights3[i];
  if (chunk == 4u) return weights4[i];
  if (chunk == 5u) return weights5[i];
  if (chunk == 6u) return weights6[i];
  return weights7[i];
}

float fetchWeight(uint chunk, uint e) {
  if (uHalf) {
    vec2 pair = unpackHalf2x16(fetchWord(chunk, e >> 1u));
    return (e & 1u) == 0u ? pair.x : pair.y;
  }
  return uintBitsToFloat(fetchWord(chunk, e));
}

ivec3 voxelOf(uint voxelIndex) {
  int vi = int(voxelIndex);
  return ivec3(vi % uDims.x, (vi / uDims.x) % uDims.y, vi / (uDims.x * uDims.y));
}

// Weight chunk and index in it of point type `type` of storage voxel s.
uvec2 weightIndex(ivec3 s, int type) {
  ivec3 b = s >> uBrickShift;
  ivec3 o = b << uBrickShift;
  ivec3 e = min(ivec3(1 << uBrickShift), uDims + ivec3(1) - o);
  ivec3 l = s - o;
  uint first = brickOffset[(b.z * uSlotBricks.y + b.y) * uSlotBricks.x + b.x];
  uint local = (first & 0x0fffffffu) + uint((l.z * e.y + l.y) * e.x + l.x);
  return uvec2(first >> 28u, local * uint(uTypeCount) + uint(type));
}

void gatherWeights(uint voxelIndex, int h, out float w[20]) {
  ivec3 v = voxelOf(voxelIndex);
  for (int a = 0; a < 20; ++a) {
    int code = gatherCode[h * 20 + a];
    ivec3 d = ivec3(code & 1, (code >> 1) & 1, (code >> 2) & 1);
    uvec2 at = weightIndex(v + d, code >> 3);
    w[a] = fetchWeight(at.x, at.y);
  }
}

vec3 tetVertex(int h, int i) { return tetGeom[h * 8 + i].xyz; }

// Change of the barycentric coordinates along a lattice-space vector d.
vec4 baryDelta(int h, vec3 d) {
  return vec4(dot(tetGeom[h * 8 + 4].xyz, d), dot(tetGeom[h * 8 + 5].xyz, d),
              dot(tetGeom[h * 8 + 6].xyz, d), dot(tetGeom[h * 8 + 7].xyz, d));
}

// Barycentric coordinates of q (voxel-local units) in canonical tetrahedron h.
vec4 barycentric(int h, vec3 q) {
  return baryDelta(h, q - tetVertex(h, 0)) + vec4(1.0, 0.0, 0.0, 0.0);
}

// Gradient (per lattice unit) of the cubic with weights w at barycentric point b.
vec3 cubicGradient(int h, in float w[20], vec4 b);

// de Casteljau: cubic (20) -> quadratic (10) at u, quadratic -> linear (4) at u.
void stepCubic(in float w[20], vec4 u, out float q[10]) {
  for (int n = 0; n < 10; ++n)
    q[n] = u.x * w[BTV_CUBIC_UP[n].x] + u.y * w[BTV_CUBIC_UP[n].y] +
           u.z * w[BTV_CUBIC_UP[n].z] + u.w * w[BTV_CUBIC_UP[n].w];
}
vec4 stepQuadratic(in float q[10], vec4 u) {
  vec4 o;
  for (int m = 0; m < 4; ++m)
    o[m] = u.x * q[BTV_QUAD_UP[m].x] + u.y * q[BTV_QUAD_UP[m].y] + u.z * q[BTV_QUAD_UP[m].z] +
           u.w * q[BTV_QUAD_UP[m].w];
  return o;
}

vec3 cubicGradient(int h, in float w[20], vec4 b) {
  float q[10];
  stepCubic(w, b, q);
  vec4 d = 3.0 * stepQuadratic(q, b); // derivatives with respect to the barycentric coordinates
  return d.x * tetGeom[h * 8 + 4].xyz + d.y * tetGeom[h * 8 + 5].xyz +
         d.z * tetGeom[h * 8 + 6].xyz + d.w * tetGeom[h * 8 + 7].xyz;
}
