#pragma once
/// @file BatchMode.h
/// @brief `btview --screenshot OUT.png ...`: converts, renders offscreen and exits, no window.

#include "CommandLine.h"

#include <QCoreApplication>

namespace btview {

/// @brief Renders one view or a layout of views through a headless EGL context, exactly as
/// `btvol render` does, and writes a PNG with metadata. Needs no display.
///
/// Usage (after creating a QGuiApplication on the "offscreen" platform, for text rendering):
/// @code
///   return BatchMode::run(commandLine);   // 0 written, 1 failed, 2 bad arguments
/// @endcode
class BatchMode {
  Q_DECLARE_TR_FUNCTIONS(btview::BatchMode)

public:
  static int run(const CommandLine &commandLine);
};

} // namespace btview
