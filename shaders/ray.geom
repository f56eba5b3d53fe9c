// Pass 2 (ray): expands a tetrahedron into its four faces, each wound outward, so that with
// back-face culling every pixel of the tetrahedron's projection gets a fragment on the face where
// the view ray enters. Each face is grown by a quarter pixel in screen space (conservative
// coverage): the rasterizer snaps vertices to its sub-pixel grid, so a pixel whose ray crosses the
// tetrahedron just inside an edge could otherwise go only to the neighbour, whose exact ray clip
// then misses, and leave a hole. Fragments whose ray misses the tetrahedron are discarded.
layout(points) in;
layout(triangle_strip, max_vertices = 12) out;
in uint vTet[];
flat out uint gTet;
flat out vec4 gW[5]; // the tetrahedron's 20 weights, gathered once here rather than per fragment

uniform mat4 uLatticeToClip;
uniform vec2 uViewport;
const float kGrowPixels = 0.25;
void main() {
  uint id = vTet[0];
  int h = int(id % uint(uTetCount));
  vec3 voxel = vec3(voxelOf(id / uint(uTetCount)));
  vec3 p[4];
  for (int i = 0; i < 4; ++i)
    p[i] = voxel + tetVertex(h, i);
  // Tetrahedra wholly outside the image (zoomed-in views, tiles of a large image) are dropped
  // before their weights are gathered; the margin covers the faces' growth.
  vec4 clip[4];
  for (int i = 0; i < 4; ++i)
    clip[i] = uLatticeToClip * vec4(p[i], 1.0);
  vec2 margin = vec2(1.0) + 8.0 * kGrowPixels / uViewport;
  // All four vertices beyond the right, top, left or bottom edge.
  bool right = true, top = true, left = true, bottom = true;
  for (int i = 0; i < 4; ++i) {
    if (clip[i].w <= 0.0) {
      right = top = left = bottom = false;
      break;
    }
    vec2 ndc = clip[i].xy / clip[i].w;
    right = right && ndc.x > margin.x;
    top = top && ndc.y > margin.y;
    left = left && ndc.x < -margin.x;
    bottom = bottom && ndc.y < -margin.y;
  }
  if (right || top || left || bottom)
    return;
  float w[20];
  gatherWeights(id / uint(uTetCount), h, w);
  vec4 wpack[5];
  for (int k = 0; k < 5; ++k)
    wpack[k] = vec4(w[4 * k], w[4 * k + 1], w[4 * k + 2], w[4 * k + 3]);
  const ivec4 faces[4] = ivec4[4](ivec4(1, 2, 3, 0), ivec4(0, 3, 2, 1), ivec4(0, 1, 3, 2),
                                  ivec4(0, 2, 1, 3));
  for (int f = 0; f < 4; ++f) {
    ivec4 fi = faces[f];
    vec3 a = p[fi.x], b = p[fi.y], c = p[fi.z];
    // Outward: the opposite vertex lies behind the face's normal.
    if (dot(cross(b - a, c - a), p[fi.w] - a) > 0.0) {
      vec3 t = b;
      b = c;
      c = t;
    }
    vec4 q[3] = vec4[3](uLatticeToClip * vec4(a, 1.0), uLatticeToClip * vec4(b, 1.0),
                        uLatticeToClip * vec4(c, 1.0));
    vec2 px[3];
    for (int k = 0; k < 3; ++k)
      px[k] = q[k].xy / q[k].w * 0.5 * uViewport;
    vec2 centre = (px[0] + px[1] + px[2]) / 3.0;
    for (int k = 0; k < 3; ++k) {
      // Moving each vertex away from the centroid grows the triangle by at least the distance
      // moved times the sine of its half-angle; twice the target covers all but extreme slivers.
      vec2 away = px[k] - centre;
      float len = length(away);
      vec2 grow = len > 1e-6 ? away / len * (2.0 * kGrowPixels) : vec2(0.0);
      gTet = id;
      gW = wpack;
      gl_Position = q[k] + vec4(grow / (0.5 * uViewport) * q[k].w, 0.0, 0.0);
      EmitVertex();
    }
    EndPrimitive();
  }
}
