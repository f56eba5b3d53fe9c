#include "FilterPlan.h"

#include "core/Convolve.h"
#include "filters/FilterLibrary.h"

#include <QCoreApplication>
#include <QLocale>
#include <QStringList>

namespace btview {

namespace {
QString tr(const char *text) {
  return QCoreApplication::translate("btview::FilterPlanner", text);
}

/// Finest first: the order in which partitions are tried.
constexpr btv::PartitionKind kPartitions[] = {btv::PartitionKind::FaceCentered,
                                              btv::PartitionKind::FaceDivided,
                                              btv::PartitionKind::Freudenthal};
} // namespace

QString FilterPlanner::mib(std::uint64_t bytes) {
  QLocale locale;
  locale.setNumberOptions(QLocale::OmitGroupSeparator);
  return QCoreApplication::translate("btview::FilterPlanner", "%1 MiB")
      .arg(locale.toString(static_cast<qulonglong>((bytes + (1u << 20) - 1) >> 20)));
}

FilterCost FilterPlanner::cost(const btv::IVec3 &dims, const FilterChoice &choice,
                               std::uint64_t gpuBytes, std::uint64_t cpuBytes) {
  FilterCost c;
  c.choice = choice;
  auto filter = btv::FilterLibrary::get(choice.filter, choice.partition, choice.continuity);
  if (!filter) {
    c.fitsGpu = c.fitsCpu = false;
    return c;
  }
  // The pipeline's own size and precision policy.
  const std::uint64_t bytes32 =
      btv::Pipeline::weightBytes(dims, *filter.value(), btv::Precision::Float32);
  c.fp16 =
      btv::Pipeline::precisionFor(bytes32, btv::PrecisionPolicy::Auto) == btv::Precision::Float16;
  c.weightBytes = c.fp16 ? bytes32 / 2 : bytes32;
  c.cpuBytes = btv::estimateConvolutionBytes(
      dims, *filter.value(), c.fp16 ? btv::Precision::Float16 : btv::Precision::Float32);
  // Whole bricks per buffer leave a little of each buffer unused.
  c.fitsGpu = gpuBytes == 0 || c.weightBytes + c.weightBytes / 50 <= gpuBytes;
  c.fitsCpu = cpuBytes == 0 || c.cpuBytes <= cpuBytes;
  return c;
}

FilterPlan FilterPlanner::plan(const btv::IVec3 &dims, const FilterChoice &requested,
                               std::uint64_t gpuBytes, std::uint64_t cpuBytes) {
  FilterPlan p;
  for (btv::PartitionKind kind : kPartitions) {
    FilterChoice c = requested;
    c.partition = kind;
    if (!c.usable())
      c.continuity = btv::Continuity::C0; // exact C1 exists only face-centred
    p.alternatives.push_back(cost(dims, c, gpuBytes, cpuBytes));
  }
  auto describe = [](const FilterCost &c) {
    return tr("%1: %2 (%3)")
        .arg(FilterChoice::partitionName(c.choice.partition), mib(c.weightBytes),
             c.fp16 ? QStringLiteral("fp16") : QStringLiteral("fp32"));
  };
  QStringList all;
  for (const FilterCost &c : p.alternatives)
    all << describe(c) + (c.fits() ? QString() : tr(", does not fit"));
  const QString limits =
      tr("this GPU holds %1 of weights, and %2 of memory is free for the conversion")
          .arg(gpuBytes ? mib(gpuBytes) : tr("an unknown amount"),
               cpuBytes ? mib(cpuBytes) : tr("an unknown amount"));
  const FilterCost asked = cost(dims, requested, gpuBytes, cpuBytes);
  if (asked.fits()) {
    p.chosen = asked;
    return p;
  }
  const QString size = tr("%1 × %2 × %3").arg(dims[0]).arg(dims[1]).arg(dims[2]);
  for (const FilterCost &c : p.alternatives)
    if (c.fits()) {
      p.chosen = c;
      p.changed = true;
      p.message =
          tr("The scan (%1 samples) is too large for the %2 partition: %3. Using %4 "
             "instead. The partitions: %5.")
              .arg(size, FilterChoice::partitionName(requested.partition), limits,
                   FilterChoice::partitionName(c.choice.partition), all.join(QStringLiteral("; ")));
      p.refusal = tr("The scan (%1 samples) is too large for the %2 partition: %3. The "
                     "partitions: %4. Choose one that fits; the view keeps what it shows.")
                      .arg(size, FilterChoice::partitionName(requested.partition), limits,
                           all.join(QStringLiteral("; ")));
      return p;
    }
  p.possible = false;
  p.chosen = asked;
  p.message = tr("The scan (%1 samples) is too large to convert whole with any partition: %2. "
                 "The partitions: %3. Crop the scan, or open a subset of its slices.")
                  .arg(size, limits, all.join(QStringLiteral("; ")));
  p.refusal = p.message;
  return p;
}

OnDemandChoice FilterPlanner::planOnDemand(const btv::ScalarVolume &scan,
                                           const FilterChoice &requested,
                                           const std::vector<float> &isovalues,
                                           std::uint64_t gpuBytes, bool adapt, int brickSize) {
  OnDemandChoice out;
  const QString size = tr("%1 × %2 × %3").arg(scan.dims[0]).arg(scan.dims[1]).arg(scan.dims[2]);
  QStringList values, tried;
  for (float v : isovalues)
    values << QLocale().toString(static_cast<double>(v));
  bool past = false; // the requested partition, then (with adapt) the coarser ones
  for (btv::PartitionKind kind : kPartitions) {
    past = past || kind == requested.partition;
    if (!past || (!adapt && kind != requested.partition))
      continue;
    FilterChoice c = requested;
    c.partition = kind;
    if (!c.usable())
      c.continuity = btv::Continuity::C0;
    auto plan = btv::Pipeline::planOnDemand(scan, c.spec(), isovalues, {}, gpuBytes, brickSize);
    if (!plan)
      continue;
    tried << tr("%1: %2 on demand").arg(FilterChoice::partitionName(kind), mib(plan->gpuBytes));
    if (!plan->fitsGpu)
      continue;
    out.choice = c;
    out.plan = std::move(plan).value();
    out.possible = true;
    out.changed = c != requested;
    const double share = 100.0 * static_cast<double>(out.plan.neededCount) /
                         static_cast<double>(std::max<std::size_t>(out.plan.total, 1));
    out.message =
        tr("The scan (%1 samples) is too large to convert whole. Converting %2 on demand: %3 % "
           "of its bricks, those the isosurfaces at %4 can meet (about %5 on the GPU). Another "
           "isovalue converts its bricks when you set it.")
            .arg(size, c.caption(), QLocale().toString(share, 'f', 1),
                 values.join(QStringLiteral(", ")), mib(out.plan.gpuBytes));
    if (out.changed)
      out.message += QLatin1Char(' ') + tr("The finer partitions do not fit even on demand: %1.")
                                            .arg(tried.join(QStringLiteral("; ")));
    return out;
  }
  out.message =
      tr("The scan (%1 samples) is too large even on demand for the isosurfaces at %2: %3 (this "
         "GPU holds %4). Crop the scan, or use fewer isosurfaces.")
          .arg(size, values.join(QStringLiteral(", ")), tried.join(QStringLiteral("; ")),
               mib(gpuBytes));
  return out;
}

} // namespace btview
