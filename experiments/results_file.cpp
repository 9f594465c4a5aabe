#include "mrmp/experiments/results_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "mrmp/error.hpp"
#include "mrmp/experiments/csv_table.hpp"

namespace mrmp {
namespace {

std::string systemError(const std::string& path, const std::string& what) {
  return path + ": " + what + " (" + std::strerror(errno) + ")";
}

/// Writes all of `text` at the end of `fd`; one write() call unless the kernel writes less.
void writeAll(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(systemError(path, "write failed"));
    done += std::size_t(n);
  }
}

/// Holds an exclusive flock for its lifetime.
class FileLock {
 public:
  explicit FileLock(int fd) : fd_(fd) {
    while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  ~FileLock() { ::flock(fd_, LOCK_UN); }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

}  // namespace

ResultsFile::ResultsFile(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(systemError(path_, "cannot open results file"));
  try {
    const FileLock lock(fd_);
    struct stat st {};
    if (::fstat(fd_, &st) != 0) throw InputError(systemError(path_, "cannot stat"));
    const std::string header = csvLine(resultColumns());
    if (st.st_size == 0) {
      writeAll(fd_, header, path_);
      return;
    }
    // Cut a trailing partial line: everything after the last '\n'.
    off_t end = st.st_size;
    char c = 0;
    while (end > 0 && ::pread(fd_, &c, 1, end - 1) == 1 && c != '\n') --end;
    if (end != st.st_size && ::ftruncate(fd_, end) != 0) {
      throw InputError(systemError(path_, "cannot truncate the partial last line"));
    }
    if (end == 0) {
      writeAll(fd_, header, path_);
      return;
    }
    const CsvTable table = readCsv(path_);
    if (!isResultsHeader(table.header)) {
      throw ParseError(path_, 1,
                       "header differs from this version's results columns (use another --out)");
    }
    columns_ = table.header.size();
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      try {
        existing_.push_back(rowFromFields(table.rows[i]));
      } catch (const InputError& e) {
        throw ParseError(path_, table.lines[i], e.what());
      }
    }
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

ResultsFile::~ResultsFile() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsFile::append(const ResultRow& row) {
  std::vector<std::string> fields = toFields(row);
  if (columns_ < fields.size()) {
    // A file of an older version, without the representation columns: grid rows only, which
    // the columns it has identify.
    if (row.roadmap != "grid") {
      throw InputError(path_ + ": written by an older version without the roadmap columns; " +
                       "run sweeps of robot problems into another --out");
    }
    fields.resize(columns_);
  }
  writeAll(fd_, csvLine(fields), path_);
}

}  // namespace mrmp
