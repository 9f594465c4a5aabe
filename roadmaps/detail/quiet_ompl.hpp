#pragma once
// Silencing OMPL's console while a builder runs; included by the roadmaps module's .cpp files.

#include <ompl/util/Console.h>

namespace mrmp::detail {

/// Silences OMPL's console for its lifetime and then restores the previous log level.
class QuietOmpl {
 public:
  QuietOmpl() : saved_(ompl::msg::getLogLevel()) { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
  ~QuietOmpl() { ompl::msg::setLogLevel(saved_); }
  QuietOmpl(const QuietOmpl&) = delete;
  QuietOmpl& operator=(const QuietOmpl&) = delete;

 private:
  ompl::msg::LogLevel saved_;
};

}  // namespace mrmp::detail
