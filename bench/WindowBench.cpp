// The running window on the full chest CT (../shared/data/lidc-0314-chest-ct-full; skipped
// when absent), from a user's event to the frame on screen. It opens the scan with the
// window's defaults (the face-centred filter, skin over bone, the renderer Automatic takes)
// in the MPR + 3D layout, and times, through the widgets' events and frameSwapped:
//  - cursor3D: a click on the 3D surface, until the three slices through the hit are on screen
//    (own_ms: the 3D view's marker);
//  - cursorSlice: a click on the axial slice, until the coronal and sagittal slices through the
//    point are on screen (own_ms: the axial view's cursor);
//  - scrollSlice: a wheel step on the axial slice, until it and the 3D view's plane are on
//    screen (own_ms: the axial slice);
//  - clip3D: a drag of the crop box's face in the 3D view, until the 3D view shows the moved
//    box (own_ms: its first frame with it, at the drag's resolution; exact_ms: its exact frame
//    after the release) and the slices show its section;
//  - clipSlice: a drag of the crop box's edge on the axial slice, until the slice and the 3D
//    view show the moved box (own_ms: the slice; exact_ms: the 3D view's exact frame);
//  - clipPlane: a step of the free clip plane's slider (Clip dialog, facing the view) by 1 % of
//    its range, until the 3D view shows it (exact_ms: its exact frame after the release).
// It needs a display: xvfb-run -a -s "-screen 0 1280x1024x24" build/release/bench/btv_bench_window
#include "ClipDialog.h"
#include "Layout.h"
#include "MainWindow.h"
#include "SceneOverlay.h"
#include "SliceRender.h"
#include "SliceWidget.h"
#include "ViewWidget.h"
#include "WorkstationModel.h"

#include "render/Camera.h"
#include "scene/Slice.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QMouseEvent>
#include <QPushButton>
#include <QSlider>
#include <QStandardPaths>
#include <QWheelEvent>
#include <benchmark/benchmark.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

using namespace btview;

namespace {

constexpr qint64 kTimeoutMs = 600000; // the first exact frame on software OpenGL takes minutes

/// When a widget first put on screen a frame that satisfies a predicate: the predicate is
/// checked at each frame the widget renders, and the next frameSwapped after it counts.
class OnScreen {
public:
  OnScreen(QOpenGLWidget *widget, std::function<bool()> shows, const QElapsedTimer &clock)
      : m_shows(std::move(shows)), m_clock(clock) {
    m_swapped = QObject::connect(widget, &QOpenGLWidget::frameSwapped, widget, [this] {
      if (m_rendered && m_at < 0)
        m_at = m_clock.elapsed();
    });
    const auto rendered = [this] {
      if (!m_rendered && m_shows())
        m_rendered = true;
    };
    if (auto *v = qobject_cast<ViewWidget *>(widget))
      m_frame = QObject::connect(v, &ViewWidget::frameRendered, v, rendered);
    else if (auto *s = qobject_cast<SliceWidget *>(widget))
      m_frame = QObject::connect(s, &SliceWidget::frameRendered, s, rendered);
    else
      m_rendered = true; // an overlay only: the next frame shows it
  }
  ~OnScreen() {
    QObject::disconnect(m_swapped);
    QObject::disconnect(m_frame);
  }
  OnScreen(const OnScreen &) = delete;
  OnScreen &operator=(const OnScreen &) = delete;
  /// Ms from the clock's start to the frame on screen (-1: not yet).
  [[nodiscard]] qint64 at() const { return m_at; }
  /// For what only the overlay shows (ViewWidget::update): the next frame counts.
  void renderedNow() { m_rendered = true; }

private:
  std::function<bool()> m_shows;
  const QElapsedTimer &m_clock;
  QMetaObject::Connection m_swapped, m_frame;
  bool m_rendered = false;
  qint64 m_at = -1;
};

/// Runs the event loop until `done` holds or kTimeoutMs passed.
bool spinUntil(const std::function<bool()> &done) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > kTimeoutMs)
      return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  return true;
}

void sendMouse(QWidget *w, QEvent::Type type, QPointF pos, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
  QMouseEvent e(type, pos, w->mapToGlobal(pos), button, buttons, Qt::NoModifier);
  QCoreApplication::sendEvent(w, &e);
}

void click(QWidget *w, QPointF pos) {
  sendMouse(w, QEvent::MouseButtonPress, pos, Qt::LeftButton, Qt::LeftButton);
  sendMouse(w, QEvent::MouseButtonRelease, pos, Qt::LeftButton, Qt::NoButton);
}

bool sliceDone(SliceWidget *s, int before) {
  return s->frames() > before && !s->rendering();
}

/// The 3D view's exact frame of `clip` at full resolution is on screen.
bool exactOf(ViewWidget *v, const btv::Clipping &clip) {
  return v->shownConfig().clipping == clip && !v->showingProxy() && v->shownRefined() == 1.0 &&
         v->frameScale() == 1.0 && !v->rendering();
}

struct Window {
  std::unique_ptr<MainWindow> w;
  std::string why;
  ViewWidget *view = nullptr;
  SliceWidget *axial = nullptr, *coronal = nullptr, *sagittal = nullptr;
};

/// The window with the chest CT open in the MPR layout, its first exact frames on screen.
Window &window() {
  static Window win;
  if (win.w || !win.why.empty())
    return win;
  const QString path = QStringLiteral(BTV_SOURCE_DIR "/../shared/data/lidc-0314-chest-ct-full");
  if (!QFileInfo::exists(path)) {
    win.why = "missing " + path.toStdString();
    return win;
  }
  win.w = std::make_unique<MainWindow>();
  MainWindow &w = *win.w;
  w.resize(1200, 900);
  w.show();
  w.setViewLayout(QStringLiteral("mpr"));
  bool ended = false, ok = false;
  QObject::connect(&w, &MainWindow::conversionEnded, &w, [&](bool r) {
    ended = true;
    ok = r;
  });
  w.openPath(path);
  win.view = w.view(0);
  win.axial = w.sliceView(btv::SliceAxis::Axial);
  win.coronal = w.sliceView(btv::SliceAxis::Coronal);
  win.sagittal = w.sliceView(btv::SliceAxis::Sagittal);
  ViewWidget *v = win.view;
  if (!spinUntil([&] { return ended; }) || !ok) {
    win.why = "the chest CT did not convert: " + w.logText().right(400).toStdString();
    return win;
  }
  if (!spinUntil([&] {
        return v->hasFrame() && exactOf(v, v->config().clipping) && !win.axial->rendering() &&
               win.axial->frames() > 0 && win.coronal->frames() > 0 && win.sagittal->frames() > 0;
      }))
    win.why = "no exact frame of the chest CT";
  return win;
}

#define BTV_WINDOW_OR_SKIP(state, win)                                                             \
  Window &win = window();                                                                          \
  if (!win.why.empty()) {                                                                          \
    (state).SkipWithError(win.why.c_str());                                                        \
    return;                                                                                        \
  }

void report(benchmark::State &state, double own, double exact, int n) {
  if (own > 0)
    state.counters["own_ms"] = benchmark::Counter(own / n);
  if (exact > 0)
    state.counters["exact_ms"] = benchmark::Counter(exact / n);
}

void cursor3D(benchmark::State &state) {
  BTV_WINDOW_OR_SKIP(state, win);
  MainWindow &w = *win.w;
  ViewWidget *v = win.view;
  QElapsedTimer clock;
  double own = 0;
  int n = 0;
  for (auto _ : state) {
    // Two points on the skin of the chest seen from the front, in turn.
    const QPointF at(v->width() * (n % 2 ? 0.45 : 0.55), v->height() * 0.5);
    const std::optional<Eigen::Vector3d> before = w.cursorPoint();
    const int a = win.axial->frames(), c = win.coronal->frames(), s = win.sagittal->frames();
    OnScreen marker(
        v, [] { return true; }, clock);
    OnScreen axial(
        win.axial, [&] { return sliceDone(win.axial, a); }, clock);
    OnScreen coronal(
        win.coronal, [&] { return sliceDone(win.coronal, c); }, clock);
    OnScreen sagittal(
        win.sagittal, [&] { return sliceDone(win.sagittal, s); }, clock);
    QMetaObject::Connection moved = QObject::connect(&w.model(), &WorkstationModel::cursorChanged,
                                                     v, [&] { marker.renderedNow(); });
    clock.start();
    click(v, at);
    const bool ok = spinUntil([&] {
      return w.cursorPoint() != before && marker.at() >= 0 && axial.at() >= 0 &&
             coronal.at() >= 0 && sagittal.at() >= 0;
    });
    QObject::disconnect(moved);
    if (!ok) {
      state.SkipWithError("the click found no surface, or the slices never followed");
      return;
    }
    state.SetIterationTime(
        static_cast<double>(std::max({axial.at(), coronal.at(), sagittal.at()})) / 1000.0);
    own += static_cast<double>(marker.at());
    ++n;
  }
  report(state, own, 0, n);
}

void cursorSlice(benchmark::State &state) {
  BTV_WINDOW_OR_SKIP(state, win);
  MainWindow &w = *win.w;
  QElapsedTimer clock;
  double own = 0;
  int n = 0;
  for (auto _ : state) {
    const QPointF at(win.axial->width() * (n % 2 ? 0.4 : 0.6), win.axial->height() * 0.55);
    const int a = win.axial->frames(), c = win.coronal->frames(), s = win.sagittal->frames();
    OnScreen axial(
        win.axial, [&] { return sliceDone(win.axial, a); }, clock);
    OnScreen coronal(
        win.coronal, [&] { return sliceDone(win.coronal, c); }, clock);
    OnScreen sagittal(
        win.sagittal, [&] { return sliceDone(win.sagittal, s); }, clock);
    clock.start();
    click(win.axial, at);
    if (!spinUntil([&] { return axial.at() >= 0 && coronal.at() >= 0 && sagittal.at() >= 0; })) {
      state.SkipWithError("the slices never followed the cursor");
      return;
    }
    state.SetIterationTime(static_cast<double>(std::max(coronal.at(), sagittal.at())) / 1000.0);
    own += static_cast<double>(axial.at());
    ++n;
  }
  (void)w;
  report(state, own, 0, n);
}

void scrollSlice(benchmark::State &state) {
  BTV_WINDOW_OR_SKIP(state, win);
  MainWindow &w = *win.w;
  ViewWidget *v = win.view;
  QElapsedTimer clock;
  double own = 0;
  int n = 0;
  for (auto _ : state) {
    const int step = n % 2 ? -1 : 1;
    const int index = w.model().slice(win.axial->view()).index;
    const int a = win.axial->frames();
    OnScreen axial(
        win.axial, [&] { return sliceDone(win.axial, a); }, clock);
    OnScreen plane(
        v, [] { return true; }, clock);
    plane.renderedNow(); // the 3D view draws the plane in its overlay
    const QPointF at(win.axial->width() / 2.0, win.axial->height() / 2.0);
    QWheelEvent e(at, win.axial->mapToGlobal(at), QPoint(), QPoint(0, 120 * step), Qt::NoButton,
                  Qt::NoModifier, Qt::NoScrollPhase, false);
    clock.start();
    QCoreApplication::sendEvent(win.axial, &e);
    if (w.model().slice(win.axial->view()).index == index) {
      state.SkipWithError("the wheel did not scroll the axial slice");
      return;
    }
    if (!spinUntil([&] { return axial.at() >= 0 && plane.at() >= 0; })) {
      state.SkipWithError("the scrolled slice never showed");
      return;
    }
    state.SetIterationTime(static_cast<double>(std::max(axial.at(), plane.at())) / 1000.0);
    own += static_cast<double>(axial.at());
    ++n;
  }
  report(state, own, 0, n);
}

/// The crop box, a tenth in from the scan's bounds, set and drawn exactly.
bool setCropBox(Window &win) {
  MainWindow &w = *win.w;
  const btv::ScalarVolume &scan = *w.scan();
  const auto [lo, hi] = btv::patientBounds(scan.dims, scan.placement);
  btv::Clipping clip = w.model().clipping();
  if (!clip.box) {
    clip.box = {lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo)};
    w.setClipping(clip);
  }
  ViewWidget *v = win.view;
  return spinUntil([&] { return exactOf(v, w.model().clipping()) && !win.axial->rendering(); });
}

/// A drag of the crop box by one step on `on` (the 3D view or a slice), from its handle at
/// `at` to `to`, then the release.
struct DragTimes {
  qint64 first = -1;  ///< the 3D view's first frame with the moved box on screen
  qint64 slices = -1; ///< the last of `slices` with the box's moved section on screen
  qint64 exact = -1;  ///< the 3D view's exact frame after the release
};
std::optional<DragTimes> timeCropDrag(Window &win, QWidget *on, QPointF at, QPointF to,
                                      const std::vector<SliceWidget *> &slices, std::string &why) {
  MainWindow &w = *win.w;
  ViewWidget *v = win.view;
  QElapsedTimer clock;
  const btv::Clipping before = w.model().clipping();
  btv::Clipping moved;
  OnScreen first(
      v, [&] { return v->shownConfig().clipping == moved; }, clock);
  OnScreen full(
      v, [&] { return exactOf(v, moved); }, clock);
  std::vector<std::unique_ptr<OnScreen>> sections;
  for (SliceWidget *s : slices)
    sections.push_back(std::make_unique<OnScreen>(
        s, [s, n = s->frames()] { return sliceDone(s, n); }, clock));
  const auto sectionsShown = [&] {
    return std::all_of(sections.begin(), sections.end(),
                       [](const auto &o) { return o->at() >= 0; });
  };
  sendMouse(on, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  clock.start();
  sendMouse(on, QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
  moved = w.model().clipping();
  if (moved == before) {
    sendMouse(on, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
    why = "the drag did not move the crop box";
    return std::nullopt;
  }
  const bool shown = spinUntil([&] { return first.at() >= 0 && sectionsShown(); });
  sendMouse(on, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  if (!shown || !spinUntil([&] { return full.at() >= 0; })) {
    why = "the moved crop box never showed";
    return std::nullopt;
  }
  DragTimes t{first.at(), 0, full.at()};
  for (const auto &o : sections)
    t.slices = std::max(t.slices, o->at());
  return t;
}

void clip3D(benchmark::State &state) {
  BTV_WINDOW_OR_SKIP(state, win);
  MainWindow &w = *win.w;
  ViewWidget *v = win.view;
  // Seen from an angle, so that the x face's normal has a direction on the screen.
  w.model().setCamera(0, btv::Camera::standard(*v->volume(), btv::StandardView::Anterior, 30, 20));
  if (!setCropBox(win))
    return state.SkipWithError("the crop box was never drawn");
  double own = 0, exact = 0;
  int n = 0;
  for (auto _ : state) {
    const std::vector<CropFace> faces = cropFaces(*w.model().clipping().box);
    const auto face = std::find_if(faces.begin(), faces.end(),
                                   [](const CropFace &f) { return f.axis == 0 && f.high; });
    const auto at = v->screenPoint(face->centre);
    const auto further = v->screenPoint(face->centre + Eigen::Vector3d::UnitX());
    if (!at || !further || !v->cropFaceAt(*at))
      return state.SkipWithError("the crop box's face is not under its handle");
    const QPointF along = *further - *at;
    const QPointF to = *at + along * ((n % 2 ? -12.0 : 12.0) / std::hypot(along.x(), along.y()));
    std::string why;
    const auto t = timeCropDrag(win, v, *at, to, {win.axial, win.coronal, win.sagittal}, why);
    if (!t)
      return state.SkipWithError(why.c_str());
    state.SetIterationTime(static_cast<double>(std::max(t->first, t->slices)) / 1000.0);
    own += static_cast<double>(t->first);
    exact += static_cast<double>(t->exact);
    ++n;
  }
  report(state, own, exact, n);
}

void clipSlice(benchmark::State &state) {
  BTV_WINDOW_OR_SKIP(state, win);
  MainWindow &w = *win.w;
  if (!setCropBox(win))
    return state.SkipWithError("the crop box was never drawn");
  double own = 0, exact = 0;
  int n = 0;
  for (auto _ : state) {
    const std::vector<CropEdge> edges =
        cropBoxEdges(*w.model().clipping().box, win.axial->frame().geometry);
    const auto edge = std::find_if(edges.begin(), edges.end(),
                                   [](const CropEdge &e) { return e.axis == 0 && e.high; });
    const std::optional<QPointF> at =
        edge == edges.end() ? std::nullopt : win.axial->viewPoint(0.5 * (edge->a + edge->b));
    if (!at || !win.axial->cropEdgeAt(*at))
      return state.SkipWithError("the crop box's edge is not under its handle");
    const QPointF to = *at + QPointF(n % 2 ? -15.0 : 15.0, 0.0);
    std::string why;
    const auto t = timeCropDrag(win, win.axial, *at, to, {win.axial}, why);
    if (!t)
      return state.SkipWithError(why.c_str());
    state.SetIterationTime(static_cast<double>(std::max(t->first, t->slices)) / 1000.0);
    own += static_cast<double>(t->slices);
    exact += static_cast<double>(t->exact);
    ++n;
  }
  report(state, own, exact, n);
}

void clipPlane(benchmark::State &state) {
  BTV_WINDOW_OR_SKIP(state, win);
  MainWindow &w = *win.w;
  ViewWidget *v = win.view;
  if (!setCropBox(win))
    return state.SkipWithError("the crop box was never drawn");
  w.findChild<QAction *>(QStringLiteral("clipAction"))->trigger();
  auto *dialog = w.findChild<ClipDialog *>();
  auto *facing = dialog ? dialog->findChild<QPushButton *>(QStringLiteral("facingView")) : nullptr;
  auto *slider = dialog ? dialog->findChild<QSlider *>(QStringLiteral("planeOffset")) : nullptr;
  if (!facing || !slider) {
    state.SkipWithError("no Clip dialog");
    return;
  }
  facing->click(); // the plane through the box's middle, facing the view
  if (!spinUntil([&] { return exactOf(v, w.model().clipping()); })) {
    state.SkipWithError("the clip plane was never drawn");
    return;
  }
  QElapsedTimer clock;
  double exact = 0;
  int n = 0;
  for (auto _ : state) {
    const btv::Clipping before = w.model().clipping();
    btv::Clipping moved;
    OnScreen first(
        v, [&] { return v->shownConfig().clipping == moved; }, clock);
    OnScreen full(
        v, [&] { return exactOf(v, moved); }, clock);
    slider->setSliderDown(true);
    clock.start();
    slider->setValue(slider->value() + (n % 2 ? -10 : 10));
    moved = w.model().clipping();
    if (moved == before) {
      state.SkipWithError("the slider did not move the plane");
      return;
    }
    const bool shown = spinUntil([&] { return first.at() >= 0; });
    slider->setSliderDown(false);
    if (!shown || !spinUntil([&] { return full.at() >= 0; })) {
      state.SkipWithError("the moved plane never showed");
      return;
    }
    state.SetIterationTime(static_cast<double>(first.at()) / 1000.0);
    exact += static_cast<double>(full.at());
    ++n;
  }
  dialog->close();
  report(state, 0, exact, n);
}

} // namespace

BENCHMARK(cursor3D)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(cursorSlice)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(scrollSlice)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(clip3D)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(6);
BENCHMARK(clipSlice)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(6);
BENCHMARK(clipPlane)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(6);

int main(int argc, char **argv) {
  ViewWidget::configureOpenGl();
  QStandardPaths::setTestModeEnabled(true); // the user's settings stay as they are
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("BTViewBench"));
  QApplication::setApplicationName(QStringLiteral("btview-bench"));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  window().w.reset();
  return 0;
}
