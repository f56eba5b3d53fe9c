#include "SeriesDialog.h"

#include <QDate>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPixmap>
#include <QPushButton>
#include <QTime>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace btview {

QString SeriesDialog::dateTime(const std::string &date, const std::string &time) {
  // DICOM DA (YYYYMMDD) and TM (HHMMSS.FFFFFF), in the interface's locale.
  const QDate d =
      QDate::fromString(QString::fromStdString(date).left(8), QStringLiteral("yyyyMMdd"));
  const QTime t = QTime::fromString(QString::fromStdString(time).left(6), QStringLiteral("HHmmss"));
  QString out =
      d.isValid() ? QLocale().toString(d, QLocale::ShortFormat) : QString::fromStdString(date);
  if (t.isValid())
    out += QLatin1Char(' ') + QLocale().toString(t, QLocale::ShortFormat);
  return out.trimmed();
}

QImage SeriesDialog::thumbnail(const btv::DicomSlice &slice, int size) {
  auto pixels = btv::readDicomFrame(slice.file, slice.frame);
  if (!pixels || slice.columns < 1 || slice.rows < 1)
    return {};
  std::vector<float> sorted = pixels.value();
  std::sort(sorted.begin(), sorted.end());
  const float lo = sorted[sorted.size() / 100], hi = sorted[sorted.size() * 99 / 100];
  const float scale = hi > lo ? 255.0f / (hi - lo) : 0.0f;
  QImage img(slice.columns, slice.rows, QImage::Format_Grayscale8);
  for (int y = 0; y < slice.rows; ++y) {
    uchar *line = img.scanLine(y);
    for (int x = 0; x < slice.columns; ++x) {
      const float v = pixels.value()[static_cast<std::size_t>(y) * slice.columns + x];
      line[x] = static_cast<uchar>(std::clamp((v - lo) * scale, 0.0f, 255.0f));
    }
  }
  return img.scaled(size, size, Qt::KeepAspectRatio, Qt::SmoothTransformation);
}

SeriesDialog::SeriesDialog(const btv::DicomScan &scan, QWidget *parent) : QDialog(parent) {
  setWindowTitle(tr("Choose a series"));
  auto *layout = new QVBoxLayout(this);
  layout->addWidget(
      new QLabel(tr("%1 holds %n series.", nullptr, static_cast<int>(scan.series.size()))
                     .arg(QString::fromStdString(scan.path)),
                 this));
  m_list = new QTreeWidget(this);
  // What tells series apart, as the browsers of Slicer and Horos show it: number, date and
  // time, patient position (HFS and HFP of one patient differ only there), grid and spacing.
  m_list->setHeaderLabels({tr("Preview"), tr("Series"), tr("Modality"), tr("Description"),
                           tr("Date and time"), tr("Position"), tr("Samples"), tr("Spacing (mm)"),
                           tr("Slices"), tr("Patient ID"), tr("Notes")});
  m_list->setRootIsDecorated(false);
  m_list->setIconSize(QSize(64, 64));
  for (std::size_t i = 0; i < scan.series.size(); ++i) {
    const btv::DicomSeries &s = scan.series[i];
    auto *item = new QTreeWidgetItem(m_list);
    if (!s.slices.empty()) {
      const QImage t = thumbnail(s.slices[s.slices.size() / 2], 64);
      if (!t.isNull())
        item->setIcon(0, QPixmap::fromImage(t));
    }
    item->setText(1, s.seriesNumber ? QString::number(s.seriesNumber) : QString());
    item->setText(2, QString::fromStdString(s.modality));
    item->setText(3, s.volumes > 1 ? tr("%1 (volume %2 of %3: %4)")
                                         .arg(QString::fromStdString(s.description))
                                         .arg(s.volume)
                                         .arg(s.volumes)
                                         .arg(QString::fromStdString(s.volumeLabel))
                                   : QString::fromStdString(s.description));
    item->setText(4, dateTime(s.date, s.time));
    item->setText(5, QString::fromStdString(s.patientPosition));
    if (s.geometry) {
      const auto &d = s.geometry->dims;
      const auto &sp = s.geometry->placement.spacing;
      item->setText(6, QStringLiteral("%1 × %2 × %3").arg(d[0]).arg(d[1]).arg(d[2]));
      item->setText(7,
                    QStringLiteral("%1 × %2 × %3")
                        .arg(QLocale().toString(sp[0], 'g', 4), QLocale().toString(sp[1], 'g', 4),
                             QLocale().toString(sp[2], 'g', 4)));
    }
    item->setText(8, QString::number(s.slices.size()));
    item->setText(9, QString::fromStdString(s.patientId));
    if (!s.geometry) {
      item->setText(10, QString::fromStdString(s.geometry.error().message));
      item->setFlags(item->flags() & ~Qt::ItemIsEnabled);
    } else if (!s.geometry->warnings.empty()) {
      item->setText(10, QString::fromStdString(s.geometry->warnings.front()));
    }
    item->setData(0, Qt::UserRole, static_cast<int>(i));
  }
  m_list->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(m_list);
  auto *buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(m_list, &QTreeWidget::itemDoubleClicked, this, &QDialog::accept);
  layout->addWidget(buttons);
  for (int i = 0; i < m_list->topLevelItemCount(); ++i)
    if (m_list->topLevelItem(i)->flags() & Qt::ItemIsEnabled) {
      m_list->setCurrentItem(m_list->topLevelItem(i));
      break;
    }
  resize(900, 420);
}

int SeriesDialog::selectedIndex() const {
  const QTreeWidgetItem *item = m_list->currentItem();
  return item ? item->data(0, Qt::UserRole).toInt() : -1;
}

} // namespace btview
