// btvol filters: list the prefit library, or export one fit as a .btv file.
#include "Common.h"

#include "filters/FilterLibrary.h"
#include "io/BtvFile.h"

#include <cstdio>
#include <memory>

namespace btvol {

namespace {
struct FiltersOptions {
  bool exportFit = false;
  std::string filter = "bspline", partition = "face-centered", continuity = "c0", output;
};
} // namespace

void addFilters(CLI::App &app, Action &action) {
  auto o = std::make_shared<FiltersOptions>();
  auto *cmd = app.add_subcommand("filters", "List the prefit filter library, or export one fit");
  cmd->add_flag("--export", o->exportFit, "Write one library filter as a .btv file");
  cmd->add_option("--filter", o->filter, "Filter to export")->check(filterValidator());
  cmd->add_option("--partition", o->partition, "Partition of the fit")->check(partitionValidator());
  cmd->add_option("--continuity", o->continuity, "Continuity of the fit")
      ->check(continuityValidator());
  cmd->add_option("-o,--output", o->output, "Output .btv file (with --export)");
  cmd->callback([o, &action] {
    action = [o]() -> int {
      using namespace btv;
      if (o->exportFit) {
        if (o->output.empty())
          return fail("filters --export needs -o FILE.btv", 2);
        auto f = FilterLibrary::getAny(*parseFilter(o->filter), *parsePartition(o->partition),
                                       *parseContinuity(o->continuity));
        if (!f)
          return fail(f.error().message);
        if (auto st = writeBtv(*f.value(), o->output); !st)
          return fail(st.error().message);
        if (auto why = FilterLibrary::unusableReason(*f.value()))
          std::fprintf(stderr, "btvol: warning: %s\n", why->c_str());
        std::printf("wrote %s\n", o->output.c_str());
        return 0;
      }
      std::printf("%-12s %-14s %-8s %-13s %-13s %-13s %s\n", "filter", "partition", "continuity",
                  "mse", "max_error", "thesis_5.1", "status");
      int missing = 0;
      for (FilterKind fk : kAllFilters)
        for (PartitionKind pk : kAllPartitions)
          for (Continuity ck : kAllContinuities) {
            auto f = FilterLibrary::getAny(fk, pk, ck);
            if (!f) {
              ++missing;
              std::printf("%-12s %-14s %-8s %s\n", std::string(toString(fk)).c_str(),
                          std::string(toString(pk)).c_str(), std::string(toString(ck)).c_str(),
                          "(not embedded)");
              continue;
            }
            const auto &m = f.value()->metadata;
            auto get = [&](const char *k) {
              auto it = m.find(k);
              return it == m.end() ? std::string("-") : it->second;
            };
            std::printf("%-12s %-14s %-8s %-13s %-13s %-13s %s\n",
                        std::string(toString(fk)).c_str(), std::string(toString(pk)).c_str(),
                        std::string(toString(ck)).c_str(), get("mse").c_str(),
                        get("max_error").c_str(), get("thesis_table51").c_str(),
                        FilterLibrary::unusableReason(*f.value()) ? "unusable (zero fit)" : "ok");
          }
      return missing == 0 ? 0 : 1;
    };
  });
}

} // namespace btvol
