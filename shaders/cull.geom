// Pass 1 (cull): keeps the tetrahedra whose Bernstein weights straddle the isovalue (the convex
// hull property bounds the cubic by its weights) and streams their ids out (transform feedback).
layout(points) in;
layout(points, max_vertices = 1) out;
in uint vTet[];
out uint tetId;
uniform float uIso;
void main() {
  uint id = vTet[0];
  if (id == 0xffffffffu)
    return;
  uint voxel = id / uint(uTetCount);
  int h = int(id % uint(uTetCount));
  float w[20];
  gatherWeights(voxel, h, w);
  float lo = w[0], hi = w[0];
  for (int a = 1; a < 20; ++a) {
    lo = min(lo, w[a]);
    hi = max(hi, w[a]);
  }
  if (lo <= uIso && hi >= uIso) {
    tetId = id;
    EmitVertex();
    EndPrimitive();
  }
}
