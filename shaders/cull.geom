// Pass 1 (cull): keeps the tetrahedra whose Bernstein weights straddle the isovalue (the convex
// hull property bounds the cubic by its weights) and streams their ids, voxel * uTetCount + h,
// out (transform feedback), in id order either way.
//
// One invocation per tetrahedron gathers its 20 weights. With BTV_CULL_PER_VOXEL (software
// renderers, whose geometry stage runs on one thread), one invocation per voxel culls its
// tetrahedra in order from the distinct weights they read, each fetched once: the gather
// table's voxel codes follow the tetrahedra's (their count, the codes, then per tetrahedron and
// multi-index the place of its code among them).
layout(points) in;
#ifdef BTV_CULL_PER_VOXEL
layout(points, max_vertices = BTV_MAX_VOXEL_TETS) out; // kMaxVoxelTets: face-centred's 24
#else
layout(points, max_vertices = 1) out;
#endif
in uint vId[];
out uint tetId;
uniform float uIso;

void keep(float lo, float hi, uint id) {
  if (lo <= uIso && hi >= uIso) {
    tetId = id;
    EmitVertex();
    EndPrimitive();
  }
}

void main() {
  uint id = vId[0];
  if (id == 0xffffffffu)
    return;
#ifdef BTV_CULL_PER_VOXEL
  ivec3 v = voxelOf(id);
  uvec2 corner[8]; // per corner dx + 2 dy + 4 dz: its chunk, and its point type 0's index
  for (int c = 0; c < 8; ++c)
    corner[c] = weightIndex(v + ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1), 0);
  int codes = uTetCount * 20;
  int distinct = gatherCode[codes];
  float w[BTV_MAX_VOXEL_CODES];
  for (int u = 0; u < distinct; ++u) {
    int code = gatherCode[codes + 1 + u];
    uvec2 at = corner[code & 7];
    w[u] = fetchWeight(at.x, at.y + uint(code >> 3));
  }
  int slots = codes + 1 + distinct;
  for (int h = 0; h < uTetCount; ++h) {
    float lo = w[gatherCode[slots + h * 20]], hi = lo;
    for (int a = 1; a < 20; ++a) {
      float x = w[gatherCode[slots + h * 20 + a]];
      lo = min(lo, x);
      hi = max(hi, x);
    }
    keep(lo, hi, id * uint(uTetCount) + uint(h));
  }
#else
  float w[20];
  gatherWeights(id / uint(uTetCount), int(id % uint(uTetCount)), w);
  float lo = w[0], hi = w[0];
  for (int a = 1; a < 20; ++a) {
    lo = min(lo, w[a]);
    hi = max(hi, w[a]);
  }
  keep(lo, hi, id);
#endif
}
