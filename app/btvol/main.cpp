// btvol: command-line tool for BT volumes (fit, convert, inspect, probe).
#include "Common.h"

#include <iostream>

int main(int argc, char **argv) {
  CLI::App app{"btvol: build and inspect BT volumes (cubic Bezier-tetrahedron volumes)", "btvol"};
  app.set_version_flag("--version", std::string("btvol ") + BTV_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  btvol::Action action;
  btvol::addFilters(app, action);
  btvol::addFit(app, action);
  btvol::addConvert(app, action);
  btvol::addInfo(app, action);
  btvol::addProbe(app, action);
  btvol::addScan(app, action);
  btvol::addSlice(app, action);
  btvol::addPacs(app, action);
#ifdef BTV_HAVE_GL
  btvol::addRender(app, action);
  btvol::addBench(app, action);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp &e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp &e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion &e) {
    return app.exit(e);
  } catch (const CLI::ParseError &e) {
    std::cerr << "btvol: " << e.what() << "\nRun with --help for usage.\n";
    return 2;
  }
  if (!action)
    return btvol::fail("no subcommand given", 2);
  try {
    return action();
  } catch (const std::bad_alloc &) {
    return btvol::fail("out of memory");
  }
}
