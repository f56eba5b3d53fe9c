// Pass 2 of the marching-cubes reference: triangles in scan lattice coordinates, moved into the
// BT volume's voxel coordinates (minus uOffset), with normals to eye space.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uLatticeToClip;
uniform mat3 uNormalToEye;
uniform vec3 uOffset;
out vec3 vNormal;
void main() {
  gl_Position = uLatticeToClip * vec4(aPosition - uOffset, 1.0);
  vNormal = uNormalToEye * aNormal;
}
