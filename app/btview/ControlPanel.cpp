#include "ControlPanel.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QStandardItemModel>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace btview {

ControlPanel::ControlPanel(QWidget *parent) : QWidget(parent) {
  auto *layout = new QVBoxLayout(this);

  m_filterBox = new QGroupBox(this);
  auto *form = new QFormLayout(m_filterBox);
  m_filter = new QComboBox(m_filterBox);
  m_filter->setObjectName(QStringLiteral("filterCombo"));
  m_partition = new QComboBox(m_filterBox);
  m_partition->setObjectName(QStringLiteral("partitionCombo"));
  m_continuity = new QComboBox(m_filterBox);
  m_continuity->setObjectName(QStringLiteral("continuityCombo"));
  m_filterLabel = new QLabel(m_filterBox);
  m_partitionLabel = new QLabel(m_filterBox);
  m_continuityLabel = new QLabel(m_filterBox);
  form->addRow(m_filterLabel, m_filter);
  form->addRow(m_partitionLabel, m_partition);
  form->addRow(m_continuityLabel, m_continuity);
  m_tradeOff = new QLabel(m_filterBox);
  m_tradeOff->setWordWrap(true);
  // Wraps to the panel's width instead of widening it.
  m_tradeOff->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  m_tradeOff->setObjectName(QStringLiteral("tradeOffLabel"));
  form->addRow(m_tradeOff);
  layout->addWidget(m_filterBox);
  fillCombos();
  for (QComboBox *c : {m_filter, m_partition, m_continuity})
    connect(c, &QComboBox::currentIndexChanged, this, [this] {
      if (m_updating)
        return;
      updateAvailability();
      updateTradeOffs();
      emitEdited();
    });

  m_surfaceBox = new QGroupBox(this);
  auto *sl = new QVBoxLayout(m_surfaceBox);
  m_histogram = new HistogramWidget(m_surfaceBox);
  m_histogram->setObjectName(QStringLiteral("histogram"));
  sl->addWidget(m_histogram);
  auto *presetRow = new QHBoxLayout;
  for (std::size_t i = 0; i < m_presets.size(); ++i) {
    m_presets[i] = new QPushButton(m_surfaceBox);
    const auto preset = SurfacePresets::kAll[i];
    connect(m_presets[i], &QPushButton::clicked, this, [this, preset] { applyPreset(preset); });
    presetRow->addWidget(m_presets[i]);
  }
  sl->addLayout(presetRow);
  auto *grid = new QGridLayout;
  m_surfaceHeader = new QLabel(m_surfaceBox);
  grid->addWidget(m_surfaceHeader, 0, 0, 1, 4);
  for (int i = 0; i < 4; ++i) {
    Row &r = m_rows[static_cast<std::size_t>(i)];
    r.visible = new QCheckBox(QString::number(i + 1), m_surfaceBox);
    r.value = new QDoubleSpinBox(m_surfaceBox);
    r.value->setDecimals(1);
    r.value->setRange(-1e6, 1e6);
    r.value->setKeyboardTracking(false);
    r.color = new QToolButton(m_surfaceBox);
    r.color->setObjectName(QStringLiteral("colorButton%1").arg(i + 1));
    r.opacity = new QDoubleSpinBox(m_surfaceBox);
    r.opacity->setRange(0.0, 1.0);
    r.opacity->setSingleStep(0.05);
    r.opacity->setDecimals(2);
    r.opacity->setKeyboardTracking(false);
    r.currentColor = SurfacePresets::extraColor(i);
    grid->addWidget(r.visible, i + 1, 0);
    grid->addWidget(r.value, i + 1, 1);
    grid->addWidget(r.color, i + 1, 2);
    grid->addWidget(r.opacity, i + 1, 3);
    connect(r.visible, &QCheckBox::toggled, this, &ControlPanel::emitEdited);
    connect(r.value, &QDoubleSpinBox::valueChanged, this, &ControlPanel::emitEdited);
    connect(r.opacity, &QDoubleSpinBox::valueChanged, this, &ControlPanel::emitEdited);
    connect(r.color, &QToolButton::clicked, this, [this, i] { pickColor(i); });
  }
  sl->addLayout(grid);
  layout->addWidget(m_surfaceBox);
  connect(m_histogram, &HistogramWidget::isoDragged, this,
          [this](int i, float v) { m_rows[static_cast<std::size_t>(i)].value->setValue(v); });

  m_viewBox = new QGroupBox(this);
  auto *vf = new QFormLayout(m_viewBox);
  m_shading = new QComboBox(m_viewBox);
  m_shading->setObjectName(QStringLiteral("shadingCombo"));
  m_shading->addItems({QString(), QString()});
  m_shadingLabel = new QLabel(m_viewBox);
  vf->addRow(m_shadingLabel, m_shading);
  m_perspective = new QCheckBox(m_viewBox);
  m_perspective->setObjectName(QStringLiteral("perspectiveCheck"));
  vf->addRow(m_perspective);
  m_marchingCubes = new QCheckBox(m_viewBox);
  m_marchingCubes->setObjectName(QStringLiteral("marchingCubesCheck"));
  vf->addRow(m_marchingCubes);
  connect(m_marchingCubes, &QCheckBox::toggled, this, [this](bool on) {
    m_filterBox->setEnabled(!on);
    emitEdited();
  });
  connect(m_shading, &QComboBox::currentIndexChanged, this, &ControlPanel::emitEdited);
  connect(m_perspective, &QCheckBox::toggled, this, [this](bool on) {
    if (!m_updating)
      emit projectionEdited(on);
  });
  layout->addWidget(m_viewBox);
  layout->addStretch(1);

  retranslateUi();
  setConfig(withFourSurfaces(ViewConfig{}));
}

void ControlPanel::fillCombos() {
  const bool was = m_updating;
  m_updating = true;
  const int f = m_filter->currentIndex(), p = m_partition->currentIndex(),
            c = m_continuity->currentIndex();
  m_filter->clear();
  for (btv::FilterKind k : btv::kAllFilters)
    m_filter->addItem(FilterChoice::filterName(k), static_cast<int>(k));
  m_partition->clear();
  for (btv::PartitionKind k : btv::kAllPartitions) {
    const auto fit = m_partitionFit.find(k);
    const bool marked = fit != m_partitionFit.end() && !fit->second.first.isEmpty();
    m_partition->addItem(marked
                             ? tr("%1 (%2)").arg(FilterChoice::partitionName(k), fit->second.first)
                             : FilterChoice::partitionName(k),
                         static_cast<int>(k));
    if (marked)
      m_partition->setItemData(m_partition->count() - 1, fit->second.second, Qt::ToolTipRole);
  }
  m_continuity->clear();
  for (btv::Continuity k : btv::kAllContinuities)
    m_continuity->addItem(FilterChoice::continuityName(k), static_cast<int>(k));
  m_filter->setCurrentIndex(std::max(0, f));
  m_partition->setCurrentIndex(std::max(0, p));
  m_continuity->setCurrentIndex(std::max(0, c));
  m_updating = was;
}

void ControlPanel::setPerspective(bool perspective) {
  const bool was = m_updating;
  m_updating = true;
  m_perspective->setChecked(perspective);
  m_updating = was;
}

void ControlPanel::setPartitionFit(
    const std::map<btv::PartitionKind, std::pair<QString, QString>> &notes) {
  m_partitionFit = notes;
  fillCombos();
}

void ControlPanel::retranslateUi() {
  m_filterBox->setTitle(tr("Reconstruction filter"));
  m_filterLabel->setText(tr("&Filter:"));
  m_filterLabel->setBuddy(m_filter);
  m_partitionLabel->setText(tr("&Partition:"));
  m_partitionLabel->setBuddy(m_partition);
  m_continuityLabel->setText(tr("&Continuity:"));
  m_continuityLabel->setBuddy(m_continuity);
  m_surfaceBox->setTitle(tr("Isosurfaces"));
  for (std::size_t i = 0; i < m_presets.size(); ++i)
    m_presets[i]->setText(SurfacePresets::name(SurfacePresets::kAll[i]));
  m_surfaceHeader->setText(tr("Visible, value, colour, opacity"));
  for (Row &r : m_rows) {
    r.color->setToolTip(tr("Choose the colour"));
    r.opacity->setToolTip(tr("Opacity"));
    r.value->setToolTip(tr("Isovalue"));
  }
  m_viewBox->setTitle(tr("View"));
  m_shadingLabel->setText(tr("&Lighting:"));
  m_shadingLabel->setBuddy(m_shading);
  m_shading->setItemText(0, tr("Gooch (cool to warm)"));
  m_shading->setItemText(1, tr("Phong"));
  m_perspective->setText(tr("Perspective projection"));
  m_marchingCubes->setText(tr("Marching-cubes reference (VTK flying edges of the scan)"));
  m_marchingCubes->setToolTip(tr("Shows the isosurface of the trilinear scan, as conventional "
                                 "viewers extract it, for comparison with the BT volume"));
  fillCombos();
  updateAvailability();
  updateTradeOffs();
  emit retranslated();
}

void ControlPanel::changeEvent(QEvent *event) {
  if (event->type() == QEvent::LanguageChange)
    retranslateUi();
  QWidget::changeEvent(event);
}

void ControlPanel::updateAvailability() {
  // Grey out continuities the library has no usable fit for with this filter and partition.
  auto *model = qobject_cast<QStandardItemModel *>(m_continuity->model());
  FilterChoice c = config().choice;
  for (int i = 0; i < m_continuity->count(); ++i) {
    c.continuity = static_cast<btv::Continuity>(m_continuity->itemData(i).toInt());
    if (model)
      model->item(i)->setEnabled(c.usable());
  }
}

void ControlPanel::updateTradeOffs() {
  const FilterChoice c = config().choice;
  m_tradeOff->setText(FilterChoice::filterTradeOff(c.filter) + QLatin1Char('\n') +
                      FilterChoice::partitionTradeOff(c.partition) + QLatin1Char('\n') +
                      FilterChoice::continuityTradeOff(c.continuity));
}

ViewConfig ControlPanel::withFourSurfaces(ViewConfig config) {
  config.surfaces = SurfacePresets::inFourSlots(std::move(config.surfaces));
  return config;
}

void ControlPanel::setConfig(const ViewConfig &in) {
  const ViewConfig config = withFourSurfaces(in);
  m_updating = true;
  m_filter->setCurrentIndex(m_filter->findData(static_cast<int>(config.choice.filter)));
  m_partition->setCurrentIndex(m_partition->findData(static_cast<int>(config.choice.partition)));
  m_continuity->setCurrentIndex(m_continuity->findData(static_cast<int>(config.choice.continuity)));
  for (std::size_t i = 0; i < 4; ++i) {
    Row &r = m_rows[i];
    const Surface &s = config.surfaces[i];
    r.visible->setChecked(s.visible);
    r.value->setValue(s.value);
    r.opacity->setValue(s.opacity);
    r.currentColor = toQColor(s.color);
    r.color->setStyleSheet(QStringLiteral("background-color: %1").arg(r.currentColor.name()));
  }
  m_shading->setCurrentIndex(config.phong ? 1 : 0);
  m_marchingCubes->setChecked(config.marchingCubes);
  m_filterBox->setEnabled(!config.marchingCubes);
  m_updating = false;
  updateAvailability();
  updateTradeOffs();
  m_histogram->setSurfaces(config.surfaces);
}

ViewConfig ControlPanel::config() const {
  ViewConfig c;
  c.choice.filter = static_cast<btv::FilterKind>(m_filter->currentData().toInt());
  c.choice.partition = static_cast<btv::PartitionKind>(m_partition->currentData().toInt());
  c.choice.continuity = static_cast<btv::Continuity>(m_continuity->currentData().toInt());
  for (const Row &r : m_rows)
    c.surfaces.push_back(Surface{static_cast<float>(r.value->value()), toColor(r.currentColor),
                                 static_cast<float>(r.opacity->value()), r.visible->isChecked()});
  c.phong = m_shading->currentIndex() == 1;
  c.marchingCubes = m_marchingCubes->isChecked();
  return c;
}

void ControlPanel::setStats(std::shared_ptr<const ScanStats> stats) {
  m_stats = stats;
  m_histogram->setStats(stats);
  if (m_stats) {
    const double step =
        std::pow(10.0, std::floor(std::log10(std::max(
                           1e-6, static_cast<double>(m_stats->maximum - m_stats->minimum)))) -
                           2);
    for (Row &r : m_rows)
      r.value->setSingleStep(step);
  }
}

void ControlPanel::applyPreset(SurfacePresets::Preset preset) {
  if (!m_stats)
    return;
  ViewConfig c = config();
  std::vector<Surface> surfaces = SurfacePresets::make(preset, *m_stats);
  for (std::size_t i = 0; i < 4; ++i) {
    if (i < surfaces.size())
      c.surfaces[i] = surfaces[i];
    else
      c.surfaces[i].visible = false;
  }
  setConfig(c);
  emitEdited();
}

void ControlPanel::pickColor(int row) {
  Row &r = m_rows[static_cast<std::size_t>(row)];
  const QColor c = QColorDialog::getColor(r.currentColor, this, tr("Surface colour"));
  if (!c.isValid())
    return;
  r.currentColor = c;
  r.color->setStyleSheet(QStringLiteral("background-color: %1").arg(c.name()));
  emitEdited();
}

void ControlPanel::emitEdited() {
  if (m_updating)
    return;
  const ViewConfig c = config();
  m_histogram->setSurfaces(c.surfaces);
  emit configEdited(c);
}

} // namespace btview
