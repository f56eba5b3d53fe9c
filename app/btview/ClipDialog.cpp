#include "ClipDialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace btview {

ClipDialog::ClipDialog(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi,
                       const btv::Clipping &clipping, QWidget *parent)
    : QDialog(parent), m_lo(lo), m_hi(hi) {
  setObjectName(QStringLiteral("clipDialog"));
  setWindowTitle(tr("Clipping"));
  auto *layout = new QVBoxLayout(this);

  auto *boxGroup = new QGroupBox(tr("Crop box (patient LPS, mm)"), this);
  auto *form = new QFormLayout(boxGroup);
  m_boxOn = new QCheckBox(tr("Keep only the box"), boxGroup);
  m_boxOn->setObjectName(QStringLiteral("boxOn"));
  form->addRow(m_boxOn);
  const QString axes[] = {tr("x (R → L):"), tr("y (A → P):"), tr("z (I → S):")};
  for (int a = 0; a < 3; ++a) {
    auto *row = new QHBoxLayout;
    for (int e = 0; e < 2; ++e) {
      auto *s = new QDoubleSpinBox(boxGroup);
      s->setObjectName(QStringLiteral("box%1").arg(2 * a + e));
      s->setDecimals(1);
      s->setRange(lo[a] - 1.0, hi[a] + 1.0);
      s->setSingleStep(1.0);
      s->setValue(e == 0 ? lo[a] : hi[a]);
      s->setSuffix(QStringLiteral(" mm"));
      connect(s, &QDoubleSpinBox::valueChanged, this, &ClipDialog::emitEdited);
      row->addWidget(s);
      m_box[static_cast<std::size_t>(2 * a + e)] = s;
    }
    form->addRow(axes[a], row);
  }
  connect(m_boxOn, &QCheckBox::toggled, this, &ClipDialog::emitEdited);
  layout->addWidget(boxGroup);

  auto *planeGroup = new QGroupBox(tr("Clip plane"), this);
  auto *pv = new QVBoxLayout(planeGroup);
  m_planeOn = new QCheckBox(tr("Cut away the side towards the viewer"), planeGroup);
  m_planeOn->setObjectName(QStringLiteral("planeOn"));
  auto *facing = new QPushButton(tr("&Facing the View"), planeGroup);
  facing->setObjectName(QStringLiteral("facingView"));
  m_offset = new QSlider(Qt::Horizontal, planeGroup);
  m_offset->setObjectName(QStringLiteral("planeOffset"));
  m_offset->setRange(0, 1000);
  m_offset->setValue(500);
  pv->addWidget(m_planeOn);
  pv->addWidget(facing);
  pv->addWidget(new QLabel(tr("Along its normal:"), planeGroup));
  pv->addWidget(m_offset);
  connect(m_planeOn, &QCheckBox::toggled, this, &ClipDialog::emitEdited);
  connect(m_offset, &QSlider::valueChanged, this, &ClipDialog::emitEdited);
  // A drag of the slider moves the plane at the drag's reduced resolution, one undo step.
  connect(m_offset, &QSlider::sliderPressed, this, [this] { m_atPress = this->clipping(); });
  connect(m_offset, &QSlider::sliderReleased, this, [this] {
    if (!m_updating)
      emit clippingDragEnded(m_atPress, this->clipping());
  });
  connect(facing, &QPushButton::clicked, this, [this] {
    if (m_facing)
      m_normal = m_facing().normalized();
    updatePlaneRange();
    m_updating = true;
    m_planeOn->setChecked(true);
    m_offset->setValue(500);
    m_updating = false;
    emitEdited();
  });
  layout->addWidget(planeGroup);
  m_capsOn = new QCheckBox(tr("Fill the cuts with the scan's values (the slices' window)"), this);
  m_capsOn->setObjectName(QStringLiteral("capsOn"));
  connect(m_capsOn, &QCheckBox::toggled, this, &ClipDialog::emitEdited);
  layout->addWidget(m_capsOn);
  auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
  layout->addWidget(buttons);
  setClipping(clipping);
}

void ClipDialog::updatePlaneRange() {
  // The plane's offsets that cross the box: its corners' extent along the normal.
  m_planeLo = 1e300, m_planeHi = -1e300;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p((c & 1) ? m_hi[0] : m_lo[0], (c & 2) ? m_hi[1] : m_lo[1],
                            (c & 4) ? m_hi[2] : m_lo[2]);
    m_planeLo = std::min(m_planeLo, m_normal.dot(p));
    m_planeHi = std::max(m_planeHi, m_normal.dot(p));
  }
}

void ClipDialog::setClipping(const btv::Clipping &c) {
  m_updating = true;
  m_boxOn->setChecked(c.box.has_value());
  if (c.box)
    for (int a = 0; a < 3; ++a) {
      m_box[static_cast<std::size_t>(2 * a)]->setValue(c.box->first[a]);
      m_box[static_cast<std::size_t>(2 * a + 1)]->setValue(c.box->second[a]);
    }
  m_planeOn->setChecked(c.plane.has_value());
  m_capsOn->setChecked(c.caps);
  if (c.plane)
    m_normal = c.plane->normal;
  updatePlaneRange();
  if (c.plane && m_planeHi > m_planeLo)
    m_offset->setValue(static_cast<int>(
        std::lround((c.plane->offset - m_planeLo) / (m_planeHi - m_planeLo) * 1000.0)));
  m_updating = false;
}

btv::Clipping ClipDialog::clipping() const {
  btv::Clipping c;
  if (m_boxOn->isChecked()) {
    Eigen::Vector3d lo, hi;
    for (int a = 0; a < 3; ++a) {
      const double x0 = m_box[static_cast<std::size_t>(2 * a)]->value();
      const double x1 = m_box[static_cast<std::size_t>(2 * a + 1)]->value();
      lo[a] = std::min(x0, x1);
      hi[a] = std::max(x0, x1);
    }
    c.box = {lo, hi};
  }
  if (m_planeOn->isChecked())
    c.plane =
        btv::ClipPlane{m_normal, m_planeLo + (m_planeHi - m_planeLo) * m_offset->value() / 1000.0};
  c.caps = m_capsOn->isChecked(); // under the slices' window (WorkstationModel::setConfig)
  return c;
}

void ClipDialog::emitEdited() {
  if (m_updating)
    return;
  if (m_offset->isSliderDown())
    emit clippingDragged(clipping());
  else
    emit clippingEdited(clipping());
}

} // namespace btview
