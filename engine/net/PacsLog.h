#pragma once
/// @file PacsLog.h
/// @brief What DCMTK's network module says, as the PACS client reads it: its log captured per
/// thread instead of printed (captureDcmnetLog, Captured), held at the debug level while an
/// association is negotiated (DebugWhileNegotiating), and one message per failure
/// (networkError). Internal to engine/net.

#include "net/Pacs.h"

#include <dcmtk/config/osconfig.h> // first: DCMTK's configuration

#include <dcmtk/ofstd/ofcond.h>

#include <string>

namespace btv {

/// Sends dcmnet's log to the capturing thread's buffer (once, for the process).
void captureDcmnetLog();

/// Holds dcmnet's log level (one for every thread) at debug while any thread negotiates an
/// association: the first to begin raises it, the last to end lowers it again, so that no
/// thread's negotiation loses the rejection's reason to another's end.
class DebugWhileNegotiating {
public:
  DebugWhileNegotiating();
  ~DebugWhileNegotiating();
  DebugWhileNegotiating(const DebugWhileNegotiating &) = delete;
  DebugWhileNegotiating &operator=(const DebugWhileNegotiating &) = delete;
};

/// Collects DCMTK's network messages on this thread while it lives.
class Captured {
public:
  Captured();
  ~Captured();
  Captured(const Captured &) = delete;
  Captured &operator=(const Captured &) = delete;
  [[nodiscard]] const std::string &text() const { return m_text; }

private:
  std::string m_text;
  std::string *m_previous;
};

/// One message per case: refused, unknown AE titles, rejected (its reason), timeout, malformed.
/// The condition says which; DCMTK's messages (`log`) give a rejection's reason.
Error networkError(const DicomNode &node, const NetOptions &o, const std::string &what,
                   const OFCondition &cond, const std::string &log);

} // namespace btv
