// btview: the BTView workstation. Arguments are parsed before any QApplication exists, so that
// batch mode (--screenshot) runs without a display.
#include "BatchMode.h"
#include "CommandLine.h"
#include "MainWindow.h"

#include "ViewWidget.h"

#include <QApplication>
#include <QCoreApplication>
#include <QGuiApplication>

#include <cstdio>

int main(int argc, char **argv) {
  QStringList args;
  for (int i = 1; i < argc; ++i)
    args << QString::fromLocal8Bit(argv[i]);
  const btview::CommandLine cl = btview::CommandLine::parse(args);
  if (!cl.error.isEmpty() || cl.help || cl.version) {
    // The usage text names the program; it needs an application object but no display.
    QCoreApplication core(argc, argv);
    QCoreApplication::setApplicationVersion(QStringLiteral(BTV_VERSION));
    if (cl.version) {
      std::printf("btview %s\n", BTV_VERSION);
      return 0;
    }
    if (cl.help) {
      std::fputs(btview::CommandLine::usage().toLocal8Bit().constData(), stdout);
      return 0;
    }
    std::fprintf(stderr, "btview: %s\nRun 'btview --help' for the options.\n",
                 cl.error.toLocal8Bit().constData());
    return 2;
  }
  if (cl.batch()) {
    // Text in layout captions needs a QGuiApplication; the offscreen platform needs no display.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    return btview::BatchMode::run(cl);
  }

  btview::ViewWidget::configureOpenGl();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("BTView"));
  QApplication::setApplicationName(QStringLiteral("btview"));
  QApplication::setApplicationVersion(QStringLiteral(BTV_VERSION));
  btview::MainWindow window;
  window.show();
  window.applyCommandLine(cl);
  return app.exec();
}
