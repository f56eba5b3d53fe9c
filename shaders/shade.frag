// Pass 3 (shade): deferred Gooch cool-to-warm shading (or Phong) of the G-buffer's normals.
in vec2 vUv;
out vec4 oColor;
uniform sampler2D uNormal;
uniform vec4 uSurfaceColor;   // rgb, opacity
uniform vec4 uBackground;
uniform bool uPhong;
uniform vec3 uLightEye;       // unit vector towards the light, eye space
void main() {
  vec4 n4 = texture(uNormal, vUv);
  if (n4.w == 0.0) {
    oColor = uBackground;
    return;
  }
  vec3 n = normalize(n4.xyz);
  if (n.z < 0.0)
    n = -n; // two-sided: the surface is seen from the camera's side
  vec3 base = uSurfaceColor.rgb;
  float ndl = dot(n, uLightEye);
  vec3 color;
  if (uPhong) {
    vec3 h = normalize(uLightEye + vec3(0.0, 0.0, 1.0));
    color = base * (0.15 + 0.85 * max(ndl, 0.0)) + vec3(0.3) * pow(max(dot(n, h), 0.0), 40.0);
  } else {
    vec3 cool = vec3(0.0, 0.0, 0.55) + 0.25 * base;
    vec3 warm = vec3(0.3, 0.3, 0.0) + 0.5 * base;
    float t = 0.5 * (1.0 + ndl);
    color = mix(cool, warm, t);
  }
  oColor = vec4(color, 1.0);
}
