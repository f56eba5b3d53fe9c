#include "FilterPlan.h"

#include <QCoreApplication>
#include <QLocale>
#include <QStringList>

namespace btview {

namespace {
QString tr(const char *text) {
  return QCoreApplication::translate("btview::FilterPlanner", text);
}

/// The GL backend's budgets (what plan() and planOnDemand() weigh).
btv::PlanBudget gpuPlanBudget(std::uint64_t gpuBytes, std::uint64_t cpuBytes) {
  btv::PlanBudget b;
  b.backend = btv::RenderBackend::Gl;
  b.gpuBytes = gpuBytes;
  b.memoryBytes = cpuBytes;
  return b;
}

FilterCost costOf(const btv::PlanOption &o) {
  FilterCost c;
  c.choice = o.spec;
  c.fp16 = o.precision == btv::Precision::Float16;
  c.weightBytes = o.weightBytes;
  c.cpuBytes = o.memoryBytes;
  c.fitsGpu = o.fitsGpu;
  c.fitsCpu = o.fitsMemory;
  return c;
}

QString sizeOf(const btv::IVec3 &dims) {
  return QCoreApplication::translate("btview::FilterPlanner", "%1 × %2 × %3")
      .arg(dims[0])
      .arg(dims[1])
      .arg(dims[2]);
}

QString valuesOf(const std::vector<float> &isovalues) {
  QStringList values;
  for (float v : isovalues)
    values << QLocale().toString(static_cast<double>(v));
  return values.join(QStringLiteral(", "));
}

/// "Face-centred on demand: 3579 MiB on the GPU, which holds 1024 MiB"
QString passedOver(const btv::PlanOption &o, const btv::PlanBudget &b) {
  QStringList why;
  if (!o.fitsGpu)
    why << QCoreApplication::translate("btview::FilterPlanner", "%1 on the GPU, which holds %2")
               .arg(FilterPlanner::mib(o.weightBytes), FilterPlanner::mib(b.gpuBytes));
  if (!o.fitsMemory)
    why << QCoreApplication::translate("btview::FilterPlanner",
                                       "%1 of memory, beyond its share of %2")
               .arg(FilterPlanner::mib(o.memoryBytes), FilterPlanner::mib(b.memoryShare()));
  if (!o.wholeSizeOk)
    why << QCoreApplication::translate(
               "btview::FilterPlanner",
               "%1 of weights, above the %2 the CPU ray caster converts whole")
               .arg(FilterPlanner::mib(o.weightBytes), FilterPlanner::mib(b.cpuWholeBytes));
  const QString how = o.onDemand
                          ? QCoreApplication::translate("btview::FilterPlanner", "%1 on demand")
                          : QCoreApplication::translate("btview::FilterPlanner", "%1 whole");
  return QCoreApplication::translate("btview::FilterPlanner", "%1: %2")
      .arg(how.arg(FilterChoice::partitionName(o.spec.partition)),
           why.join(QLatin1Char(' ') + QCoreApplication::translate("btview::FilterPlanner", "and") +
                    QLatin1Char(' ')));
}
} // namespace

QString FilterPlanner::mib(std::uint64_t bytes) {
  QLocale locale;
  locale.setNumberOptions(QLocale::OmitGroupSeparator);
  return QCoreApplication::translate("btview::FilterPlanner", "%1 MiB")
      .arg(locale.toString(static_cast<qulonglong>((bytes + (1u << 20) - 1) >> 20)));
}

FilterCost FilterPlanner::cost(const btv::IVec3 &dims, const FilterChoice &choice,
                               std::uint64_t gpuBytes, std::uint64_t cpuBytes) {
  return costOf(btv::Planner::whole(dims, choice.spec(), gpuPlanBudget(gpuBytes, cpuBytes)));
}

QString FilterPlanner::message(const btv::ConversionPlan &p) {
  const btv::PlanBudget &b = p.budget;
  QStringList passed;
  for (const btv::PlanOption &o : p.weighed)
    if (!o.fits())
      passed << passedOver(o, b);
  const QString size = sizeOf(p.dims);
  const QString drawer =
      b.backend == btv::RenderBackend::Cpu ? tr("the CPU ray caster") : tr("the GPU");
  if (!p.possible()) {
    if (!p.request.isovalues.empty() && p.request.mode != btv::PlanMode::Whole)
      return tr("The scan (%1 samples) is too large even on demand for the isosurfaces at %2, "
                "drawn by %3: %4. Crop the scan, or use fewer isosurfaces.")
          .arg(size, valuesOf(p.request.isovalues), drawer, passed.join(QStringLiteral("; ")));
    if (!p.request.adapt)
      return tr("The scan (%1 samples) is too large for the %2 partition, drawn by %3: %4. "
                "Choose a partition that fits; the view keeps what it shows.")
          .arg(size, FilterChoice::partitionName(p.request.asked.partition), drawer,
               passed.join(QStringLiteral("; ")));
    return tr("The scan (%1 samples) is too large to convert whole with any partition, drawn "
              "by %2: %3. Crop the scan, or open a subset of its slices.")
        .arg(size, drawer, passed.join(QStringLiteral("; ")));
  }
  const btv::PlanOption &c = p.chosen;
  if (!c.onDemand && !p.changed())
    return {};
  QString text;
  const FilterChoice chosen(c.spec);
  if (c.onDemand) {
    const double share = 100.0 * static_cast<double>(c.neededBricks) /
                         static_cast<double>(std::max<std::size_t>(c.totalBricks, 1));
    text = tr("Converting %1 on demand for %2: %3 % of its bricks, those the isosurfaces at %4 "
              "can meet (about %5 of weights, %6 of memory). Another isovalue converts its "
              "bricks when you set it.")
               .arg(chosen.caption(), drawer, QLocale().toString(share, 'f', 1),
                    valuesOf(p.request.isovalues), mib(c.weightBytes), mib(c.memoryBytes));
  } else {
    text = tr("The scan (%1 samples) is too large for the %2 partition, drawn by %3. Using %4 "
              "instead (%5 of weights).")
               .arg(size, FilterChoice::partitionName(p.request.asked.partition), drawer,
                    FilterChoice::partitionName(c.spec.partition), mib(c.weightBytes));
  }
  if (!passed.isEmpty())
    text += QLatin1Char(' ') + tr("Passed over: %1.").arg(passed.join(QStringLiteral("; ")));
  return text;
}

FilterPlan FilterPlanner::plan(const btv::IVec3 &dims, const FilterChoice &requested,
                               std::uint64_t gpuBytes, std::uint64_t cpuBytes) {
  const btv::PlanBudget budget = gpuPlanBudget(gpuBytes, cpuBytes);
  FilterPlan p;
  // Every partition's cost, for the panel's marks and the messages.
  for (btv::PartitionKind kind : {btv::PartitionKind::FaceCentered, btv::PartitionKind::FaceDivided,
                                  btv::PartitionKind::Freudenthal}) {
    FilterChoice c = requested;
    c.partition = kind;
    if (!c.usable())
      c.continuity = btv::Continuity::C0; // exact C1 exists only face-centred
    p.alternatives.push_back(cost(dims, c, gpuBytes, cpuBytes));
  }
  btv::PlanRequest q;
  q.asked = requested.spec();
  const btv::ConversionPlan adapted = btv::Planner::planWhole(dims, q, budget);
  q.adapt = false;
  const btv::ConversionPlan asked = btv::Planner::planWhole(dims, q, budget);
  p.possible = adapted.possible();
  p.chosen = adapted.possible() ? costOf(adapted.chosen) : costOf(adapted.weighed.front());
  p.changed = adapted.changed();
  p.message = message(adapted);
  p.refusal = asked.possible() ? QString() : message(asked);
  return p;
}

OnDemandChoice FilterPlanner::planOnDemand(const btv::ScalarVolume &scan,
                                           const FilterChoice &requested,
                                           const std::vector<float> &isovalues,
                                           std::uint64_t gpuBytes, bool adapt, int brickSize) {
  btv::PlanRequest q;
  q.asked = requested.spec();
  q.adapt = adapt;
  q.mode = btv::PlanMode::OnDemand;
  q.isovalues = isovalues;
  q.brickSize = brickSize;
  const btv::ConversionPlan p = btv::Planner::plan(scan, q, gpuPlanBudget(gpuBytes, 0));
  OnDemandChoice out;
  out.possible = p.possible();
  out.message = message(p);
  if (!p.possible())
    return out;
  out.choice = p.chosen.spec;
  out.plan = *p.bricks;
  out.changed = p.changed();
  return out;
}

} // namespace btview
