#pragma once
// btview's command line: what each option sets, and the errors for bad arguments.
#include <QObject>

namespace btview {

class CommandLineTest : public QObject {
  Q_OBJECT

private slots:
  void guiArguments();
  void batchArguments();
  void layoutFromFilters();
  void isoLists();
  void usageListsEveryOption();
  void mprCursorWindowAndOrientation();
  void errors_data();
  void errors();
};

} // namespace btview
