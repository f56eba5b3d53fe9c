#include "SeriesDialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace btview {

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
  m_list->setHeaderLabels(
      {tr("Preview"), tr("Modality"), tr("Description"), tr("Slices"), tr("Notes")});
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
    item->setText(1, QString::fromStdString(s.modality));
    item->setText(2, QString::fromStdString(s.description));
    item->setText(3, QString::number(s.slices.size()));
    if (!s.geometry) {
      item->setText(4, QString::fromStdString(s.geometry.error().message));
      item->setFlags(item->flags() & ~Qt::ItemIsEnabled);
    } else if (!s.geometry->warnings.empty()) {
      item->setText(4, QString::fromStdString(s.geometry->warnings.front()));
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
  resize(640, 400);
}

int SeriesDialog::selectedIndex() const {
  const QTreeWidgetItem *item = m_list->currentItem();
  return item ? item->data(0, Qt::UserRole).toInt() : -1;
}

} // namespace btview
