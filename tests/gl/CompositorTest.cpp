// The engine's compositor (scene/Compositor): tiles that cover the image once, each view's
// pixels in its tile, the annotations a canvas is asked to draw, and the PNG text. No GL
// context is needed: a recording canvas stands in for the program's font rendering.
#include "scene/Compositor.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace btv {
namespace {

/// Records what it is asked to draw; every character is 6 pixels wide, a line 10 high.
class RecordingCanvas final : public Canvas {
public:
  struct Text {
    double x, y, w, h;
    TextAlign align;
    std::string text;
    bool bold;
  };
  void text(double x, double y, double w, double h, TextAlign align, const std::string &t,
            const TextStyle &style, const std::array<int, 3> &) override {
    texts.push_back({x, y, w, h, align, t, style.bold});
  }
  void line(const glm::dvec2 &, const glm::dvec2 &, double, const std::array<int, 3> &) override {
    ++lines;
  }
  [[nodiscard]] int textWidth(const std::string &t, const TextStyle &) const override {
    return 6 * static_cast<int>(t.size());
  }
  [[nodiscard]] int lineHeight(const TextStyle &) const override { return 10; }
  std::vector<Text> texts;
  int lines = 0;
};

RgbaImage filled(int w, int h, std::array<std::uint8_t, 4> c) {
  RgbaImage img{w, h, {}};
  for (int i = 0; i < w * h; ++i)
    img.rgba.insert(img.rgba.end(), c.begin(), c.end());
  return img;
}

TEST(Compositor, TilesCoverTheImageOnce) {
  for (int views : {1, 2, 4})
    for (const auto &[w, h] : {std::pair{301, 199}, std::pair{64, 64}, std::pair{1, 3}}) {
      std::vector<int> covered(static_cast<std::size_t>(w * h), 0);
      for (int i = 0; i < views; ++i) {
        const PixelRect t = Compositor::tile(i, views, w, h);
        for (int y = t.y; y < t.y + t.height; ++y)
          for (int x = t.x; x < t.x + t.width; ++x)
            ++covered[static_cast<std::size_t>(y * w + x)];
      }
      EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int n) { return n == 1; }))
          << views << " views, " << w << "x" << h;
    }
  const PixelRect t = Compositor::tile(3, 4, 200, 100);
  EXPECT_EQ(t.x, 100);
  EXPECT_EQ(t.y, 50);
  EXPECT_EQ(t.width, 100);
  EXPECT_EQ(t.height, 50);
}

TEST(Compositor, ViewsLandInTheirTilesAndAreAnnotated) {
  const BTVolume v(PartitionKind::Freudenthal, IVec3(4, 4, 4), IVec3::Zero());
  std::vector<ComposedView> views(2);
  const RgbaImage red = filled(100, 100, {200, 0, 0, 255}),
                  blue = filled(100, 100, {0, 0, 200, 255});
  views[0].image = RgbaView::of(red);
  views[1].image = RgbaView::of(blue);
  views[0].view.setHome(v, {StandardView::Anterior});
  views[1].view.setHome(v, {StandardView::Superior});
  views[0].caption = "Cubic B-spline";
  views[1].caption = "Marching cubes";
  const RgbaImage out = Compositor::compose(200, 100, {0, 0, 0, 255}, views);
  ASSERT_EQ(out.rgba.size(), 200u * 100u * 4u);
  EXPECT_EQ(out.rgba[(50 * 200 + 50) * 4 + 0], 200);
  EXPECT_EQ(out.rgba[(50 * 200 + 150) * 4 + 2], 200);
  // Into rows of another stride (a QImage's, padded), the same pixels; short tiles show the
  // background.
  const std::size_t stride = 200 * 4 + 12;
  std::vector<std::uint8_t> padded(stride * 100, 7);
  std::vector<ComposedView> shortOne = views;
  const RgbaImage small = filled(60, 40, {0, 200, 0, 255});
  shortOne[1].image = RgbaView::of(small);
  Compositor::composeInto(padded.data(), 200, 100, stride, {1, 2, 3, 255}, shortOne);
  EXPECT_EQ(padded[50 * stride + 50 * 4 + 0], 200);
  EXPECT_EQ(padded[20 * stride + 130 * 4 + 1], 200); // inside the green 60x40
  EXPECT_EQ(padded[80 * stride + 180 * 4 + 2], 3);   // beyond it: the background
  EXPECT_EQ(padded[80 * stride + 200 * 4], 7);       // the row's padding untouched

  RecordingCanvas canvas;
  Compositor::annotate(canvas, 200, 100, views);
  auto drawn = [&](const std::string &t, double minX, double maxX) {
    return std::any_of(canvas.texts.begin(), canvas.texts.end(),
                       [&](const auto &r) { return r.text == t && r.x >= minX && r.x < maxX; });
  };
  // Anterior on the left tile: R on its left edge, L on its right; superior on the right tile:
  // A at the top. In a layout, each tile's caption is drawn in its top-left corner.
  EXPECT_TRUE(drawn("R", 0, 20));
  EXPECT_TRUE(drawn("L", 80, 100));
  EXPECT_TRUE(drawn("A", 100, 200));
  EXPECT_TRUE(drawn("Cubic B-spline", 0, 20));
  EXPECT_TRUE(drawn("Marching cubes", 100, 120));
  EXPECT_EQ(canvas.lines, 6); // an axis triad per tile

  // One view: no caption.
  RecordingCanvas single;
  Compositor::annotate(single, 100, 100, {views[0]});
  EXPECT_TRUE(std::none_of(single.texts.begin(), single.texts.end(),
                           [](const auto &r) { return r.text == "Cubic B-spline"; }));
}

TEST(Compositor, MetadataNamesTheActiveViewAndTheLayout) {
  ComposedView bt, mc;
  bt.view.settings.choice = {FilterKind::CatmullRom, PartitionKind::FaceDivided,
                             Continuity::C1Soft};
  bt.view.settings.surfaces = {{-500.0f, {1.0f, 0.0f, 0.0f}, 0.3f, true},
                               {300.0f, {0.0f, 0.0f, 1.0f}, 1.0f, true},
                               {999.0f, {0.0f, 1.0f, 0.0f}, 1.0f, false}};
  mc = bt;
  mc.view.settings.marchingCubes = true;
  auto text = Compositor::metadata("head", {bt, mc}, 0, "BTView test");
  EXPECT_EQ(text.at("Scan"), "head");
  EXPECT_EQ(text.at("Filter"), "catmull-rom");
  EXPECT_EQ(text.at("Partition"), "face-divided");
  EXPECT_EQ(text.at("Isovalues"), "-500:#ff0000:0.3 300:#0000ff:1");
  EXPECT_EQ(text.at("Layout"), "1x2");
  EXPECT_EQ(text.at("Filters"), bt.view.settings.choice.id() + ",marching-cubes");
  EXPECT_EQ(text.at("Software"), "BTView test");
  EXPECT_NE(text.at("Camera").find("projection=ortho"), std::string::npos);
  text = Compositor::metadata("head", {bt, mc}, 1, "BTView test");
  EXPECT_EQ(text.at("Filter"), "marching-cubes");
  EXPECT_EQ(text.count("Partition"), 0u);
  EXPECT_EQ(Compositor::metadata("head", {bt}, 0, "x").count("Layout"), 0u);
}

} // namespace
} // namespace btv
