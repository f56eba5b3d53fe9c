#include "Common.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace btvol {

namespace {
template <typename Parse>
CLI::Validator nameValidator(const std::string &what, const std::string &names, Parse parse) {
  return CLI::Validator(
      [=](std::string &s) -> std::string {
        if (parse(s))
          return {};
        return what + " '" + s + "' is not one of: " + names;
      },
      names);
}
} // namespace

CLI::Validator filterValidator() {
  return nameValidator("filter", "bspline, catmull-rom, gauss0.5, gauss0.6, gauss0.7",
                       [](const std::string &s) { return btv::parseFilter(s).has_value(); });
}
CLI::Validator partitionValidator() {
  return nameValidator("partition", "freudenthal, face-divided, face-centered",
                       [](const std::string &s) { return btv::parsePartition(s).has_value(); });
}
CLI::Validator continuityValidator() {
  return nameValidator("continuity", "c0, c1, c1-soft",
                       [](const std::string &s) { return btv::parseContinuity(s).has_value(); });
}

int fail(const std::string &message, int status) {
  std::cerr << "btvol: " << message << "\n";
  return status;
}

std::string formatBytes(double bytes) {
  const char *units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 4) {
    bytes /= 1024.0;
    ++u;
  }
  std::ostringstream s;
  s.precision(u == 0 ? 0 : 1);
  s << std::fixed << bytes << " " << units[u];
  return s.str();
}

std::function<void(double)> terminalProgress(const std::string &label) {
  if (!isatty(STDERR_FILENO))
    return {};
  return [label, last = -1](double f) mutable {
    const int pct = static_cast<int>(f * 100.0);
    if (pct == last)
      return;
    last = pct;
    std::fprintf(stderr, "\r%s %3d%%%s", label.c_str(), pct, pct >= 100 ? "\n" : "");
    std::fflush(stderr);
  };
}

} // namespace btvol
