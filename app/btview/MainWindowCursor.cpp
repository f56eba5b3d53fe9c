// MainWindow: the cursor. Its text in the status bar (patient position, voxel, the scan's value)
// and the picks of the 3D views that move it.
#include "MainWindow.h"

#include "scene/Slice.h"

#include <QLabel>
#include <QLocale>
#include <QStatusBar>

#include <cmath>

namespace btview {

QString MainWindow::patientText(const Eigen::Vector3d &p) {
  // LPS: +x left, +y posterior, +z superior.
  const auto axis = [](double v, QChar plus, QChar minus) {
    return QStringLiteral("%1 %2")
        .arg(v >= 0.0 ? plus : minus)
        .arg(QLocale().toString(std::abs(v), 'f', 1));
  };
  return tr("%1  %2  %3 mm")
      .arg(axis(p[0], QLatin1Char('L'), QLatin1Char('R')),
           axis(p[1], QLatin1Char('P'), QLatin1Char('A')),
           axis(p[2], QLatin1Char('S'), QLatin1Char('I')));
}

void MainWindow::setCursorPoint(const std::optional<Eigen::Vector3d> &patient) {
  m_model->setCursor(patient);
}

void MainWindow::onCursorChanged() {
  const std::optional<Eigen::Vector3d> &patient = m_model->cursor();
  for (ViewWidget *v : m_views)
    v->setCursorPoint(patient);
  QString text;
  if (patient) {
    text = tr("Cursor: %1").arg(patientText(*patient));
    // The sample nearest it, and the scan's value there.
    if (const auto &scan = session().scan().samples) {
      const Eigen::Vector3d l = btv::patientToLattice(scan->placement, *patient);
      const Eigen::Vector3i i(static_cast<int>(std::lround(l[0])),
                              static_cast<int>(std::lround(l[1])),
                              static_cast<int>(std::lround(l[2])));
      if ((i.array() >= 0).all() && (i.array() < scan->dims.array()).all())
        text +=
            tr("  voxel %1, %2, %3: %4")
                .arg(i[0])
                .arg(i[1])
                .arg(i[2])
                .arg(QLocale().toString(static_cast<double>(scan->at(i[0], i[1], i[2])), 'g', 6));
    }
  }
  m_cursorLabel->setText(text);
  emit cursorChanged();
}

void MainWindow::onPicked(ViewWidget *view, const PickResult &result) {
  if (!result.error.isEmpty()) {
    log(result.error);
    return;
  }
  if (!result.hit) {
    statusBar()->showMessage(tr("No surface under the pointer"), 3000);
    return;
  }
  // The exact root of the cubic under the pointer, whichever backend draws the view.
  setCursorPoint(result.patient);
  m_model->addMeasurePoint(result.patient); // when a measurement is being made
  log(tr("Cursor at %1, on the surface at %2 (%3)")
          .arg(patientText(result.patient), QLocale().toString(static_cast<double>(result.value)),
               FilterChoice(view->config().choice).caption()));
}

} // namespace btview
