#include "mrmp/experiments/provenance.hpp"

#include <unistd.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <ctime>

namespace mrmp {
namespace {

/// `git -C dir rev-parse --short HEAD`, or empty.
std::string revisionIn(const std::string& dir) {
  std::string quoted = "'";
  for (const char c : dir) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  const std::string command = "git -C " + quoted + " rev-parse --short HEAD 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return {};
  std::string out;
  std::array<char, 128> buf{};
  while (std::fgets(buf.data(), int(buf.size()), pipe) != nullptr) out += buf.data();
  if (::pclose(pipe) != 0) return {};
  while (!out.empty() && std::isspace(static_cast<unsigned char>(out.back()))) out.pop_back();
  return out;
}

}  // namespace

std::string detectGitRevision() {
#ifdef MRMP_SOURCE_DIR
  if (std::string r = revisionIn(MRMP_SOURCE_DIR); !r.empty()) return r;
#endif
  if (std::string r = revisionIn("."); !r.empty()) return r;
  return "unknown";
}

std::string hostName() {
  std::array<char, 256> buf{};
  if (::gethostname(buf.data(), buf.size() - 1) != 0 || buf[0] == '\0') return "unknown";
  return buf.data();
}

std::string utcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

Provenance detectProvenance() { return Provenance{detectGitRevision(), hostName()}; }

}  // namespace mrmp
