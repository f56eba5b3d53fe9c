#include "FilterChoice.h"

#include "filters/FilterLibrary.h"

#include <QStringList>

namespace btview {

QString FilterChoice::id() const {
  return QString::fromStdString(spec().id());
}

bool FilterChoice::usable() const {
  return btv::FilterLibrary::get(filter, partition, continuity).ok();
}

std::optional<FilterChoice> FilterChoice::parse(const QString &text, const FilterChoice &defaults) {
  const QStringList parts = text.trimmed().split(QLatin1Char(':'));
  if (parts.isEmpty() || parts.size() > 3)
    return std::nullopt;
  FilterChoice c = defaults;
  auto f = btv::parseFilter(parts[0].toStdString());
  if (!f)
    return std::nullopt;
  c.filter = *f;
  if (parts.size() > 1) {
    auto p = btv::parsePartition(parts[1].toStdString());
    if (!p)
      return std::nullopt;
    c.partition = *p;
  }
  if (parts.size() > 2) {
    auto k = btv::parseContinuity(parts[2].toStdString());
    if (!k)
      return std::nullopt;
    c.continuity = *k;
  }
  return c;
}

std::optional<FilterChoice> FilterChoice::parse(const QString &text) {
  return parse(text, FilterChoice{});
}

QString FilterChoice::caption() const {
  QString p;
  switch (partition) {
  case btv::PartitionKind::Freudenthal:
    p = tr("Freudenthal");
    break;
  case btv::PartitionKind::FaceDivided:
    p = tr("face-divided");
    break;
  case btv::PartitionKind::FaceCentered:
    p = tr("face-centred");
    break;
  }
  return tr("%1, %2, %3").arg(filterName(filter), p, continuityName(continuity));
}

QString FilterChoice::filterName(btv::FilterKind f) {
  switch (f) {
  case btv::FilterKind::BSpline:
    return tr("Cubic B-spline");
  case btv::FilterKind::CatmullRom:
    return tr("Catmull-Rom");
  case btv::FilterKind::Gauss05:
    return tr("Gaussian σ 0.5");
  case btv::FilterKind::Gauss06:
    return tr("Gaussian σ 0.6");
  case btv::FilterKind::Gauss07:
    return tr("Gaussian σ 0.7");
  }
  return {};
}

QString FilterChoice::partitionName(btv::PartitionKind p) {
  switch (p) {
  case btv::PartitionKind::Freudenthal:
    return tr("Freudenthal (6 per voxel)");
  case btv::PartitionKind::FaceDivided:
    return tr("Face-divided (12 per voxel)");
  case btv::PartitionKind::FaceCentered:
    return tr("Face-centred (24 per voxel)");
  }
  return {};
}

QString FilterChoice::continuityName(btv::Continuity c) {
  switch (c) {
  case btv::Continuity::C0:
    return tr("C0");
  case btv::Continuity::C1:
    return tr("C1 (exact)");
  case btv::Continuity::C1Soft:
    return tr("C1 (soft)");
  }
  return {};
}

QString FilterChoice::filterTradeOff(btv::FilterKind f) {
  switch (f) {
  case btv::FilterKind::BSpline:
    return tr("Smooth surfaces with little noise, but fine detail is slightly blurred.");
  case btv::FilterKind::CatmullRom:
    return tr("Interpolates the samples: sharpest detail, with slight ringing at edges.");
  case btv::FilterKind::Gauss05:
    return tr("The sharpest Gaussian; the hardest to fit, so its fit error is the largest.");
  case btv::FilterKind::Gauss06:
    return tr("A balance between sharpness and smoothing.");
  case btv::FilterKind::Gauss07:
    return tr("The smoothest surfaces and the lowest fit error; small structures fade.");
  }
  return {};
}

QString FilterChoice::partitionTradeOff(btv::PartitionKind p) {
  switch (p) {
  case btv::PartitionKind::Freudenthal:
    return tr("Fewest tetrahedra: fastest and smallest, but the largest fit error.");
  case btv::PartitionKind::FaceDivided:
    return tr("Twice the tetrahedra of Freudenthal, with a clearly smaller fit error.");
  case btv::PartitionKind::FaceCentered:
    return tr("The most accurate fit, and the only one with exact C1; four times the memory.");
  }
  return {};
}

QString FilterChoice::continuityTradeOff(btv::Continuity c) {
  switch (c) {
  case btv::Continuity::C0:
    return tr("Continuous values; normals may crease slightly between tetrahedra.");
  case btv::Continuity::C1:
    return tr("Smooth normals everywhere, exactly; needs the face-centred partition.");
  case btv::Continuity::C1Soft:
    return tr("Nearly smooth normals on every partition, at a small cost in accuracy.");
  }
  return {};
}

} // namespace btview
