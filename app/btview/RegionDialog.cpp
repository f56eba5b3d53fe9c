#include "RegionDialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace btview {

RegionDialog::RegionDialog(const Eigen::Vector3i &dims, const Eigen::Vector3d &spacing,
                           const std::optional<btv::Region> &crop,
                           const btv::UploadOptions &pruning, QWidget *parent)
    : QDialog(parent), m_dims(dims), m_spacing(spacing), m_options(pruning) {
  setWindowTitle(tr("Crop and Pruning"));
  auto *layout = new QVBoxLayout(this);

  auto *cropBox = new QGroupBox(tr("Crop: the samples to keep"), this);
  auto *grid = new QGridLayout(cropBox);
  grid->addWidget(new QLabel(tr("From"), cropBox), 0, 1);
  grid->addWidget(new QLabel(tr("To"), cropBox), 0, 2);
  const btv::Region region = btv::closedRegion(crop.value_or(btv::Region::whole(dims)), dims);
  const std::array<QString, 3> axes{tr("x (columns)"), tr("y (rows)"), tr("z (slices)")};
  for (int a = 0; a < 3; ++a) {
    m_lo[a] = new QSpinBox(cropBox);
    m_hi[a] = new QSpinBox(cropBox);
    m_lo[a]->setRange(0, dims[a] - 2);
    m_hi[a]->setRange(1, dims[a] - 1);
    m_lo[a]->setValue(region.lo[a]);
    m_hi[a]->setValue(region.hi[a]);
    m_size[a] = new QLabel(cropBox);
    grid->addWidget(new QLabel(axes[a], cropBox), a + 1, 0);
    grid->addWidget(m_lo[a], a + 1, 1);
    grid->addWidget(m_hi[a], a + 1, 2);
    grid->addWidget(m_size[a], a + 1, 3);
    // At least two samples along each axis.
    connect(m_lo[a], &QSpinBox::valueChanged, this, [this, a](int v) {
      if (m_hi[a]->value() <= v)
        m_hi[a]->setValue(v + 1);
      updateSizes();
    });
    connect(m_hi[a], &QSpinBox::valueChanged, this, [this, a](int v) {
      if (m_lo[a]->value() >= v)
        m_lo[a]->setValue(v - 1);
      updateSizes();
    });
  }
  auto *whole = new QPushButton(tr("Whole Scan"), cropBox);
  connect(whole, &QPushButton::clicked, this, [this] {
    for (int a = 0; a < 3; ++a) {
      m_lo[a]->setValue(0);
      m_hi[a]->setValue(m_dims[a] - 1);
    }
  });
  grid->addWidget(whole, 4, 0, 1, 4, Qt::AlignLeft);
  layout->addWidget(cropBox);

  auto *pruneBox = new QGroupBox(tr("Near-background pruning"), this);
  auto *form = new QFormLayout(pruneBox);
  m_prune = new QCheckBox(tr("Leave out bricks whose weights all lie within epsilon of the "
                             "background"),
                          pruneBox);
  m_prune->setChecked(pruning.prune);
  m_autoEpsilon = new QCheckBox(tr("Automatic epsilon (1 % of the weight range)"), pruneBox);
  m_autoEpsilon->setChecked(!pruning.epsilon);
  m_epsilon = new QDoubleSpinBox(pruneBox);
  m_epsilon->setRange(0.0, 1e6);
  m_epsilon->setDecimals(3);
  m_epsilon->setValue(pruning.epsilon.value_or(20.0));
  m_epsilon->setEnabled(pruning.epsilon.has_value() && pruning.prune);
  m_autoEpsilon->setEnabled(pruning.prune);
  connect(m_prune, &QCheckBox::toggled, this, [this](bool on) {
    m_autoEpsilon->setEnabled(on);
    m_epsilon->setEnabled(on && !m_autoEpsilon->isChecked());
  });
  connect(m_autoEpsilon, &QCheckBox::toggled, this,
          [this](bool automatic) { m_epsilon->setEnabled(m_prune->isChecked() && !automatic); });
  form->addRow(m_prune);
  form->addRow(m_autoEpsilon);
  form->addRow(tr("Epsilon (scan units)"), m_epsilon);
  auto *note = new QLabel(tr("A larger epsilon, or a crop, leaves more of the volume off the GPU. "
                             "Isosurfaces within the pruned band are drawn from an unpruned "
                             "upload."),
                          pruneBox);
  note->setWordWrap(true);
  form->addRow(note);
  layout->addWidget(pruneBox);

  auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  updateSizes();
}

void RegionDialog::updateSizes() {
  const QLocale locale;
  for (int a = 0; a < 3; ++a) {
    const int n = m_hi[a]->value() - m_lo[a]->value() + 1;
    m_size[a]->setText(
        tr("%1 samples, %2 mm").arg(n).arg(locale.toString(m_spacing[a] * (n - 1), 'f', 1)));
  }
}

std::optional<btv::Region> RegionDialog::crop() const {
  btv::Region r;
  for (int a = 0; a < 3; ++a) {
    r.lo[a] = m_lo[a]->value();
    r.hi[a] = m_hi[a]->value();
  }
  if (r.isWhole(m_dims))
    return std::nullopt;
  return r;
}

btv::UploadOptions RegionDialog::pruning() const {
  btv::UploadOptions o = m_options;
  o.prune = m_prune->isChecked();
  o.epsilon.reset();
  if (!m_autoEpsilon->isChecked())
    o.epsilon = static_cast<float>(m_epsilon->value());
  return o;
}

void RegionDialog::setRange(int axis, int lo, int hi) {
  m_hi[axis]->setValue(hi);
  m_lo[axis]->setValue(lo);
  m_hi[axis]->setValue(hi);
}

void RegionDialog::setEpsilon(std::optional<float> epsilon) {
  m_prune->setChecked(true);
  m_autoEpsilon->setChecked(!epsilon);
  if (epsilon)
    m_epsilon->setValue(*epsilon);
}

} // namespace btview
