#pragma once
/// @file SampleScan.h
/// @brief The bundled sample scan (VTK's quarter-resolution head CT), embedded as a Qt resource.

#include <QString>

namespace btview {

/// @brief Gives the embedded sample a file-system path. The NRRD reader opens its 93 slice files
/// by name, so the resource is copied once per process into a temporary folder that is removed
/// at exit.
///
/// Usage:
/// @code
///   QString header = SampleScan::path();   // ".../quarter-lps.nhdr", or empty on failure
/// @endcode
class SampleScan {
public:
  /// The NRRD header of the extracted sample; empty (with `error` set) when it cannot be written.
  static QString path(QString *error = nullptr);
  /// The name shown for the sample in titles and screenshot metadata.
  static QString displayName();
  /// Whether `path` is the header of the extracted sample (without extracting it).
  static bool isExtracted(const QString &path);
  /// The path given on the command line for the sample (":sample").
  static bool isAlias(const QString &path) { return path == QLatin1String(":sample"); }
};

} // namespace btview
