// MainWindow: the scan's region and GPU fit. Cropping from memory, near-background pruning,
// and the partitions the scan does not fit whole.
#include "MainWindow.h"

#include "ClipDialog.h"
#include "FilterPlan.h"
#include "RegionDialog.h"

#include "core/Convolve.h"
#include "io/LoadScan.h"

#include <QInputDialog>
#include <QLocale>
#include <QMenu>

namespace btview {

void MainWindow::cropScan(const std::optional<btv::Region> &region) {
  const std::shared_ptr<const btv::ScalarVolume> whole = wholeScan();
  if (!whole) {
    showError(tr("There is no scan to crop: a .btv file holds a converted volume, not its "
                 "samples. Open the scan itself."));
    return;
  }
  if (region == session().scan().source.load.crop)
    return;
  ScanSource source = session().scan().source;
  source.load.crop = region;
  if (region) {
    const Eigen::Vector3i d = btv::closedRegion(*region, whole->dims).dims();
    m_pendingName = tr("%1 (cropped to %2 × %3 × %4)")
                        .arg(session().uncroppedName())
                        .arg(d[0])
                        .arg(d[1])
                        .arg(d[2]);
    log(tr("Cropping %1 to the samples %2")
            .arg(session().uncroppedName(), QString::fromStdString(region->text())));
  } else {
    m_pendingName = session().uncroppedName();
    log(tr("Returning to the whole of %1").arg(m_pendingName));
  }
  // A crop keeps the surfaces the user set.
  m_model->setPendingSurfaces(view(session().active())->config().surfaces);
  openScan(source, whole);
}

void MainWindow::updatePartitionFit() {
  std::map<btv::PartitionKind, std::pair<QString, QString>> notes;
  if (session().scan().samples) {
    // The planner's budgets for the backend that draws (btv::Planner::whole).
    btv::PlanBudget budget;
    budget.backend = m_renderer->cpuBackend() ? btv::RenderBackend::Cpu : btv::RenderBackend::Gl;
    budget.gpuBytes = gpuPlanningBytes();
    budget.memoryBytes = btv::PlanBudget::freeMemory();
    for (btv::PartitionKind k : btv::kAllPartitions) {
      FilterChoice c = view(session().active())->config().askedChoice();
      c.partition = k;
      if (!c.usable())
        c.continuity = btv::Continuity::C0;
      const btv::PlanOption o =
          btv::Planner::whole(session().scan().samples->dims, c.spec(), budget);
      if (o.fits())
        continue;
      const QString then =
          tr("It is converted on demand: only the bricks its isosurfaces can meet.");
      QString why;
      if (!o.fitsGpu)
        why = tr("This scan's whole conversion needs %1 of weights; this GPU holds %2.")
                  .arg(FilterPlanner::mib(o.weightBytes), FilterPlanner::mib(budget.gpuBytes));
      else if (!o.fitsMemory)
        why = tr("This scan's whole conversion needs %1 of memory; %2 is free for it.")
                  .arg(FilterPlanner::mib(o.memoryBytes), FilterPlanner::mib(budget.memoryBytes));
      else
        why = tr("This scan's whole conversion has %1 of weights, more than the CPU ray caster "
                 "converts whole (%2).")
                  .arg(FilterPlanner::mib(o.weightBytes), FilterPlanner::mib(budget.cpuWholeBytes));
      notes[k] = {tr("on demand"), why + QLatin1Char(' ') + then};
    }
  }
  m_panel->setPartitionFit(notes);
}

void MainWindow::setPruning(const btv::UploadOptions &options) {
  if (options == session().upload())
    return;
  m_model->session().setUpload(options);
  for (ViewWidget *v : m_views)
    v->setUploadOptions(options);
  if (!options.prune)
    log(tr("Pruning off: every brick is uploaded"));
  else if (options.epsilon)
    log(tr("Pruning the bricks within %1 of the background")
            .arg(QLocale().toString(static_cast<double>(*options.epsilon))));
  else
    log(tr("Pruning with the automatic epsilon (1 % of the weight range)"));
}

void MainWindow::regionDialog() {
  const std::shared_ptr<const btv::ScalarVolume> whole = wholeScan();
  if (!whole) {
    cropScan(std::nullopt); // says why
    return;
  }
  RegionDialog d(whole->dims, whole->placement.spacing, session().scan().source.load.crop,
                 session().upload(), this);
  if (d.exec() != QDialog::Accepted)
    return;
  setPruning(d.pruning());
  cropScan(d.crop());
}

} // namespace btview

namespace btview {

void MainWindow::assumedOrientationDialog() {
  // The usual guesses first: as read (L, P, S), the slices stacked downwards (S flipped), and
  // the other flips; any three letters may be typed.
  const QStringList choices{QStringLiteral("LPS"), QStringLiteral("LPI"), QStringLiteral("LAS"),
                            QStringLiteral("LAI"), QStringLiteral("RPS"), QStringLiteral("RAS"),
                            QStringLiteral("LSP"), QStringLiteral("LIA"), QStringLiteral("PSL")};
  const QString now = QString::fromStdString(m_model->assumedOrientation());
  bool ok = false;
  const QString letters = QInputDialog::getItem(
      this, tr("Orientation of Scans Without One"),
      tr("Where the axes x, y and z of a scan whose file gives no orientation run, as patient "
         "directions (L/R, P/A, S/I; LPI: x to the left, y to the back, z downwards):"),
      choices, std::max(0, static_cast<int>(choices.indexOf(now.isEmpty() ? "LPS" : now))), true,
      &ok);
  if (ok)
    setAssumedOrientation(letters.trimmed().toUpper());
}

void MainWindow::setAssumedOrientation(const QString &letters) {
  if (auto m = btv::orientationMatrix(letters.toStdString()); !m) {
    showError(QString::fromStdString(m.error().message));
    return;
  }
  m_model->setAssumedOrientation(letters == QLatin1String("LPS") ? std::string()
                                                                 : letters.toStdString());
  log(tr("Scans whose files give no orientation are taken as %1").arg(letters));
  // The scan shown opens again with it, if its orientation is a guess (read from its file: the
  // samples in memory carry the previous guess).
  const SessionScan &scan = session().scan();
  if (!scan.samples || !scan.samples->placement.assumed)
    return;
  ScanSource source = scan.source;
  source.load.orientation = m_model->assumedOrientation();
  if (source.load.orientation == scan.source.load.orientation)
    return;
  m_model->setPendingSurfaces(view(session().active())->config().surfaces);
  m_pendingName = scan.name;
  openScan(source);
}

} // namespace btview

namespace btview {

void MainWindow::updateWindowMenu() {
  m_windowMenu->clear();
  const btv::Window now = m_model->window();
  const std::map<std::string, QString> names{
      {"series", tr("Series")}, {"abdomen", tr("Abdomen")},
      {"brain", tr("Brain")},   {"bone", tr("Bone")},
      {"lung", tr("Lung")},     {"histogram", tr("From the histogram")}};
  for (const btv::WindowPreset &p : m_model->windowPresets()) {
    const auto it = names.find(p.name);
    QAction *a = m_windowMenu->addAction(
        tr("%1 (%2/%3)")
            .arg(it != names.end() ? it->second : QString::fromStdString(p.name))
            .arg(QLocale().toString(p.window.width, 'g', 5))
            .arg(QLocale().toString(p.window.level, 'g', 5)));
    a->setCheckable(true);
    a->setChecked(p.window.width == now.width && p.window.level == now.level);
    const btv::Window w = p.window;
    a->setData(QPointF(w.width, w.level));
    connect(a, &QAction::triggered, this, [this, w] { m_model->editWindow(m_model->window(), w); });
  }
  m_windowMenu->setEnabled(!m_model->windowPresets().empty());
}

int MainWindow::currentSliceView() const {
  if (m_model->showsSliceView(m_lastSlice))
    return m_lastSlice;
  for (const LayoutView &v : viewLayout().views)
    if (v.kind != ViewKind::Volume)
      return v.index;
  return m_lastSlice;
}

void MainWindow::updateSliceChecks() {
  m_sliceReconAct->setEnabled(m_model->slicesShown());
  m_sliceReconAct->setChecked(m_model->slice(currentSliceView()).reconstruction);
}

void MainWindow::updateWindowChecks() {
  const btv::Window now = m_model->window();
  for (QAction *a : m_windowMenu->actions())
    a->setChecked(a->data().toPointF() == QPointF(now.width, now.level));
}

} // namespace btview

namespace btview {

void MainWindow::setClipping(const btv::Clipping &clipping) {
  // Every shown view, as one look at the scan: one undo step.
  m_model->editClipping(m_model->clipping(), clipping);
}

void MainWindow::clipDialog() {
  const auto &scan = session().scan().samples;
  if (!scan) {
    showError(tr("Open a scan first: the clipping is set within its box."));
    return;
  }
  const auto [lo, hi] = btv::patientBounds(scan->dims, scan->placement);
  auto *d = new ClipDialog(lo, hi, view(session().active())->config().clipping, this);
  d->setAttribute(Qt::WA_DeleteOnClose);
  d->setFacing([this] {
    const glm::dvec3 f = view(session().active())->camera().forward;
    return Eigen::Vector3d(-f.x, -f.y, -f.z); // towards the viewer: that side is cut away
  });
  connect(d, &ClipDialog::clippingEdited, this, &MainWindow::setClipping);
  connect(d, &ClipDialog::clippingDragged, m_model.get(),
          [this](const btv::Clipping &c) { m_model->setClipping(c, true); });
  connect(d, &ClipDialog::clippingDragEnded, m_model.get(), &WorkstationModel::editClipping);
  // An undo or a new scan shows in the dialog.
  connect(m_model.get(), &WorkstationModel::activeConfigChanged, d,
          [this, d] { d->setClipping(view(session().active())->config().clipping); });
  d->show();
}

} // namespace btview
