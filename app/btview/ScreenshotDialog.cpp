#include "ScreenshotDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QSpinBox>

namespace btview {

ScreenshotDialog::ScreenshotDialog(QSize viewSize, QSize layoutSize, QWidget *parent)
    : QDialog(parent), m_viewSize(viewSize), m_layoutSize(layoutSize) {
  setWindowTitle(tr("Save screenshot"));
  auto *form = new QFormLayout(this);
  m_what = new QComboBox(this);
  m_what->setObjectName(QStringLiteral("screenshotWhat"));
  m_what->addItems({tr("The active view"), tr("The whole layout")});
  form->addRow(tr("Show:"), m_what);
  m_sizeMode = new QComboBox(this);
  m_sizeMode->setObjectName(QStringLiteral("screenshotSizeMode"));
  m_sizeMode->addItems({tr("Window size"), tr("Chosen size")});
  form->addRow(tr("Size:"), m_sizeMode);
  auto *row = new QHBoxLayout;
  m_width = new QSpinBox(this);
  m_height = new QSpinBox(this);
  m_width->setObjectName(QStringLiteral("screenshotWidth"));
  m_height->setObjectName(QStringLiteral("screenshotHeight"));
  for (QSpinBox *s : {m_width, m_height}) {
    s->setRange(16, 16384);
    row->addWidget(s);
  }
  m_width->setValue(4096);
  m_height->setValue(4096);
  form->addRow(tr("Width × height:"), row);
  m_transparent = new QCheckBox(tr("Transparent background"), this);
  m_transparent->setObjectName(QStringLiteral("screenshotTransparent"));
  form->addRow(m_transparent);
  auto *buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
  connect(m_sizeMode, &QComboBox::currentIndexChanged, this, &ScreenshotDialog::update);
  connect(m_what, &QComboBox::currentIndexChanged, this, &ScreenshotDialog::update);
  update();
}

void ScreenshotDialog::update() {
  const bool chosen = m_sizeMode->currentIndex() == 1;
  m_width->setEnabled(chosen);
  m_height->setEnabled(chosen);
  if (!chosen) {
    const QSize s = wholeLayout() ? m_layoutSize : m_viewSize;
    m_width->setValue(s.width());
    m_height->setValue(s.height());
  }
}

QSize ScreenshotDialog::imageSize() const {
  return {m_width->value(), m_height->value()};
}

bool ScreenshotDialog::wholeLayout() const {
  return m_what->currentIndex() == 1;
}

bool ScreenshotDialog::transparent() const {
  return m_transparent->isChecked();
}

} // namespace btview
