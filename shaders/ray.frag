// Pass 2 (ray): intersects the view ray with the cubic exactly. The ray's segment inside the
// tetrahedron restricts the trivariate cubic to a univariate cubic in Bernstein form (four
// blossoms of the 20 weights). Its first root is isolated by Bernstein subdivision (Descartes'
// rule of signs on the Bernstein coefficients) and refined by bisection on an interval that holds
// exactly one root, which is robust at double and grazing roots. Writes the depth, the exact
// gradient normal and the hit's distance along the ray; misses are discarded.
flat in uint gTet;
flat in vec4 gW[5]; // the 20 weights, from the geometry shader
layout(location = 0) out vec4 oNormal;   // xyz: unit normal in eye space
layout(location = 1) out float oDistance; // lattice units along the ray from the view plane
uniform float uIso;
uniform mat4 uLatticeToClip;
uniform mat3 uNormalToEye;       // lattice gradient -> eye-space normal
uniform vec3 uRayDirLattice;     // orthographic: the view direction in lattice units (unit)
uniform vec3 uEyeLattice;        // perspective: the eye in lattice coordinates
uniform bool uPerspective;
uniform mat4 uClipToLattice;
uniform vec2 uViewport;
// Clipping (btv::Clipping): half-spaces a · v + b >= 0 of voxel coordinates that stay. They
// bound the ray's segment before its root is sought, so a surface ends exactly at a plane.
uniform vec4 uClip[7];
uniform int uClipCount;

int signChanges(vec4 c) {
  int n = 0;
  float last = 0.0;
  for (int i = 0; i < 4; ++i) {
    if (c[i] == 0.0)
      continue;
    if (last != 0.0 && sign(c[i]) != sign(last))
      ++n;
    last = c[i];
  }
  return n;
}

float bernstein(vec4 c, float u) {
  float v = 1.0 - u;
  return v * v * v * c.x + 3.0 * v * v * u * c.y + 3.0 * v * u * u * c.z + u * u * u * c.w;
}

// One root of the local cubic k on (0, 1), where k(0) and k(1) differ in sign: bisection.
float bisect(vec4 k) {
  float l = 0.0, r = 1.0;
  float fl = k.x;
  for (int i = 0; i < 26; ++i) {
    float m = 0.5 * (l + r);
    float fm = bernstein(k, m);
    if ((fm < 0.0) == (fl < 0.0)) {
      l = m;
      fl = fm;
    } else {
      r = m;
    }
  }
  return 0.5 * (l + r);
}

// Smallest root in [0, 1] of the cubic with Bernstein coefficients c, or -1. Intervals are
// visited left to right; one whose coefficients change sign once holds exactly one root.
// Intervals narrower than 1e-6 that still show two changes (a tangency) count as a root only
// when their end values differ in sign.
float firstRoot(vec4 c) {
  if (c.x == 0.0)
    return 0.0;
  float lo[24], hi[24];
  vec4 cs[24];
  lo[0] = 0.0;
  hi[0] = 1.0;
  cs[0] = c;
  int sp = 1;
  for (int iter = 0; iter < 256 && sp > 0; ++iter) {
    --sp;
    float a = lo[sp], b = hi[sp];
    vec4 k = cs[sp];
    int n = signChanges(k);
    if (n == 0)
      continue;
    bool endsDiffer = (k.x < 0.0) != (k.w < 0.0) && k.w != 0.0;
    if (n == 1)
      return a + (b - a) * (k.w == 0.0 ? 1.0 : bisect(k));
    if (b - a < 1e-6 || sp >= 22) {
      if (endsDiffer)
        return a + (b - a) * bisect(k);
      continue;
    }
    // Split at the midpoint (de Casteljau) and look at the left half first.
    vec3 d1 = 0.5 * (k.xyz + k.yzw);
    vec2 d2 = 0.5 * (d1.xy + d1.yz);
    float d3 = 0.5 * (d2.x + d2.y);
    float m = 0.5 * (a + b);
    lo[sp] = m;
    hi[sp] = b;
    cs[sp] = vec4(d3, d2.y, d1.z, k.w);
    ++sp;
    lo[sp] = a;
    hi[sp] = m;
    cs[sp] = vec4(k.x, d1.x, d2.x, d3);
    ++sp;
  }
  return -1.0;
}

void main() {
  uint voxelIndex = gTet / uint(uTetCount);
  int h = int(gTet % uint(uTetCount));
  vec3 voxel = vec3(voxelOf(voxelIndex));
  // This pixel's ray, from the near plane: the same ray for every tetrahedron it crosses, so
  // neighbours agree exactly at shared faces, edges and vertices.
  vec2 ndc = 2.0 * gl_FragCoord.xy / uViewport - 1.0;
  vec4 nearH = uClipToLattice * vec4(ndc, -1.0, 1.0);
  vec3 origin = nearH.xyz / nearH.w;
  vec3 dir = uPerspective ? normalize(origin - uEyeLattice) : uRayDirLattice;
  // Work from the point of the ray nearest the tetrahedron: barycentric coordinates taken from
  // the far-away near plane cancel catastrophically in float (1e-5 in value on fine partitions).
  float t0 = dot(voxel + tetVertex(h, 0) - origin, dir);
  vec3 local = origin + t0 * dir;
  vec4 l0 = barycentric(h, local - voxel);
  vec4 dl = baryDelta(h, dir);
  // Entry and exit: where the ray crosses the tetrahedron's four planes.
  float tIn = -1e30, tOut = 1e30;
  // A ray that runs within a face's plane (axis-aligned views of the lattice) is kept by both
  // tetrahedra that share the face, so that neither leaves a crack.
  for (int i = 0; i < 4; ++i) {
    if (abs(dl[i]) <= 1e-6) {
      if (l0[i] < -1e-5)
        discard; // parallel to this face and outside it
    } else if (dl[i] > 0.0) {
      tIn = max(tIn, -l0[i] / dl[i]);
    } else {
      tOut = min(tOut, -l0[i] / dl[i]);
    }
  }
  if (tIn > tOut + 1e-6)
    discard; // the fragment lies on the tetrahedron's outline but the ray misses it
  tOut = max(tOut, tIn);
  // Neighbours compute their shared face crossing from different plane equations, so in float
  // one's exit and the other's entry can leave a gap of ~1e-5 voxel where a root would be lost.
  // Overlap the segments instead: the cubic is extended just past the faces, where C0 continuity
  // makes it agree with the neighbour's.
  float pad = 1e-5;
  tIn -= pad;
  tOut += pad;
  for (int i = 0; i < uClipCount; ++i) {
    float at = dot(uClip[i].xyz, local) + uClip[i].w;
    float rate = dot(uClip[i].xyz, dir);
    if (rate == 0.0) {
      if (at < 0.0)
        discard; // parallel to the plane, on the side cut away
    } else if (rate > 0.0) {
      tIn = max(tIn, -at / rate);
    } else {
      tOut = min(tOut, -at / rate);
    }
  }
  if (tIn > tOut)
    discard; // this tetrahedron's part of the ray is cut away
  vec4 lin = l0 + tIn * dl;
  vec4 lout = l0 + tOut * dl;
  float w[20];
  for (int k = 0; k < 5; ++k) {
    w[4 * k] = gW[k].x;
    w[4 * k + 1] = gW[k].y;
    w[4 * k + 2] = gW[k].z;
    w[4 * k + 3] = gW[k].w;
  }
  float qa[10], qb[10];
  stepCubic(w, lin, qa);
  stepCubic(w, lout, qb);
  vec4 aa = stepQuadratic(qa, lin), ab = stepQuadratic(qa, lout), bb = stepQuadratic(qb, lout);
  vec4 c = vec4(dot(aa, lin), dot(aa, lout), dot(ab, lout), dot(bb, lout)) - vec4(uIso);
  if (all(greaterThan(c, vec4(0.0))) || all(lessThan(c, vec4(0.0))))
    discard; // no root: same-sign Bernstein coefficients
  float s = firstRoot(c);
  if (s < 0.0)
    discard;
  float tLocal = mix(tIn, tOut, s);
  vec3 hit = local + tLocal * dir;
  float tHit = t0 + tLocal;
  vec4 clip = uLatticeToClip * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
  vec3 g = cubicGradient(h, w, mix(lin, lout, s));
  vec3 n = normalize(uNormalToEye * g);
  oNormal = vec4(n, 1.0);
  oDistance = tHit; // lattice units along the ray from the near plane
}
