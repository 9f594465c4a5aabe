#pragma once
/// \file
/// Where and with what code a result was produced.

#include <string>

namespace mrmp {

/// Provenance recorded in every result row.
struct Provenance {
  std::string git_revision = "unknown";  ///< short commit of the code
  std::string host = "unknown";          ///< gethostname()
};

/// `git -C <dir> rev-parse --short HEAD`, tried in the source tree this library was built from
/// (MRMP_SOURCE_DIR) and then in the working directory; "unknown" when neither is a repository
/// or git is missing.
std::string detectGitRevision();

/// This machine's host name, or "unknown".
std::string hostName();

/// The current UTC time as ISO 8601, e.g. 2024-05-01T12:34:56Z.
std::string utcTimestamp();

/// Git revision and host name of this run.
Provenance detectProvenance();

}  // namespace mrmp
