// btvol probe: evaluate a .btv volume at given lattice points.
#include "Common.h"

#include "io/BtvFile.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace btvol {

void addProbe(CLI::App &app, Action &action) {
  struct Opts {
    std::string file, points;
  };
  auto o = std::make_shared<Opts>();
  auto *cmd = app.add_subcommand(
      "probe", "Print 'value gx gy gz' at each 'x y z' line (lattice coordinates; nan outside)");
  cmd->add_option("file", o->file, "A .btv file")->required();
  cmd->add_option("--points", o->points, "File of 'x y z' lines, or - for standard input")
      ->required();
  cmd->callback([o, &action] {
    action = [o]() -> int {
      using namespace btv;
      auto v = readBtv(o->file);
      if (!v)
        return fail(v.error().message);
      std::ifstream file;
      std::istream *in = &std::cin;
      if (o->points != "-") {
        file.open(o->points);
        if (!file)
          return fail("probe: cannot open points file " + o->points);
        in = &file;
      }
      std::string line;
      int lineNo = 0;
      while (std::getline(*in, line)) {
        ++lineNo;
        if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#')
          continue;
        std::istringstream ls(line);
        double x = 0, y = 0, z = 0;
        if (!(ls >> x >> y >> z))
          return fail("probe: " + o->points + " line " + std::to_string(lineNo) +
                      ": expected three numbers 'x y z'");
        const auto s = v.value().sample({x, y, z});
        std::printf("%.9g %.9g %.9g %.9g\n", s.value, s.gradient[0], s.gradient[1], s.gradient[2]);
      }
      return 0;
    };
  });
}

} // namespace btvol
