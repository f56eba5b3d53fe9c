// The window's QtTests (MainWindowTest): crops and pruning, on-demand conversion and its streams,
// budgets.
#include "MainWindowTestSupport.h"

namespace btview {

using namespace testing;

void MainWindowTest::cropAndPruningFromMemory() {
  // File > Crop and Pruning: a crop is made from the scan in memory (no file is read again), is
  // a new scan for the frames' identities, keeps the user's isovalues, and returns to the whole
  // scan; the pruning epsilon uploads again and changes what is on the GPU.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openScan(ScanSource{QStringLiteral("sphere:40"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() && !w.view(0)->rendering(), kTimeout);
  const std::shared_ptr<const btv::ScalarVolume> whole = w.scan();
  QCOMPARE(w.wholeScan(), whole);
  ViewConfig c = w.view(0)->config();
  for (std::size_t i = 0; i < c.surfaces.size(); ++i)
    c.surfaces[i].value = 20.0f + static_cast<float>(i); // distances from the centre
  w.applyConfig(0, c);
  const std::uint64_t firstId = w.scanId();

  // The dialog gives the region and the pruning it shows.
  {
    RegionDialog d(whole->dims, whole->placement.spacing, std::nullopt, w.pruning());
    QVERIFY(!d.crop()); // the whole scan
    d.setRange(0, 4, 33);
    d.setRange(2, 10, 30);
    QCOMPARE(d.crop().value(), (btv::Region{{4, 0, 10}, {33, 39, 30}}));
    d.setEpsilon(0.25f);
    QCOMPARE(d.pruning().epsilon.value(), 0.25f);
    QVERIFY(d.pruning().prune);
  }

  const btv::Region region{{4, 0, 10}, {33, 39, 30}};
  w.cropScan(region);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QCOMPARE(ended.last().first().toBool(), true);
  QCOMPARE(w.scan()->dims, Eigen::Vector3i(30, 40, 21));
  QCOMPARE(w.scan()->at(0, 0, 0), whole->at(4, 0, 10));
  QCOMPARE(w.scan()->at(29, 39, 20), whole->at(33, 39, 30));
  QCOMPARE(w.wholeScan(), whole); // kept for the next crop, not read again
  QVERIFY2(w.logText().count(QStringLiteral("Opening sphere:40")) == 1, qPrintable(w.logText()));
  QCOMPARE(w.crop().value(), region);
  QVERIFY(w.scanId() > firstId);
  QVERIFY2(w.scanName().contains(QStringLiteral("30 × 40 × 21")), qPrintable(w.scanName()));
  QCOMPARE(w.view(0)->config().surfaces.at(0).value, 20.0f); // the user's isovalue stays
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() &&
                               w.view(0)->shownIdentity().scanId == w.scanId() &&
                               !w.view(0)->rendering(),
                           kTimeout);
  QCOMPARE(w.view(0)->volume()->dims(), Eigen::Vector3i(29, 39, 20)); // cells of the crop

  // A crop outside the scan is refused with the scan's name; the crop on screen stays.
  QSignalSpy errors(&w, &MainWindow::errorShown);
  w.cropScan(btv::Region{{0, 0, 0}, {40, 39, 39}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 3, kTimeout);
  QCOMPARE(ended.last().first().toBool(), false);
  QCOMPARE(errors.count(), 1);
  QVERIFY2(errors.first().first().toString().contains(QStringLiteral("beyond")),
           qPrintable(errors.first().first().toString()));
  QCOMPARE(w.scan()->dims, Eigen::Vector3i(30, 40, 21));
  QVERIFY(w.view(0)->hasFrame());

  // Back to the whole scan: the very samples loaded first.
  w.cropScan(std::nullopt);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 4, kTimeout);
  QCOMPARE(w.scan(), whole);
  QVERIFY(!w.crop());
  QCOMPARE(w.scanName(), QStringLiteral("sphere:40"));
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() &&
                               w.view(0)->shownIdentity().scanId == w.scanId() &&
                               !w.view(0)->rendering(),
                           kTimeout);

  // Pruning: an epsilon of 15 voxels leaves the bricks near the centre off the GPU (the
  // automatic one, 1 % of the range, hardly any); no pruning uploads them all.
  RenderWorker *worker = w.renderWorker();
  const std::uint64_t uploads = worker->uploads(), automatic = worker->gpuBytes();
  btv::UploadOptions wide = w.pruning();
  wide.epsilon = 15.0f;
  w.setPruning(wide);
  QTRY_VERIFY_WITH_TIMEOUT(worker->uploads() == uploads + 1 && !w.view(0)->rendering(), kTimeout);
  const std::uint64_t pruned = worker->gpuBytes();
  QVERIFY2(pruned < automatic, qPrintable(QStringLiteral("%1 vs %2").arg(pruned).arg(automatic)));
  btv::UploadOptions off = w.pruning();
  off.prune = false;
  w.setPruning(off);
  QTRY_VERIFY_WITH_TIMEOUT(worker->uploads() == uploads + 2 && !w.view(0)->rendering(), kTimeout);
  QVERIFY(worker->gpuBytes() > pruned);
  QVERIFY(worker->gpuBytes() >= automatic);
  QVERIFY(w.view(0)->hasFrame());
}

void MainWindowTest::largeScanConvertsOnDemand() {
  // A scan whose whole conversion fits no partition within the GPU budget is converted on
  // demand: only the bricks its isosurfaces can meet, drawn exactly. A new isovalue shows the
  // preview while its bricks are converted, keeping the others, then its exact frame.
  const QString input = QStringLiteral("sphere:64");
  auto scan = btv::loadScan(input.toStdString());
  QVERIFY(scan);
  const std::vector<float> isovalues{12.0f}; // a sphere of radius 12 in 64³
  FilterChoice asked = kBSpline;
  asked.partition = btv::PartitionKind::Freudenthal;
  const OnDemandChoice od = FilterPlanner::planOnDemand(scan.value(), asked, isovalues, 0, false);
  QVERIFY(od.possible);
  const std::uint64_t budget = od.plan.gpuBytes * 3 / 2;
  // Nothing fits whole: the test's premise.
  QVERIFY2(!FilterPlanner::plan(scan->dims, asked, budget, 0).possible,
           qPrintable(QStringLiteral("%1 of %2 bricks, %3 bytes")
                          .arg(od.plan.neededCount)
                          .arg(od.plan.total)
                          .arg(od.plan.gpuBytes)));

  auto window = streamingWindow(budget);
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, input, asked, {Surface{12.0f}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QCOMPARE(ended.first().first().toBool(), true);
  ViewWidget *v = w.view(0);
  QVERIFY(v->volume() && v->volume()->coverage);
  QCOMPARE(v->content().choice, asked);
  const std::size_t first = v->volume()->coverage->converted;
  QVERIFY(first < v->volume()->coverage->present->size());
  QVERIFY2(w.logText().contains(QStringLiteral("on demand")), qPrintable(w.logText().right(800)));
  QVERIFY2(w.logText().contains(QStringLiteral("as its bricks are converted")),
           qPrintable(w.logText().right(800)));
  // The panel marks the partitions this scan does not fit whole.
  auto *partitions = w.controlPanel()->findChild<QComboBox *>(QStringLiteral("partitionCombo"));
  QVERIFY(partitions);
  for (int i = 0; i < partitions->count(); ++i)
    QVERIFY2(partitions->itemText(i).contains(QStringLiteral("on demand")),
             qPrintable(partitions->itemText(i)));
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
  QVERIFY(w.renderWorker()->gpuBytes() <= budget + (8u << 20)); // weights plus tables

  // A new isovalue: the preview first, then its bricks, then the exact frame.
  ViewConfig c = v->config();
  const float moved = c.surfaces.at(0).value + 1.5f; // within the budget's bricks of 4³
  c.surfaces[0].value = moved;
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QCOMPARE(ended.last().first().toBool(), true);
  QVERIFY(v->volume()->coverage->covers(moved));
  QVERIFY(v->volume()->coverage->covers(isovalues.front())); // kept
  QVERIFY(v->volume()->coverage->converted >= first);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().surfaces == v->config().surfaces,
                           kTimeout);
  QVERIFY(v->stats().proxies > 0); // the preview stood in meanwhile
}

void MainWindowTest::streamedSlabsComeNearestTheViewFirst() {
  // A new scan's streamed bricks convert from the slices nearest the view it opens in: from the
  // top down for a view from above (the sphere's slices run feet to head), from the bottom up
  // otherwise; the volume is the same either way.
  const QString input = QStringLiteral("sphere:96"); // three slabs of 32 storage slices
  const std::vector<float> isovalues{30.0f};
  const auto [scan, budget] = onDemandScan(input.toStdString(), isovalues.front());
  QVERIFY(budget > 0); // on demand
  const FilterChoice asked = kBSpline;
  std::vector<std::size_t> converted;
  for (const btv::StandardView view : {btv::StandardView::Superior, btv::StandardView::Anterior}) {
    auto window = streamingWindow(budget);
    QVERIFY(window);
    MainWindow &w = *window;
    std::shared_ptr<btv::BrickStream> stream;
    connect(&w.converter(), &Converter::previewReady, &w, [&](const ConversionResult &preview) {
      if (!preview.streams.empty())
        stream = preview.streams.front();
    });
    QSignalSpy ended(&w, &MainWindow::conversionEnded);
    CommandLine cl;
    cl.path = input;
    cl.filter = asked;
    cl.surfaces = {Surface{isovalues.front()}};
    cl.view = view;
    w.applyCommandLine(cl);
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
    QCOMPARE(ended.first().first().toBool(), true);
    QVERIFY(stream);
    const auto slices = stream->batchSlices();
    QVERIFY2(slices.size() >= 2, qPrintable(QString::number(slices.size())));
    // The slices converted when each batch was queued: growing down from the top, or up from
    // the bottom.
    const bool fromTheTop = view == btv::StandardView::Superior;
    if (fromTheTop)
      QVERIFY(slices.front().second >= scan.dims.z() - 1); // the last storage slice
    else
      QCOMPARE(slices.front().first, 0);
    for (std::size_t i = 1; i < slices.size(); ++i) {
      QCOMPARE(fromTheTop ? slices[i].second : slices[i].first,
               fromTheTop ? slices.front().second : slices.front().first);
      if (fromTheTop)
        QVERIFY(slices[i].first < slices[i - 1].first);
      else
        QVERIFY(slices[i].second > slices[i - 1].second);
    }
    ViewWidget *v = w.view(0);
    QVERIFY(v->volume() && v->volume()->coverage);
    converted.push_back(v->volume()->coverage->converted);
    QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
  }
  QCOMPARE(converted.front(), converted.back());
}

void MainWindowTest::streamedBricksDrawAsTheyArrive() {
  // The render thread draws an on-demand conversion's bricks as they arrive: a frame of the
  // placeholder shows the first slab's bricks exactly (partial), and when the conversion is done
  // the finished volume takes over the streamed upload, with the bricks no slab sent, and draws
  // the frame of a fresh upload without uploading again.
  auto window = freshWindow();
  QVERIFY(window);
  RenderWorker *worker = window->renderWorker();
  auto loaded = btv::loadScan("sphere:96"); // three slabs of 32 storage slices
  QVERIFY(loaded);
  auto scan = std::make_shared<const btv::ScalarVolume>(std::move(loaded).value());
  const std::vector<float> isos{30.0f};
  const btv::FilterSpec spec{btv::FilterKind::BSpline, btv::PartitionKind::Freudenthal,
                             btv::Continuity::C0};
  btv::Pipeline::Options po;
  auto plan = btv::Pipeline::planOnDemand(*scan, spec, isos, po, 0, 4);
  QVERIFY(plan);
  btv::BTVolume geometry(spec.partition, scan->dims - btv::IVec3::Ones(), btv::IVec3::Zero(),
                         spec.continuity, plan->precision);
  geometry.placement = scan->placement;
  btv::BTVolume::Coverage none;
  none.brickSize = plan->brickSize;
  none.present = std::make_shared<const std::vector<std::uint8_t>>(plan->needed->size(), 0);
  geometry.coverage = none;
  auto placeholder = std::make_shared<const btv::BTVolume>(std::move(geometry));
  auto stream = std::make_shared<btv::BrickStream>(plan->brickSize, plan->needed, isos, 1ull << 30);
  // Only the first slab goes through the stream; the rest follow from the finished volume.
  int slabs = 0;
  po.onSlab = [&](const btv::BTVolume &v, int z0, int z1) {
    if (slabs++ == 0)
      stream->onSlab(v, z0, z1);
  };
  auto converted = btv::Pipeline::convertOnDemand(*scan, spec, plan.value(), isos, po);
  QVERIFY(converted);
  auto finished = std::make_shared<const btv::BTVolume>(std::move(converted).value());
  QVERIFY(slabs >= 3);
  QCOMPARE(stream->batches(), std::size_t{1});
  QVERIFY(!stream->unsent().empty());

  const int client = worker->addClient();
  QSignalSpy advanced(worker, &RenderWorker::streamAdvanced);
  QSignalSpy frames(worker, &RenderWorker::frameReady);
  const std::uint64_t uploads = worker->uploads();
  worker->attachStream(placeholder, stream);
  QTRY_VERIFY_WITH_TIMEOUT(advanced.count() == 1, kTimeout);
  QCOMPARE(advanced.first().first().value<const btv::BTVolume *>(), placeholder.get());
  QCOMPARE(worker->uploads(), uploads + 1); // the stream's

  FrameRequest q;
  q.client = client;
  q.identity.scanId = 1;
  q.volume = placeholder;
  q.scan = scan;
  q.view.settings.choice = spec;
  q.view.settings.surfaces = {Surface{isos[0]}};
  q.view.camera = btv::Camera::standard(*placeholder, btv::StandardView::Left, 20.0, 10.0);
  q.width = q.height = 128;
  auto take = [&]() -> FrameResult {
    const FrameResult r = frames.takeFirst().first().value<FrameResult>();
    worker->discard(r.frame);
    return r;
  };
  // The first frame of the bricks arrived shows itself as it is drawn, as a slow exact frame
  // does (here after every chunk of the ray pass), each part marked as partial.
  worker->setRefineInterval(0.0, 64);
  q.serial = 1;
  worker->submit(q);
  QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 1 && !worker->busy(client), kTimeout);
  QVERIFY2(frames.count() >= 2, qPrintable(QString::number(frames.count())));
  double last = 0.0;
  while (frames.count() > 1) {
    const FrameResult part = take();
    QVERIFY2(part.ok && !part.proxy && part.exactFollows, qPrintable(part.error));
    QVERIFY(part.refined >= last && part.refined < 1.0);
    last = part.refined;
  }
  worker->setRefineInterval(1000.0);
  const FrameResult partial = take();
  QVERIFY2(partial.ok, qPrintable(partial.error));
  QVERIFY(!partial.proxy && !partial.awaitingBricks);
  QVERIFY(partial.exactFollows);
  QVERIFY2(partial.refined > 0.0 && partial.refined < 1.0 && partial.refined >= last,
           qPrintable(QString::number(partial.refined)));
  QCOMPARE(partial.survivors.size(), std::size_t{1});
  QVERIFY(partial.survivors[0] > 0);

  // Done: the finished volume takes the stream's upload over.
  worker->endStream(stream, finished);
  q.volume = finished;
  q.serial = 2;
  worker->submit(q);
  QTRY_VERIFY_WITH_TIMEOUT(frames.count() == 1 && !worker->busy(client), kTimeout);
  const FrameResult whole = take();
  QVERIFY2(whole.ok, qPrintable(whole.error));
  QVERIFY(!whole.proxy);
  QCOMPARE(whole.refined, 1.0);
  QVERIFY(whole.survivors[0] > partial.survivors[0]);
  QCOMPARE(worker->uploads(), uploads + 1); // not uploaded again
  auto streamed = worker->renderAndWait(q);
  QVERIFY(streamed);

  // The same volume uploaded afresh draws the same frame.
  FrameRequest fresh = q;
  fresh.client = worker->addClient();
  fresh.volume = std::make_shared<const btv::BTVolume>(*finished);
  auto uploaded = worker->renderAndWait(fresh);
  QVERIFY(uploaded);
  QCOMPARE(worker->uploads(), uploads + 2);
  QCOMPARE(differingFraction(streamed.value(), uploaded.value(), 0), 0.0);
  worker->removeClient(client);
  worker->removeClient(fresh.client);
}

void MainWindowTest::isovalueChangeStreamsItsBricks() {
  // Where bricks stream (a hardware GPU), an isovalue the volume does not cover streams its
  // bricks too: the view shows a placeholder, drawing the kept bricks and the new ones as they
  // arrive, and the finished volume takes the streamed upload over (no second upload) and draws
  // the frame of a fresh upload. An extension that fails gives the view back the volume it
  // showed.
  const QString input = QStringLiteral("sphere:96"); // three slabs of 32 storage slices
  const std::vector<float> isovalues{30.0f};
  const auto [scan, budget] = onDemandScan(input.toStdString(), isovalues.front());
  QVERIFY(budget > 0); // on demand
  const FilterChoice asked = kBSpline;

  auto window = streamingWindow(budget);
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, input, asked, {Surface{isovalues.front()}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QCOMPARE(ended.first().first().toBool(), true);
  ViewWidget *v = w.view(0);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
  const std::shared_ptr<const btv::BTVolume> first = v->volume();
  QVERIFY(first && first->coverage);

  // What the view shows once the stream's placeholders are handed out (the window's own
  // handler of previewReady runs first).
  std::shared_ptr<btv::BrickStream> stream;
  std::shared_ptr<const btv::BTVolume> placeholder, shownWhileStreaming;
  connect(&w.converter(), &Converter::previewReady, &w, [&](const ConversionResult &preview) {
    if (preview.streams.empty() || preview.volumes.empty())
      return;
    stream = preview.streams.front();
    placeholder = preview.volumes.front();
    shownWhileStreaming = v->volume();
  });
  RenderWorker *worker = w.renderWorker();
  const std::uint64_t uploads = worker->uploads();
  QCOMPARE(uploads, std::uint64_t{1}); // the new scan's stream, taken over as well
  ViewConfig c = v->config();
  const float moved = isovalues.front() + 1.5f;
  c.surfaces[0].value = moved;
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QCOMPARE(ended.last().first().toBool(), true);
  QVERIFY(stream && placeholder);
  QCOMPARE(shownWhileStreaming, placeholder);
  QCOMPARE(placeholder->coverage->converted, std::size_t{0});
  QVERIFY(stream->batches() >= 1);
  // Every brick of the new isovalue went through the slabs, the kept ones with the new.
  const std::shared_ptr<const btv::BTVolume> extended = v->volume();
  QVERIFY(extended && extended != first && extended->coverage);
  QVERIFY(extended->coverage->covers(moved) && extended->coverage->covers(isovalues.front()));
  std::size_t kept = 0;
  const std::vector<std::uint8_t> &planned = *stream->planned();
  for (std::size_t i = 0; i < planned.size(); ++i)
    kept += planned[i] != 0 && (*first->coverage->present)[i] != 0 ? 1 : 0;
  QVERIFY(kept > 0 && kept < stream->plannedCount());
  QCOMPARE(stream->sentBricks(), stream->plannedCount());
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().surfaces == v->config().surfaces,
                           kTimeout);
  QCOMPARE(worker->uploads(), uploads + 1); // the stream's, taken over by the finished volume

  // The finished volume's frame is that of a fresh upload.
  FrameRequest q;
  q.client = worker->addClient();
  q.identity.scanId = w.scanId();
  q.volume = extended;
  q.scan = w.scan();
  q.view = v->state();
  q.upload = v->uploadOptions();
  q.width = q.height = 96;
  auto streamed = worker->renderAndWait(q);
  QVERIFY(streamed);
  QCOMPARE(worker->uploads(), uploads + 1);
  FrameRequest fresh = q;
  fresh.client = worker->addClient();
  fresh.volume = std::make_shared<const btv::BTVolume>(*extended);
  auto uploaded = worker->renderAndWait(fresh);
  QVERIFY(uploaded);
  QCOMPARE(differingFraction(streamed.value(), uploaded.value(), 0), 0.0);
  worker->removeClient(q.client);
  worker->removeClient(fresh.client);

  // Refused after its placeholder was shown (a budget for converted bricks far below what the
  // isovalue needs): the view shows the extended volume again, and its exact surface when the
  // isovalue comes back.
  stream.reset();
  placeholder.reset();
  shownWhileStreaming.reset();
  w.setBrickBudget(4096);
  c.surfaces[0].value = moved + 1.5f;
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 3, kTimeout);
  QCOMPARE(ended.last().first().toBool(), false);
  QVERIFY(placeholder);
  QCOMPARE(shownWhileStreaming, placeholder);
  QTRY_VERIFY_WITH_TIMEOUT(errorBox(&w), kTimeout);
  QVERIFY2(errorBox(&w)->text().contains(QStringLiteral("memory budget")),
           qPrintable(errorBox(&w)->text()));
  errorBox(&w)->accept();
  QCOMPARE(v->volume(), extended);
  w.setBrickBudget(0);
  c.surfaces[0].value = moved;
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().surfaces == v->config().surfaces,
                           kTimeout);
  QCOMPARE(ended.count(), 3); // nothing more to convert
  QCOMPARE(v->volume(), extended);

  // Another filter streams the same way, converted for the view's isovalue (not the preset's).
  FilterChoice other = asked;
  other.filter = btv::FilterKind::Gauss05;
  QVERIFY(other.usable());
  const OnDemandChoice od1 = FilterPlanner::planOnDemand(scan, other, {moved}, 0, false);
  QVERIFY(od1.possible && od1.plan.gpuBytes <= budget);
  QVERIFY(!FilterPlanner::plan(scan.dims, other, budget, 0).possible);
  stream.reset();
  placeholder.reset();
  shownWhileStreaming.reset();
  const std::uint64_t uploadsBefore = worker->uploads();
  c = v->config();
  c.choice = other;
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 4, kTimeout);
  QCOMPARE(ended.last().first().toBool(), true);
  QVERIFY(stream && placeholder);
  QCOMPARE(shownWhileStreaming, placeholder);
  QCOMPARE(stream->sentBricks(), stream->plannedCount());
  const std::shared_ptr<const btv::BTVolume> refiltered = v->volume();
  QVERIFY(refiltered && refiltered->coverage && refiltered->coverage->covers(moved));
  QCOMPARE(refiltered->coverage->isovalues, std::vector<float>{moved});
  QCOMPARE(v->content().choice, other);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().choice == other,
                           kTimeout);
  QCOMPARE(ended.count(), 4);
  QCOMPARE(worker->uploads(), uploadsBefore + 1);

  // Another filter refused after its placeholder was shown: the view shows exactly what it
  // showed, under its own filter's name, and the panel goes back to that filter.
  FilterChoice third = asked;
  third.filter = btv::FilterKind::Gauss06;
  QVERIFY(!FilterPlanner::plan(scan.dims, third, budget, 0).possible);
  stream.reset();
  placeholder.reset();
  shownWhileStreaming.reset();
  w.setBrickBudget(4096);
  c = v->config();
  c.choice = third;
  w.applyConfig(0, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 5, kTimeout);
  QCOMPARE(ended.last().first().toBool(), false);
  QVERIFY(placeholder);
  QCOMPARE(shownWhileStreaming, placeholder);
  QTRY_VERIFY_WITH_TIMEOUT(errorBox(&w), kTimeout);
  errorBox(&w)->accept();
  QCOMPARE(v->volume(), refiltered);
  QCOMPARE(v->content().choice, other);
  QCOMPARE(v->config().choice, other);
  w.setBrickBudget(0);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);

  // A finished volume continues its placeholder's content: the image stays, frames still on
  // their way keep the view's identity, and a frame drawn again whole (a volume uploaded afresh
  // here, refining after every chunk) shows no partial image over it. Another volume drops the
  // image at once, and its partial frames show.
  worker->setRefineInterval(0.0, 64);
  const ViewWidget::FrameStats before = v->stats();
  ViewContent same = v->content();
  same.volume = std::make_shared<const btv::BTVolume>(*refiltered);
  v->setContent(same, v->config(), false, true);
  QVERIFY(v->hasFrame());
  QTRY_VERIFY_WITH_TIMEOUT(v->stats().frames > before.frames && !v->rendering(), kTimeout);
  QCOMPARE(v->stats().dropped, before.dropped);
  QCOMPARE(v->stats().partials, before.partials);
  QCOMPARE(v->shownRefined(), 1.0);
  ViewContent another = same;
  another.volume = std::make_shared<const btv::BTVolume>(*refiltered);
  v->setContent(another, v->config(), false);
  QVERIFY(!v->hasFrame());
  QTRY_VERIFY_WITH_TIMEOUT(
      v->hasFrame() && !v->showingProxy() && v->shownRefined() == 1.0 && !v->rendering(), kTimeout);
  QVERIFY(v->stats().partials > before.partials);
  worker->setRefineInterval(1000.0);
}

void MainWindowTest::onDemandEvictsWithinTheBrickBudget() {
  // Under a budget for converted bricks (the pages their weights take) smaller than two
  // isovalues' together, moving the isovalue away and back drops the least recently used bricks
  // and converts them again; the exact frame of the first isovalue is the same before and after.
  // The scan: 256 x 32 x 32, two bumps far apart along x, one rising from 0 to 100 and one from
  // 1000 to 1100, so that the isovalues 50 and 1050 each meet one bump (and the step between
  // the halves): rows of 27 KiB, on whose pages the two bumps' bricks lie apart. The GPU holds
  // either active set but not the whole volume.
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString input = dir.filePath(QStringLiteral("bumps.nrrd"));
  {
    const int nx = 256, ny = 32, nz = 32;
    std::vector<float> data(static_cast<std::size_t>(nx) * ny * nz);
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
          const bool left = x < nx / 2;
          const double cx = left ? 40.0 : 216.0;
          const double d2 = (x - cx) * (x - cx) + (y - 15.5) * (y - 15.5) + (z - 15.5) * (z - 15.5);
          data[(static_cast<std::size_t>(z) * ny + y) * nx + x] =
              static_cast<float>((left ? 0.0 : 1000.0) + 100.0 * std::exp(-d2 / 72.0));
        }
    QFile f(input);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("NRRD0004\ntype: float\ndimension: 3\nsizes: 256 32 32\nencoding: raw\n"
            "endian: little\n\n");
    f.write(reinterpret_cast<const char *>(data.data()),
            static_cast<qint64>(data.size() * sizeof(float)));
  }
  const float first = 50.0f, other = 1050.0f;
  const FilterChoice asked = kBSpline;
  auto loaded = btv::loadScan(input.toStdString());
  QVERIFY2(loaded, loaded ? "" : loaded.error().message.c_str());
  const btv::ScalarVolume &scan = loaded.value();
  const OnDemandChoice odA = FilterPlanner::planOnDemand(scan, asked, {first}, 0, false);
  const OnDemandChoice odB = FilterPlanner::planOnDemand(scan, asked, {other}, 0, false);
  QVERIFY(odA.possible && odB.possible);
  const std::uint64_t gpu = std::max(odA.plan.gpuBytes, odB.plan.gpuBytes) * 3 / 2;
  QVERIFY2(!FilterPlanner::plan(scan.dims, asked, gpu, 0).possible, "the scan fits whole");

  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  w.setGpuBudget(gpu);
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  openWith(w, input, asked, {Surface{first}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  ViewWidget *v = w.view(0);
  QVERIFY(v->volume() && v->volume()->coverage);
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
  const QImage before = v->readFrame();

  // The budget: one isovalue's bricks' pages and half of what the other adds.
  const btv::BTVolume::Coverage cov = *v->volume()->coverage; // a copy: the volume changes
  btv::Pipeline::Options po;
  auto a = btv::Pipeline::planOnDemand(scan, asked.spec(), {first}, po, 0, cov.brickSize);
  auto b = btv::Pipeline::planOnDemand(scan, asked.spec(), {other}, po, 0, cov.brickSize);
  QVERIFY(a && b);
  const btv::IVec3 brickDims = btv::brickGrid(scan.dims - btv::IVec3::Ones(), cov.brickSize);
  auto pagesOf = [&](const std::vector<std::uint8_t> &bricks) {
    return btv::touchedWeightBytes(bricks, brickDims, cov.brickSize, scan.dims,
                                   v->volume()->partition().pointTypeCount(),
                                   v->volume()->precision() == btv::Precision::Float16 ? 2 : 4);
  };
  std::vector<std::uint8_t> either = *a->needed;
  std::size_t both = 0;
  for (std::size_t i = 0; i < either.size(); ++i) {
    either[i] |= (*b->needed)[i];
    both += either[i] != 0 ? 1 : 0;
  }
  const std::uint64_t larger = std::max(pagesOf(*a->needed), pagesOf(*b->needed));
  const std::uint64_t budget = larger + (pagesOf(either) - larger) / 2;
  QVERIFY2(budget < pagesOf(either), qPrintable(QStringLiteral("%1 and %2 bytes, %3 together")
                                                    .arg(pagesOf(*a->needed))
                                                    .arg(pagesOf(*b->needed))
                                                    .arg(pagesOf(either))));
  w.setBrickBudget(budget);

  for (const float iso : {other, first}) {
    ViewConfig c = v->config();
    c.surfaces[0].value = iso;
    const int conversions = static_cast<int>(ended.count());
    w.applyConfig(0, c);
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == conversions + 1, kTimeout);
    QCOMPARE(ended.last().first().toBool(), true);
    const btv::BTVolume::Coverage &now = *v->volume()->coverage;
    QVERIFY(now.covers(iso));
    QVERIFY2(now.evicted > 0, qPrintable(w.logText().right(600)));
    QVERIFY(now.converted < both);
    QVERIFY(now.residentBytes <= budget);
  }
  QVERIFY(!v->volume()->coverage->covers(other)); // some of its bricks made room again
  QVERIFY2(w.logText().contains(QStringLiteral("least recently used")),
           qPrintable(w.logText().right(600)));
  QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                               v->shownConfig().surfaces == v->config().surfaces,
                           kTimeout);
  QCOMPARE(v->readFrame(), before);

  // Two views of the volume, one at each isovalue: the conversion keeps both views' bricks
  // (rather than one view's isovalue evicting the other's surface, and the two converting in
  // turn without end). Together their 4³ bricks fit neither the GPU (1.5 times the larger set)
  // nor the brick budget, so the volume is converted afresh in 2³ bricks, which fit both: they
  // follow the surfaces more closely and touch fewer pages.
  w.setViewLayout(QStringLiteral("1x2"));
  ViewWidget *second = w.view(1);
  QTRY_VERIFY_WITH_TIMEOUT(!w.converter().busy(), kTimeout);
  ViewConfig c = second->config();
  c.surfaces[0].value = other;
  const int before2 = static_cast<int>(ended.count());
  w.applyConfig(1, c);
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == before2 + 1, kTimeout);
  QVERIFY2(ended.last().first().toBool(), qPrintable(w.logText().right(900)));
  QTest::qWait(500);
  QCOMPARE(static_cast<int>(ended.count()), before2 + 1); // nothing more converts
  const btv::BTVolume::Coverage &together = *v->volume()->coverage;
  QVERIFY(together.covers(first) && together.covers(other)); // each view keeps its surface
  QVERIFY2(together.brickSize < cov.brickSize, qPrintable(w.logText().right(900)));
  QVERIFY(together.residentBytes <= budget);
  QVERIFY(pagesOf(either) > budget); // in 4³ bricks they would not have fitted the budget either
  QCOMPARE(second->volume(), v->volume());
}

void MainWindowTest::largeScanShowsItsPreviewWhileConverting() {
  // A new scan converted on demand becomes the window's scan as soon as it is read and planned:
  // its views show its preview (named as the new scan, on placeholder volumes with no brick)
  // while the bricks convert, then the exact frame. Cancelled meanwhile, the new scan stays as
  // its preview, and the log says so; an isovalue change then converts its bricks.
  const QString input = QStringLiteral("sphere:64");
  const FilterChoice asked = kBSpline;
  const auto [scan, gpu] = onDemandSphere();
  QVERIFY2(gpu > 0, "sphere:64 fits whole or not at all");

  for (const bool cancel : {false, true}) {
    auto window = freshWindow();
    QVERIFY(window);
    MainWindow &w = *window;
    w.setGpuBudget(gpu);
    ViewWidget *v = w.view(0);
    QSignalSpy ended(&w, &MainWindow::conversionEnded);
    int previews = 0;
    bool namedTheNewScan = false, placeholder = false;
    // Connected after the window's own slot: runs once the window has taken the preview.
    connect(&w.converter(), &Converter::previewReady, &w, [&](const ConversionResult &) {
      ++previews;
      namedTheNewScan = w.scanName() == input && v->content().scanId == w.scanId() &&
                        v->content().scanName == input && ended.isEmpty();
      placeholder = v->volume() && v->volume()->coverage && v->volume()->coverage->converted == 0;
      if (cancel)
        w.converter().cancel();
    });
    openWith(w, input, asked, {Surface{12.0f}});
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
    QCOMPARE(previews, 1);
    QVERIFY(namedTheNewScan);
    QVERIFY(placeholder);
    const QString log = w.logText();
    QVERIFY2(log.contains(QStringLiteral("Showing the preview of ") + input), qPrintable(log));
    if (!cancel) {
      QCOMPARE(ended.first().first().toBool(), true);
      QVERIFY(log.indexOf(QStringLiteral("Showing the preview")) <
              log.indexOf(QStringLiteral("Converted with")));
      QVERIFY(v->volume()->coverage->converted > 0);
      QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering(), kTimeout);
      QCOMPARE(v->shownIdentity().scanName, input);
      continue;
    }
    QCOMPARE(ended.first().first().toBool(), false);
    QVERIFY2(log.contains(QStringLiteral("shows its preview")), qPrintable(log.right(600)));
    QCOMPARE(w.scanName(), input); // the new scan stays, as its preview
    QCOMPARE(v->volume()->coverage->converted, std::size_t{0});
    QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && v->showingProxy() && !v->rendering(), kTimeout);
    QCOMPARE(v->shownIdentity().scanId, w.scanId());
    QVERIFY(v->showingUnconvertedPreview()); // not "the exact image follows"
    // An isovalue change converts its bricks: the exact frame.
    ViewConfig c = v->config();
    c.surfaces[0].value = 12.5f;
    w.applyConfig(0, c);
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
    QCOMPARE(ended.last().first().toBool(), true);
    QVERIFY(v->volume()->coverage->converted > 0);
    QTRY_VERIFY_WITH_TIMEOUT(v->hasFrame() && !v->showingProxy() && !v->rendering() &&
                                 v->shownConfig().surfaces == v->config().surfaces,
                             kTimeout);
  }
}

void MainWindowTest::tooSmallGpuBudgetKeepsThePreviousScan() {
  // A GPU budget that nothing fits, whole or on demand: the message says so with the numbers
  // before any convolution, and the scan on screen stays, drawn.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openScan(ScanSource{QStringLiteral("sphere:24"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() && !w.view(0)->rendering(), kTimeout);
  const auto before = w.view(0)->volume();
  const std::uint64_t id = w.scanId();
  w.setGpuBudget(64u << 10); // 64 KiB
  QSignalSpy errors(&w, &MainWindow::errorShown);
  w.openScan(ScanSource{QStringLiteral("sphere:48"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 2, kTimeout);
  QCOMPARE(ended.last().first().toBool(), false);
  QCOMPARE(errors.count(), 1);
  const QString message = errors.first().first().toString();
  QVERIFY2(message.contains(QStringLiteral("even on demand")) &&
               message.contains(QStringLiteral("MiB")) && message.contains(QStringLiteral("48")),
           qPrintable(message));
  QVERIFY2(!w.logText().contains(QStringLiteral("Converting with")), qPrintable(w.logText()));
  QCOMPARE(w.scanId(), id);
  QCOMPARE(w.view(0)->volume(), before);
  QVERIFY(w.view(0)->hasFrame());
  QMessageBox *box = errorBox(&w); // the same words in the dialog
  QVERIFY(box && box->text().contains(QStringLiteral("even on demand")));
  box->accept();
}

void MainWindowTest::projectionLivesInTheCamera() {
  // The projection is kept once, in the camera: the panel's box and the menu set it, linked
  // views follow, a camera reset keeps it, and the screenshot's metadata names it.
  auto window = freshWindow();
  QVERIFY(window);
  MainWindow &w = *window;
  w.setViewLayout(QStringLiteral("1x2"));
  w.setCamerasLinked(true);
  QSignalSpy ended(&w, &MainWindow::conversionEnded);
  w.openScan(ScanSource{QStringLiteral("sphere:24"), {}, {}});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kTimeout);
  auto *box = w.controlPanel()->findChild<QCheckBox *>(QStringLiteral("perspectiveCheck"));
  QVERIFY(box);
  QVERIFY(!w.view(0)->perspective());
  box->setChecked(true);
  QVERIFY(w.view(0)->perspective());
  QVERIFY(w.view(1)->perspective()); // linked
  QVERIFY(w.view(0)->camera().perspective);
  w.view(0)->resetCamera();
  QVERIFY(w.view(0)->perspective());
  QTRY_VERIFY_WITH_TIMEOUT(w.view(0)->hasFrame() && !w.view(0)->rendering() &&
                               w.view(0)->shownCamera().perspective,
                           kTimeout);
  std::map<QString, QString> meta;
  auto shot = w.renderScreenshot(QSize(64, 48), false, false, &meta);
  QVERIFY(shot);
  QVERIFY2(meta[QStringLiteral("Camera")].contains(QStringLiteral("projection=perspective")),
           qPrintable(meta[QStringLiteral("Camera")]));
  // Unlinked, the other view keeps its own.
  w.setCamerasLinked(false);
  w.setPerspective(false);
  QVERIFY(!w.view(0)->perspective());
  QVERIFY(w.view(1)->perspective());
  QVERIFY(!box->isChecked());
}

} // namespace btview
