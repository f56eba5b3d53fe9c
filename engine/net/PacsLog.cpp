#include "net/PacsLog.h"

#include <dcmtk/dcmnet/cond.h>
#include <dcmtk/dcmnet/dimse.h>
#include <dcmtk/oflog/oflog.h>
#include <dcmtk/oflog/spi/logevent.h>

#include <algorithm>
#include <cctype>
#include <mutex>
#include <string_view>

namespace btv {

namespace {

// What DCMTK says.
// DcmSCU reports the reason of a rejected association only to its logger. Its messages go to a
// per-thread buffer instead of the console: the error names the reason, and nothing else of
// the exchange is printed or kept.
thread_local std::string *t_capture = nullptr;

class CaptureAppender final : public dcmtk::log4cplus::Appender {
public:
  ~CaptureAppender() override { destructorImpl(); }
  void close() override {}

protected:
  void append(const dcmtk::log4cplus::spi::InternalLoggingEvent &event) override {
    if (t_capture != nullptr) {
      t_capture->append(event.getMessage().c_str());
      t_capture->push_back('\n');
    }
  }
};

std::mutex g_negotiating;
int g_negotiations = 0;

bool contains(std::string_view text, std::string_view part) {
  return std::search(text.begin(), text.end(), part.begin(), part.end(), [](char a, char b) {
           return std::tolower(static_cast<unsigned char>(a)) ==
                  std::tolower(static_cast<unsigned char>(b));
         }) != text.end();
}

/// The line of `log` after "Reason: " (the reject reason), or empty.
std::string rejectReason(const std::string &log) {
  const std::size_t at = log.find("Reason: ");
  if (at == std::string::npos)
    return {};
  const std::size_t end = log.find('\n', at);
  return log.substr(at + 8, end == std::string::npos ? std::string::npos : end - at - 8);
}

} // namespace

Error networkError(const DicomNode &node, const NetOptions &o, const std::string &what,
                   const OFCondition &cond, const std::string &log) {
  const std::string at = node.host + ":" + std::to_string(node.port);
  const std::string text = cond.text();
  if (cond == DUL_ASSOCIATIONREJECTED || contains(text, "Association Rejected")) {
    const std::string reason = rejectReason(log);
    if (contains(reason, "Called AE Title Not Recognized"))
      return makeError(what + ": the server at " + at + " does not know the called AE title '" +
                       node.calledAeTitle + "' (association rejected)");
    if (contains(reason, "Calling AE Title Not Recognized"))
      return makeError(what + ": the server at " + at + " does not accept our AE title '" +
                       node.callingAeTitle +
                       "' (association rejected); add it to the server's DICOM nodes");
    return makeError(what + ": the server at " + at + " rejected the association" +
                     (reason.empty() ? std::string{} : " (" + reason + ")"));
  }
  if (contains(text, "Connection refused"))
    return makeError(what + ": nothing listens at " + at + " (connection refused)");
  if (contains(text, "timeout") || contains(text, "timed out") || cond == DIMSE_NODATAAVAILABLE)
    return makeError(
        what + ": " + at + " did not answer within " +
        std::to_string(contains(text, "TCP") ? o.connectTimeoutSeconds : o.timeoutSeconds) +
        " s (timeout)");
  if (contains(text, "Unknown host") || contains(text, "Name or service not known") ||
      contains(text, "Temporary failure in name resolution"))
    return makeError(what + ": unknown host '" + node.host + "'");
  if (cond == DUL_ILLEGALPDU || cond == DUL_UNEXPECTEDPDU || cond == DIMSE_PARSEFAILED ||
      contains(text, "PDU") || contains(text, "parse") || contains(text, "Illegal"))
    return makeError(what + ": the server at " + at + " answered something malformed (" + text +
                     ")");
  if (cond == DUL_PEERABORTEDASSOCIATION || cond == DUL_PEERREQUESTEDRELEASE ||
      contains(text, "Peer aborted") || contains(text, "closed") || contains(text, "Network"))
    return makeError(what + ": the server at " + at +
                     " closed the connection (a server that does not accept our AE title '" +
                     node.callingAeTitle + "' for this service does so)");
  return makeError(what + " with " + at + ": " + text);
}

void captureDcmnetLog() {
  static std::once_flag once;
  std::call_once(once, [] {
    dcmtk::log4cplus::Logger logger = dcmtk::log4cplus::Logger::getInstance("dcmtk.dcmnet");
    logger.removeAllAppenders();
    logger.setAdditivity(false);
    logger.addAppender(dcmtk::log4cplus::SharedAppenderPtr(new CaptureAppender));
    logger.setLogLevel(dcmtk::log4cplus::WARN_LOG_LEVEL);
  });
}

DebugWhileNegotiating::DebugWhileNegotiating() {
  const std::lock_guard lock(g_negotiating);
  if (g_negotiations++ == 0)
    dcmtk::log4cplus::Logger::getInstance("dcmtk.dcmnet")
        .setLogLevel(dcmtk::log4cplus::DEBUG_LOG_LEVEL);
}

DebugWhileNegotiating::~DebugWhileNegotiating() {
  const std::lock_guard lock(g_negotiating);
  if (--g_negotiations == 0)
    dcmtk::log4cplus::Logger::getInstance("dcmtk.dcmnet")
        .setLogLevel(dcmtk::log4cplus::WARN_LOG_LEVEL);
}

Captured::Captured() : m_previous(t_capture) {
  t_capture = &m_text;
}
Captured::~Captured() {
  t_capture = m_previous;
}

} // namespace btv
