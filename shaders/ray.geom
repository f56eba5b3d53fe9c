// Pass 2 (ray): expands a tetrahedron into its four faces, each wound outward, so that with
// back-face culling every pixel of the tetrahedron's projection gets exactly one fragment, on the
// face where the view ray enters.
layout(points) in;
layout(triangle_strip, max_vertices = 12) out;
in uint vTet[];
flat out uint gTet;

uniform mat4 uLatticeToClip;
void main() {
  uint id = vTet[0];
  int h = int(id % uint(uTetCount));
  vec3 voxel = vec3(voxelOf(id / uint(uTetCount)));
  vec3 p[4];
  for (int i = 0; i < 4; ++i)
    p[i] = voxel + tetVertex(h, i);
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
    vec3 tri[3] = vec3[3](a, b, c);
    for (int k = 0; k < 3; ++k) {
      gTet = id;
      gl_Position = uLatticeToClip * vec4(tri[k], 1.0);
      EmitVertex();
    }
    EndPrimitive();
  }
}
