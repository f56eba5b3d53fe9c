// Pass 2 of the marching-cubes reference: triangles in scan lattice coordinates, moved into the
// BT volume's voxel coordinates (minus uOffset), with normals to eye space.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uLatticeToClip;
uniform mat3 uNormalToEye;
uniform vec3 uOffset;
// Clipping (btv::Clipping): half-spaces a · v + b >= 0 of voxel coordinates that stay.
uniform vec4 uClip[7];
uniform int uClipCount;
out vec3 vNormal;
out float gl_ClipDistance[7];
void main() {
  vec3 v = aPosition - uOffset;
  gl_Position = uLatticeToClip * vec4(v, 1.0);
  vNormal = uNormalToEye * aNormal;
  for (int i = 0; i < 7; ++i)
    gl_ClipDistance[i] = i < uClipCount ? dot(uClip[i].xyz, v) + uClip[i].w : 1.0;
}
