// Runs one QtTest class of the workstation, named by the first argument (all when none is
// given); the remaining arguments go to QTest.
#include "CommandLineTest.h"
#include "MainWindowTest.h"
#include "ModelTest.h"
#include "WorkstationModelTest.h"

#include "ViewWidget.h"

#include <QApplication>
#include <QStandardPaths>
#include <QTest>

#include <cstring>
#include <vector>

int main(int argc, char **argv) {
  // The tests need no session bus. Without one, Qt's accessibility bridge asks libdbus for it,
  // and libdbus forks dbus-launch from Qt's D-Bus thread; under ThreadSanitizer a fork from a
  // threaded process can deadlock in the child (its allocator's lock held by another thread at
  // the fork), and the test would hang. A bus that cannot be reached fails at once, no fork.
  qputenv("DBUS_SESSION_BUS_ADDRESS", "unix:path=/nonexistent/btview-tests-have-no-session-bus");
  btview::ViewWidget::configureOpenGl();
  // Settings go to a test location, not the user's.
  QStandardPaths::setTestModeEnabled(true);
  // Qt's own file and colour dialogs, which the tests fill in, rather than a platform's.
  QApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("BTViewTest"));
  QApplication::setApplicationName(QStringLiteral("btview-test"));

  const char *only = argc > 1 && argv[1][0] != '-' ? argv[1] : nullptr;
  std::vector<char *> rest{argv[0]};
  for (int i = only ? 2 : 1; i < argc; ++i)
    rest.push_back(argv[i]);
  const int n = static_cast<int>(rest.size());
  int status = 0;
  auto run = [&](QObject &&test, const char *name) {
    if (!only || std::strcmp(only, name) == 0)
      status |= QTest::qExec(&test, n, rest.data());
  };
  run(btview::CommandLineTest{}, "CommandLineTest");
  run(btview::ModelTest{}, "ModelTest");
  run(btview::WorkstationModelTest{}, "WorkstationModelTest");
  run(btview::MainWindowTest{}, "MainWindowTest");
  return status;
}
