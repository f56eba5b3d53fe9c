#include "AboutDialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QVBoxLayout>
#include <QtGlobal>

namespace btview {

QString AboutDialog::versions(const QString &gl) {
  return tr("BTView %1\nQt %2 (built with %3)\nVTK %4\nDCMTK %5\nOpenGL: %6")
      .arg(QStringLiteral(BTV_VERSION), QString::fromLatin1(qVersion()),
           QStringLiteral(QT_VERSION_STR), QStringLiteral(VTK_VERSION_TEXT),
           QStringLiteral(DCMTK_VERSION_TEXT), gl.isEmpty() ? tr("not initialised yet") : gl);
}

AboutDialog::AboutDialog(const QString &gl, QWidget *parent) : QDialog(parent) {
  setWindowTitle(tr("About BTView"));
  auto *layout = new QVBoxLayout(this);
  auto *title = new QLabel(
      tr("<h3>BTView</h3><p>Exact isosurfaces of CT and MR scans through Bézier-tetrahedron "
         "volumes.</p>"),
      this);
  layout->addWidget(title);
  auto *text = new QLabel(versions(gl), this);
  text->setObjectName(QStringLiteral("versions"));
  text->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(text);
  auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

} // namespace btview
