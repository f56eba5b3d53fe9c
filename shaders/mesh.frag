// The same G-buffer as the ray pass: eye-space normal (w = 1 marks a hit) and a distance that
// orders the surfaces along the pixel's ray (window depth is monotonic along it).
in vec3 vNormal;
layout(location = 0) out vec4 oNormal;
layout(location = 1) out float oDistance;
void main() {
  oNormal = vec4(normalize(vNormal), 1.0);
  oDistance = gl_FragCoord.z;
}
