// Shared declarations for the BT volume passes. The host prepends "#version 430 core" and the
// generated tables (BTV_TETS, BTV_CUBIC_UP, BTV_QUAD_UP) before this file.

// Weights: the C0/C1-shared storage grid, (N+1)^3 voxel slots x T point types, fp32 or fp16.
layout(std430, binding = 0) readonly buffer Weights32 { float weights32[]; };
layout(std430, binding = 1) readonly buffer Weights16 { uint weights16[]; }; // two halves each
// Per canonical tetrahedron h: 20 gather offsets (slots from the voxel's base slot).
layout(std430, binding = 2) readonly buffer Gather { int gatherDelta[]; };
// Per canonical tetrahedron h, 8 vec4: its four vertices (xyz, voxel units), then the four rows
// of its barycentric gradient G, so that lambda = G (q - v0) + e0.
layout(std430, binding = 3) readonly buffer TetGeometry { vec4 tetGeom[]; };

uniform ivec3 uDims;     // voxels per axis
uniform int uTetCount;   // tetrahedra per voxel (6, 12 or 24)
uniform int uTypeCount;  // point types per voxel slot
uniform bool uHalf;      // weights stored as fp16

float fetchWeight(uint slot) {
  if (uHalf) {
    vec2 pair = unpackHalf2x16(weights16[slot >> 1u]);
    return (slot & 1u) == 0u ? pair.x : pair.y;
  }
  return weights32[slot];
}

ivec3 voxelOf(uint voxelIndex) {
  int vi = int(voxelIndex);
  return ivec3(vi % uDims.x, (vi / uDims.x) % uDims.y, vi / (uDims.x * uDims.y));
}

uint baseSlot(ivec3 v) {
  ivec3 s = uDims + ivec3(1);
  return uint(((v.z * s.y + v.y) * s.x + v.x) * uTypeCount);
}

void gatherWeights(uint voxelIndex, int h, out float w[20]) {
  uint base = baseSlot(voxelOf(voxelIndex));
  for (int a = 0; a < 20; ++a)
    w[a] = fetchWeight(uint(int(base) + gatherDelta[h * 20 + a]));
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
