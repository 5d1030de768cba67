// urdfdom parse with its console_bridge messages captured per thread.
#include "rbd/urdfdom_parse.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <atomic>
#include <exception>
#include <mutex>

namespace pedi::rbd::detail {

namespace {

thread_local std::string* t_sink = nullptr;  // the parsing thread's message buffer

class ThreadRoutingHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* filename,
           int line) override {
    std::string* sink = t_sink;
    if (sink && level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!sink->empty()) *sink += "; ";
      *sink += text;
    } else if (console_bridge::OutputHandler* other = previous.load()) {
      other->log(text, level, filename, line);
    }
  }
  std::atomic<console_bridge::OutputHandler*> previous{nullptr};
};

// Never destroyed: console_bridge must never point at a dead handler, not even during exit.
ThreadRoutingHandler& routingHandler() {
  static ThreadRoutingHandler* const handler = new ThreadRoutingHandler();
  return *handler;
}

std::mutex& parseMutex() {
  static std::mutex m;
  return m;
}

// Installs the routing handler for one parse and puts the previous one back, also on unwinding.
class HandlerScope {
 public:
  explicit HandlerScope(std::string& sink) : handler_(routingHandler()) {
    t_sink = &sink;
    console_bridge::OutputHandler* current = console_bridge::getOutputHandler();
    if (current != &handler_) {
      handler_.previous.store(current);
      console_bridge::useOutputHandler(&handler_);
      installed_ = true;
    }
    level_ = console_bridge::getLogLevel();
    if (level_ > console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  }
  ~HandlerScope() {
    if (console_bridge::getLogLevel() != level_) console_bridge::setLogLevel(level_);
    // Put the previous handler back only if nobody replaced ours meanwhile.
    if (installed_ && console_bridge::getOutputHandler() == &handler_)
      console_bridge::restorePreviousOutputHandler();
    t_sink = nullptr;
  }
  HandlerScope(const HandlerScope&) = delete;
  HandlerScope& operator=(const HandlerScope&) = delete;

 private:
  ThreadRoutingHandler& handler_;
  bool installed_ = false;
  console_bridge::LogLevel level_ = console_bridge::CONSOLE_BRIDGE_LOG_WARN;
};

}  // namespace

UrdfdomParse parseWithUrdfdom(const std::string& xml) {
  UrdfdomParse out;
  const std::lock_guard<std::mutex> lock(parseMutex());
  const HandlerScope scope(out.errors);
  try {
    out.model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    out.model.reset();
    if (!out.errors.empty()) out.errors += "; ";
    out.errors += e.what();
  }
  return out;
}

}  // namespace pedi::rbd::detail
