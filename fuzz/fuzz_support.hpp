#pragma once
/// \file
/// Shared pieces of the fuzz targets: a private work folder for the inputs (the loaders read
/// files), and the pass rule. A target passes an input when the loader either returns or throws
/// mrmp::InputError (ParseError included) naming the input file; any other exception, an error
/// message that does not name the file, or a broken invariant of a parsed input is reported and
/// aborts, so libFuzzer records the input as a crash. Crashes, sanitizer reports, hangs
/// (-timeout) and out-of-memory (-rss_limit_mb) are libFuzzer's own findings.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <typeinfo>

#include "mrmp/error.hpp"

namespace mrmp::fuzz {

/// Reports a finding on stderr and aborts.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "\n==fuzz finding== %s\n", what.c_str());
  std::abort();
}

/// Reports a finding when `ok` is false.
inline void check(bool ok, const std::string& what) {
  if (!ok) fail("broken invariant: " + what);
}

/// The fuzz run's own folder (created on first use under $TMPDIR or /tmp, removed at exit).
inline const std::filesystem::path& workDir() {
  // Never destroyed, so the exit handler below can still use it.
  static const std::filesystem::path* const dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/mrmp-fuzz-XXXXXX";
    if (!::mkdtemp(pattern.data())) fail("cannot create a work folder");
    return new std::filesystem::path(pattern);
  }();
  static const bool cleanup = [] {
    return std::atexit([] {
             std::error_code ec;
             std::filesystem::remove_all(*dir, ec);
           }) == 0;
  }();
  (void)cleanup;
  return *dir;
}

/// Writes `size` bytes of `data` to `path`.
inline void writeFile(const std::filesystem::path& path, const std::uint8_t* data,
                      std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  if (!out) fail("cannot write " + path.string());
}

/// Writes the input to `workDir()/name` and returns its path.
inline std::string writeInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path path = workDir() / name;
  writeFile(path, data, size);
  return path.string();
}

/// Copies the files of `from` (a folder of the source tree) into `workDir()/to`.
inline void copyAssets(const std::filesystem::path& from, const std::string& to) {
  std::error_code ec;
  std::filesystem::create_directories(workDir() / to, ec);
  std::filesystem::copy(
      from, workDir() / to,
      std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing,
      ec);
  if (ec) fail("cannot copy " + from.string() + ": " + ec.message());
}

/// Runs `load`: true when it returns, false when it throws mrmp::InputError whose message
/// contains `names` (the input's path, or the folder every file it may read lives in). Interrupted
/// (a deadline the target set) is rethrown; anything else is a finding.
template <class Load>
bool loads(Load&& load, const std::string& names) {
  try {
    load();
    return true;
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.find(names) == std::string::npos) {
      fail(std::string(typeid(e).name()) + " does not name " + names + ": " + what);
    }
    if (what.find('\n') != std::string::npos) fail("error message of several lines: " + what);
    return false;
  } catch (const Interrupted&) {
    throw;  // the harness's own deadline: the target decides
  } catch (const std::exception& e) {
    fail(std::string("exception other than InputError/ParseError: ") + typeid(e).name() + ": " +
         e.what());
  } catch (...) {
    fail("exception of a type not derived from std::exception");
  }
}

}  // namespace mrmp::fuzz
