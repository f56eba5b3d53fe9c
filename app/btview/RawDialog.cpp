#include "RawDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

namespace btview {

namespace {
const btv::SampleType kTypes[] = {btv::SampleType::UInt8,   btv::SampleType::Int8,
                                  btv::SampleType::UInt16,  btv::SampleType::Int16,
                                  btv::SampleType::UInt32,  btv::SampleType::Int32,
                                  btv::SampleType::Float32, btv::SampleType::Float64};
}

RawDialog::RawDialog(const QString &path, QWidget *parent) : QDialog(parent) {
  setWindowTitle(tr("Read raw volume"));
  m_fileSize = QFileInfo(path).size();
  auto *form = new QFormLayout(this);
  form->addRow(
      new QLabel(tr("%1 (%2 bytes)").arg(QFileInfo(path).fileName()).arg(m_fileSize), this));
  auto *dims = new QHBoxLayout;
  auto *spacing = new QHBoxLayout;
  for (int i = 0; i < 3; ++i) {
    m_dims[i] = new QSpinBox(this);
    m_dims[i]->setObjectName(QStringLiteral("dim%1").arg(i));
    m_dims[i]->setRange(1, 100000);
    m_dims[i]->setValue(i == 2 ? 1 : 256);
    dims->addWidget(m_dims[i]);
    m_spacing[i] = new QDoubleSpinBox(this);
    m_spacing[i]->setRange(1e-4, 1e4);
    m_spacing[i]->setDecimals(4);
    m_spacing[i]->setValue(1.0);
    spacing->addWidget(m_spacing[i]);
    connect(m_dims[i], &QSpinBox::valueChanged, this, &RawDialog::check);
  }
  form->addRow(tr("Dimensions (x, y, z):"), dims);
  m_type = new QComboBox(this);
  m_type->setObjectName(QStringLiteral("sampleType"));
  for (btv::SampleType t : kTypes)
    m_type->addItem(QString::fromUtf8(btv::toString(t).data()));
  m_type->setCurrentIndex(3);
  form->addRow(tr("Sample type:"), m_type);
  m_endian = new QComboBox(this);
  m_endian->addItems({tr("Little endian"), tr("Big endian")});
  form->addRow(tr("Byte order:"), m_endian);
  form->addRow(tr("Spacing (mm):"), spacing);
  m_skip = new QSpinBox(this);
  m_skip->setRange(0, 1 << 30);
  form->addRow(tr("Header bytes to skip:"), m_skip);
  m_status = new QLabel(this);
  form->addRow(m_status);
  auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  m_ok = buttons->button(QDialogButtonBox::Ok);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
  connect(m_type, &QComboBox::currentIndexChanged, this, &RawDialog::check);
  connect(m_skip, &QSpinBox::valueChanged, this, &RawDialog::check);
  check();
}

btv::RawDescription RawDialog::description() const {
  btv::RawDescription d;
  for (int i = 0; i < 3; ++i) {
    d.dims[i] = m_dims[i]->value();
    d.spacing[i] = m_spacing[i]->value();
  }
  d.type = kTypes[m_type->currentIndex()];
  d.endian = m_endian->currentIndex() == 0 ? btv::Endian::Little : btv::Endian::Big;
  d.headerSkip = static_cast<std::uint64_t>(m_skip->value());
  return d;
}

void RawDialog::check() {
  const btv::RawDescription d = description();
  const qint64 expected = static_cast<qint64>(d.headerSkip) + static_cast<qint64>(d.dims[0]) *
                                                                  d.dims[1] * d.dims[2] *
                                                                  btv::sampleBytes(d.type);
  const bool ok = expected == m_fileSize;
  m_status->setText(ok ? tr("The size matches the file.")
                       : tr("This needs %1 bytes, the file has %2.").arg(expected).arg(m_fileSize));
  m_ok->setEnabled(ok);
}

} // namespace btview
