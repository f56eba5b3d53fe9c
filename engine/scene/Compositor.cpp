#include "scene/Compositor.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>

namespace btv {

namespace {
// LPS: +x left, +y posterior, +z superior.
char axisLetter(int axis, bool positive) {
  static const char pos[] = {'L', 'P', 'S'}, neg[] = {'R', 'A', 'I'};
  return positive ? pos[axis] : neg[axis];
}

std::string number(double v, int precision) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

std::string vec(const glm::dvec3 &v) {
  return "(" + number(v.x, 6) + "," + number(v.y, 6) + "," + number(v.z, 6) + ")";
}
} // namespace

std::string OrientationMarker::letters(const glm::dvec3 &lps) {
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(lps[a]) > std::abs(lps[b]); });
  std::string s(1, axisLetter(order[0], lps[order[0]] > 0));
  if (std::abs(lps[order[1]]) > std::tan(std::numbers::pi / 6.0) * std::abs(lps[order[0]]))
    s += axisLetter(order[1], lps[order[1]] > 0);
  return s;
}

OrientationMarker::Letters OrientationMarker::edgeLetters(const Camera &c) {
  const glm::dvec3 right = c.right(), up = c.imageUp();
  return {letters(-right), letters(right), letters(up), letters(-up)};
}

double OrientationMarker::exportScale(int width, int height) {
  return std::max(1.0, std::min(width, height) / 800.0);
}

void OrientationMarker::paint(Canvas &canvas, const PixelRect &area, const Camera &c, int topMargin,
                              double scale, bool assumed) {
  const glm::dvec3 f = glm::normalize(c.forward), right = c.right(), up = c.imageUp();
  const TextStyle font{std::clamp(area.height / 22, 10, static_cast<int>(18 * scale)), true};
  const int lineHeight = canvas.lineHeight(font);
  const int areaRight = area.x + area.width - 1, areaBottom = area.y + area.height - 1;

  // Edge letters, centred on each edge.
  Letters l = edgeLetters(c);
  if (assumed)
    for (std::string *s : {&l.left, &l.right, &l.top, &l.bottom})
      *s += '?';
  const std::array<int, 3> letterColor =
      assumed ? std::array<int, 3>{170, 170, 170} : std::array<int, 3>{255, 230, 120};
  const int m = static_cast<int>(std::lround(4 * scale));
  canvas.text(area.x + m, area.y, canvas.textWidth(l.left, font) + 2, area.height, TextAlign::Left,
              l.left, font, letterColor);
  const int rightWidth = canvas.textWidth(l.right, font) + 2;
  canvas.text(areaRight - m - rightWidth, area.y, rightWidth, area.height, TextAlign::Right,
              l.right, font, letterColor);
  canvas.text(area.x, area.y + m + topMargin, area.width, lineHeight, TextAlign::TopCentre, l.top,
              font, letterColor);
  canvas.text(area.x, areaBottom - m - lineHeight, area.width, lineHeight, TextAlign::TopCentre,
              l.bottom, font, letterColor);

  // Axis triad: the L, P and S axes projected onto the image, drawn back to front.
  const int r = std::clamp(area.height / 12, 14, static_cast<int>(40 * scale));
  const glm::dvec2 o(area.x + r + 2 * m + lineHeight, areaBottom - r - 2 * m - lineHeight);
  struct Axis {
    int index;
    double depth;
  };
  std::array<Axis, 3> axes{};
  for (int i = 0; i < 3; ++i)
    axes[static_cast<std::size_t>(i)] = {i, f[i]};
  std::sort(axes.begin(), axes.end(),
            [](const Axis &a, const Axis &b) { return a.depth > b.depth; });
  static const std::array<int, 3> colors[] = {{230, 80, 80}, {90, 200, 90}, {90, 140, 240}};
  for (const Axis &a : axes) {
    // The patient axis a.index, projected onto the image's right and up axes.
    const glm::dvec2 axis(right[a.index], -up[a.index]);
    canvas.line(o, o + axis * static_cast<double>(r), 2.0 * scale, colors[a.index]);
    const glm::dvec2 label = o + axis * (r + lineHeight * 0.6);
    canvas.text(label.x - lineHeight, label.y - lineHeight / 2.0, 2.0 * lineHeight, lineHeight,
                TextAlign::Centre, std::string(1, axisLetter(a.index, true)), font,
                colors[a.index]);
  }
}

PixelRect Compositor::tile(int index, int views, int width, int height) {
  const int cols = views == 1 ? 1 : 2, rows = views == 4 ? 2 : 1;
  const int c = index % cols, r = index / cols;
  const int x0 = c * width / cols, x1 = (c + 1) * width / cols;
  const int y0 = r * height / rows, y1 = (r + 1) * height / rows;
  return {x0, y0, x1 - x0, y1 - y0};
}

RgbaImage Compositor::compose(int width, int height, const std::array<std::uint8_t, 4> &background,
                              const std::vector<ComposedView> &views) {
  RgbaImage out{width, height, {}};
  out.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  composeInto(out.rgba.data(), width, height, static_cast<std::size_t>(width) * 4, background,
              views);
  return out;
}

void Compositor::composeInto(std::uint8_t *out, int width, int height, std::size_t stride,
                             const std::array<std::uint8_t, 4> &background,
                             const std::vector<ComposedView> &views) {
  for (int y = 0; y < height; ++y) {
    std::uint8_t *row = out + static_cast<std::size_t>(y) * stride;
    for (int x = 0; x < width; ++x)
      std::memcpy(row + static_cast<std::size_t>(x) * 4, background.data(), 4);
  }
  const int n = static_cast<int>(views.size());
  for (int i = 0; i < n; ++i) {
    const RgbaView &img = views[static_cast<std::size_t>(i)].image;
    if (img.rgba == nullptr)
      continue;
    const PixelRect t = tile(i, n, width, height);
    const int w = std::min(t.width, img.width), h = std::min(t.height, img.height);
    for (int y = 0; y < h; ++y)
      std::memcpy(
          out + static_cast<std::size_t>(t.y + y) * stride + static_cast<std::size_t>(t.x) * 4,
          img.rgba + static_cast<std::size_t>(y) * img.stride, static_cast<std::size_t>(w) * 4);
  }
}

TextStyle Compositor::captionStyle(const PixelRect &tile) {
  return {std::max(10, tile.height / 28), false};
}

void Compositor::annotate(Canvas &canvas, int width, int height,
                          const std::vector<ComposedView> &views) {
  const int n = static_cast<int>(views.size());
  for (int i = 0; i < n; ++i) {
    const ComposedView &v = views[static_cast<std::size_t>(i)];
    const PixelRect t = tile(i, n, width, height);
    const TextStyle font = captionStyle(t);
    const int captionHeight = n > 1 ? canvas.lineHeight(font) + 6 : 0;
    OrientationMarker::paint(canvas, t, v.view.camera, captionHeight,
                             OrientationMarker::exportScale(t.width, t.height),
                             v.orientationAssumed);
    if (n > 1)
      canvas.text(t.x + 8, t.y + 6, t.width - 16, t.height - 12, TextAlign::TopLeft, v.caption,
                  font, {255, 255, 255});
  }
}

std::string Compositor::colorName(const glm::vec3 &c) {
  auto channel = [](float v) {
    return static_cast<unsigned>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", channel(c.r), channel(c.g), channel(c.b));
  return buf;
}

std::string Compositor::describeCamera(const Camera &c) {
  return "target=" + vec(c.target) + " forward=" + vec(c.forward) + " up=" + vec(c.up) +
         " halfHeight=" + number(c.halfHeight, 6) + " zoom=" + number(c.zoom, 6) +
         " projection=" + (c.perspective ? "perspective" : "ortho");
}

std::string Compositor::describeSurfaces(const ViewSettings &settings) {
  std::string out;
  for (const Surface &s : settings.surfaces)
    if (s.visible) {
      if (!out.empty())
        out += ' ';
      out += number(s.value, 6) + ":" + colorName(s.color) + ":" + number(s.opacity, 3);
    }
  return out;
}

std::map<std::string, std::string>
Compositor::metadata(const std::string &scan, const ViewState &view, const std::string &software) {
  const ViewSettings &s = view.settings;
  std::map<std::string, std::string> text{{"Scan", scan},
                                          {"Isovalues", describeSurfaces(s)},
                                          {"Shading", s.phong ? "phong" : "gooch"},
                                          {"Camera", describeCamera(view.camera)},
                                          {"Software", software}};
  if (s.marchingCubes) {
    text["Filter"] = "marching-cubes";
    text["Reference"] = "vtkFlyingEdges3D of the scan samples (trilinear)";
    return text;
  }
  text["Filter"] = std::string(toString(s.choice.filter));
  text["Partition"] = std::string(toString(s.choice.partition));
  text["Continuity"] = std::string(toString(s.choice.continuity));
  return text;
}

std::map<std::string, std::string> Compositor::metadata(const std::string &scan,
                                                        const std::vector<ComposedView> &views,
                                                        int active, const std::string &software) {
  if (views.empty())
    return {};
  const ComposedView &a =
      views[static_cast<std::size_t>(std::clamp(active, 0, static_cast<int>(views.size()) - 1))];
  auto text = metadata(scan, a.view, software);
  if (views.size() > 1) {
    std::string ids;
    for (const ComposedView &v : views) {
      if (!ids.empty())
        ids += ',';
      ids += v.view.settings.marchingCubes ? std::string("marching-cubes")
                                           : v.view.settings.choice.id();
    }
    text["Layout"] = views.size() == 2 ? "1x2" : "2x2";
    text["Filters"] = ids;
  }
  return text;
}

} // namespace btv
