// btvol fit: regenerate the prefit filter library by constrained least squares.
#include "Common.h"

#include "filters/FilterLibrary.h"
#include "io/BtvFile.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

namespace btvol {

namespace {
struct FitCmdOptions {
  std::string outDir = "resources/filters";
  std::vector<std::string> filters, partitions, continuities;
  std::string markdown;
};

template <typename T, typename Parse, std::size_t N>
std::vector<T> selection(const std::vector<std::string> &names, const std::array<T, N> &all,
                         Parse parse) {
  if (names.empty())
    return {all.begin(), all.end()};
  std::vector<T> out;
  for (const auto &n : names)
    out.push_back(*parse(n));
  return out;
}
} // namespace

void addFit(CLI::App &app, Action &action) {
  auto o = std::make_shared<FitCmdOptions>();
  auto *cmd =
      app.add_subcommand("fit", "Regenerate the prefit filter library (all 45 fits by default)");
  cmd->add_option("-o,--output-dir", o->outDir, "Folder for the .btv fits")->capture_default_str();
  cmd->add_option("--filter", o->filters, "Only these filters (repeatable)")
      ->check(filterValidator());
  cmd->add_option("--partition", o->partitions, "Only these partitions")
      ->check(partitionValidator());
  cmd->add_option("--continuity", o->continuities, "Only these modes")
      ->check(continuityValidator());
  cmd->add_option("--markdown", o->markdown, "Also write the error table as Markdown to this file");
  cmd->callback([o, &action] {
    action = [o]() -> int {
      using namespace btv;
      std::error_code ec;
      std::filesystem::create_directories(o->outDir, ec);
      if (ec)
        return fail("fit: cannot create " + o->outDir + ": " + ec.message());
      const auto fs =
          selection(o->filters, kAllFilters, [](const std::string &s) { return parseFilter(s); });
      const auto ps = selection(o->partitions, kAllPartitions,
                                [](const std::string &s) { return parsePartition(s); });
      const auto cs = selection(o->continuities, kAllContinuities,
                                [](const std::string &s) { return parseContinuity(s); });
      std::string md =
          "| filter | partition | continuity | MSE | max abs error | fit time (s) | "
          "thesis Table 5.1 | MSE / thesis | status |\n|---|---|---|---|---|---|---|---|---|\n";
      for (FilterKind f : fs)
        for (PartitionKind p : ps)
          for (Continuity c : cs) {
            auto r = FilterLibrary::fit(f, p, c);
            if (!r)
              return fail(r.error().message);
            const std::string path = o->outDir + "/" + FilterLibrary::name(f, p, c) + ".btv";
            if (auto st = writeBtv(r.value(), path); !st)
              return fail(st.error().message);
            const auto &m = r.value().metadata;
            const bool usable = m.at("usable") == "1";
            std::printf("%-36s mse %s  max %s  %6.2f s  %s\n", FilterLibrary::name(f, p, c).c_str(),
                        m.at("mse").c_str(), m.at("max_error").c_str(),
                        std::stod(m.at("fit_seconds")), usable ? "" : "(zero fit: unusable)");
            std::fflush(stdout);
            char ratio[32] = "-";
            std::string thesis = "-";
            if (auto t = FilterLibrary::thesisTable51(f, p, c)) {
              std::snprintf(ratio, sizeof ratio, "%.3f", std::stod(m.at("mse")) / *t);
              thesis = m.at("thesis_table51");
            }
            char secs[32];
            std::snprintf(secs, sizeof secs, "%.2f", std::stod(m.at("fit_seconds")));
            md += "| " + std::string(toString(f)) + " | " + std::string(toString(p)) + " | " +
                  std::string(toString(c)) + " | " + m.at("mse") + " | " + m.at("max_error") +
                  " | " + secs + " | " + thesis + " | " + ratio + " | " +
                  (usable ? "ok" : "zero fit") + " |\n";
          }
      if (!o->markdown.empty()) {
        std::ofstream out(o->markdown);
        out << md;
        if (!out)
          return fail("fit: cannot write " + o->markdown);
      }
      return 0;
    };
  });
}

} // namespace btvol
