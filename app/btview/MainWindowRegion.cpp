// MainWindow: the scan's region and GPU fit. Cropping from memory, near-background pruning,
// and the partitions the scan does not fit whole.
#include "MainWindow.h"

#include "FilterPlan.h"
#include "RegionDialog.h"

#include "core/Convolve.h"

#include <QLocale>

namespace btview {

void MainWindow::cropScan(const std::optional<btv::Region> &region) {
  const std::shared_ptr<const btv::ScalarVolume> whole = wholeScan();
  if (!whole) {
    showError(tr("There is no scan to crop: a .btv file holds a converted volume, not its "
                 "samples. Open the scan itself."));
    return;
  }
  if (region == m_session.scan().source.load.crop)
    return;
  ScanSource source = m_session.scan().source;
  source.load.crop = region;
  if (region) {
    const Eigen::Vector3i d = btv::closedRegion(*region, whole->dims).dims();
    m_pendingName = tr("%1 (cropped to %2 × %3 × %4)")
                        .arg(m_session.uncroppedName())
                        .arg(d[0])
                        .arg(d[1])
                        .arg(d[2]);
    log(tr("Cropping %1 to the samples %2")
            .arg(m_session.uncroppedName(), QString::fromStdString(region->text())));
  } else {
    m_pendingName = m_session.uncroppedName();
    log(tr("Returning to the whole of %1").arg(m_pendingName));
  }
  // A crop keeps the surfaces the user set.
  m_pendingSurfaces = view(m_session.active())->config().surfaces;
  openScan(source, whole);
}

void MainWindow::updatePartitionFit() {
  std::map<btv::PartitionKind, std::pair<QString, QString>> notes;
  if (m_session.scan().samples) {
    const std::uint64_t gpu = gpuPlanningBytes(), cpu = btv::availableMemoryBytes();
    for (btv::PartitionKind k : btv::kAllPartitions) {
      FilterChoice c = view(m_session.active())->config().askedChoice();
      c.partition = k;
      if (!c.usable())
        c.continuity = btv::Continuity::C0;
      const FilterCost cost = FilterPlanner::cost(m_session.scan().samples->dims, c, gpu, cpu);
      if (cost.fits())
        continue;
      notes[k] = {tr("on demand"),
                  tr("This scan's whole conversion needs %1 of weights; this GPU holds %2. It is "
                     "converted on demand: only the bricks its isosurfaces can meet.")
                      .arg(FilterPlanner::mib(cost.weightBytes), FilterPlanner::mib(gpu))};
    }
  }
  m_panel->setPartitionFit(notes);
}

void MainWindow::setPruning(const btv::UploadOptions &options) {
  if (options == m_session.upload())
    return;
  m_session.setUpload(options);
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
  RegionDialog d(whole->dims, whole->placement.spacing, m_session.scan().source.load.crop,
                 m_session.upload(), this);
  if (d.exec() != QDialog::Accepted)
    return;
  setPruning(d.pruning());
  cropScan(d.crop());
}

} // namespace btview
