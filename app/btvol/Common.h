#pragma once
/// @file Common.h
/// @brief Shared pieces of the btvol subcommands: registration, option parsing, messages.

#include "core/BTVolume.h"
#include "core/Kernels.h"
#include "core/Partition.h"
#include "core/ScalarVolume.h"
#include "io/LoadScan.h"

#include "scene/Pipeline.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace btvol {

/// A subcommand's action, run after parsing; returns the process exit status
/// (0 success, 1 failure, 2 bad arguments).
using Action = std::function<int()>;

void addFilters(CLI::App &app, Action &action);
void addFit(CLI::App &app, Action &action);
void addConvert(CLI::App &app, Action &action);
void addInfo(CLI::App &app, Action &action);
void addProbe(CLI::App &app, Action &action);
void addScan(CLI::App &app, Action &action);
void addRender(CLI::App &app, Action &action);
void addSlice(CLI::App &app, Action &action);
void addBench(CLI::App &app, Action &action);
void addPacs(CLI::App &app, Action &action);
/// `bench mc` and `bench quality` (the VTK baselines), added to the `bench` subcommand.
void addBenchVtk(CLI::App *bench, Action &action);

/// The options naming a scan: the input (file, folder or signal), a DICOM series, and the
/// description of a raw file.
struct ScanInput {
  std::string input;
  std::string series;
  int volume = 0; ///< --volume: of a series split into several (LoadOptions::volume)
  std::vector<int> dims;
  std::string type;
  std::string endian = "little";
  std::vector<double> spacing;
  std::uint64_t headerSkip = 0;
  std::string crop;        ///< "X0:X1,Y0:Y1,Z0:Z1" (Region::parse)
  std::string orientation; ///< LoadOptions::orientation
};

/// Adds the positional input and --series, --dims, --type, --endian, --spacing, --header-skip,
/// --crop, --orientation.
void addScanInput(CLI::App *cmd, ScanInput &in);

/// The engine's load options for `in`; an error (exit 2) for an incomplete raw description.
btv::Result<btv::LoadOptions> loadOptions(const ScanInput &in);

/// Prints a volume's warnings to stderr, one "btvol: warning: ..." line each.
void printWarnings(const btv::ScalarVolume &volume);

/// The options naming a library filter: --filter, --partition, --continuity.
struct FilterInput {
  std::string filter = "bspline", partition = "face-centered", continuity = "c0";
  /// The spec they name (the validators have checked the names).
  [[nodiscard]] btv::FilterSpec spec() const;
};

/// Adds --filter, --partition and --continuity with their defaults; `what` ends each help text
/// (", for a scan").
void addFilterInput(CLI::App *cmd, FilterInput &in, const std::string &what = "");

/// Check functions for CLI11 options, listing the accepted names.
CLI::Validator filterValidator();
CLI::Validator partitionValidator();
CLI::Validator continuityValidator();

/// Prints "btvol: message" to stderr and returns `status`.
int fail(const std::string &message, int status = 1);

/// Human-readable byte count ("12.3 MiB").
std::string formatBytes(double bytes);

/// Terminal progress bar on stderr (only when stderr is a terminal).
std::function<void(double)> terminalProgress(const std::string &label);

} // namespace btvol
