// Pass 3 (shade): deferred shading of up to four isosurfaces. Each surface's G-buffer holds the
// normal and the distance of its first hit; the hits are sorted by distance and composited front
// to back with each surface's colour and opacity (a translucent one more opaque where it is seen
// at a slant: slantOpacity). Gooch cool-to-warm or Phong lighting.
in vec2 vUv;
out vec4 oColor;
uniform sampler2D uNormal[4];
uniform sampler2D uDistance[4];
uniform int uCount;
uniform vec4 uSurface[4];     // rgb, opacity
uniform vec4 uBackground;     // rgb, alpha (0 for a transparent background)
uniform bool uPhong;
uniform vec3 uLightEye;       // unit vector towards the light, eye space
uniform vec4 uGooch;          // blue, yellow, alpha, beta (GoochTones)
uniform sampler2D uUnderlay;  // a frame still being refined: its preview, where nothing is drawn
uniform bool uHasUnderlay;
// The cut faces (btv::Capper): where the ray enters through a clip plane, the scan's value there
// (r, NaN: none) and the entry's distance (g). A surface whose isovalue the value reaches shows
// it there, flat and windowed (width, level), instead of its hit.
uniform sampler2D uCap;
uniform bool uHasCaps;
uniform vec2 uCapWindow;
uniform float uIso[4];

vec3 shade(vec3 n, vec3 base) {
  if (n.z < 0.0)
    n = -n; // two-sided: the surface is seen from the camera's side
  float ndl = dot(n, uLightEye);
  if (uPhong) {
    vec3 h = normalize(uLightEye + vec3(0.0, 0.0, 1.0));
    return base * (0.15 + 0.85 * max(ndl, 0.0)) + vec3(0.3) * pow(max(dot(n, h), 0.0), 40.0);
  }
  // Gooch et al. 1998: the cool and warm tones mix blue and yellow with the diffuse colour.
  vec3 cool = vec3(0.0, 0.0, uGooch.x) + uGooch.z * base;
  vec3 warm = vec3(uGooch.y, uGooch.y, 0.0) + uGooch.w * base;
  return mix(cool, warm, 0.5 * (1.0 + ndl));
}

float slantOpacity(float opacity, float cosView) {
  if (opacity >= 1.0)
    return 1.0;
  float c = max(abs(cosView), 0.05);
  return 1.0 - pow(1.0 - opacity, 1.0 / c);
}

void main() {
  float dist[4];
  vec3 normal[4];
  bool capped[4];
  int order[4];
  int hits = 0;
  vec2 cap = uHasCaps ? texture(uCap, vUv).rg : vec2(0.0);
  for (int k = 0; k < 4; ++k) {
    if (k >= uCount)
      break;
    vec4 n4 = texture(uNormal[k], vUv);
    float d = texture(uDistance[k], vUv).r;
    capped[k] = uHasCaps && !isnan(cap.r) && cap.r >= uIso[k];
    if (capped[k]) {
      d = cap.g;
      n4 = vec4(0.0, 0.0, 1.0, 1.0);
    }
    if (n4.w == 0.0 || isnan(d))
      continue;
    // Insertion by distance.
    int i = hits++;
    while (i > 0 && dist[order[i - 1]] > d) {
      order[i] = order[i - 1];
      --i;
    }
    order[i] = k;
    dist[k] = d;
    normal[k] = normalize(n4.xyz);
  }
  vec3 color = vec3(0.0);
  float alpha = 0.0;
  for (int i = 0; i < hits; ++i) {
    int k = order[i];
    if (capped[k]) {
      // Flat, as a slice shows it: the cut face is not lit, and not a shell seen at a slant.
      float a = uSurface[k].a * (1.0 - alpha);
      float grey = clamp((cap.r - (uCapWindow.y - 0.5 * uCapWindow.x)) / uCapWindow.x, 0.0, 1.0);
      color += a * vec3(grey);
      alpha += a;
      continue;
    }
    float a = slantOpacity(uSurface[k].a, normal[k].z) * (1.0 - alpha);
    color += a * shade(normal[k], uSurface[k].rgb);
    alpha += a;
  }
  vec4 behind = uHasUnderlay && hits == 0 ? texture(uUnderlay, vUv) : uBackground;
  float bgA = behind.a * (1.0 - alpha);
  color += bgA * behind.rgb;
  alpha += bgA;
  oColor = vec4(alpha > 0.0 ? color / alpha : vec3(0.0), alpha);
}
