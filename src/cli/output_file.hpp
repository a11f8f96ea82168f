#pragma once
/// @file output_file.hpp
/// Where a command's bytes go: the caller's stream (stdout), or a file that is replaced
/// atomically. A file is written to a temporary next to it and renamed over it only on
/// commit(), so a failed run never creates, truncates or half-writes the target. A device or
/// pipe (/dev/null, /dev/stdout) is written directly.

#include <cstddef>
#include <cstdio>
#include <ostream>
#include <string>

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace flatarm::cli {

/// CLI11 check for FILE options: a given but empty path is an error, not "no file".
const CLI::Validator& non_empty_path();

/// Adds "--output,-o FILE" (non-empty) bound to `path`; empty `path` means stdout.
void add_output_option(CLI::App& app, std::string& path);

class Output {
 public:
  /// Writes to `stream`.
  explicit Output(std::ostream& stream) noexcept : stream_(&stream) {}
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;
  /// Removes the temporary file unless commit() succeeded.
  ~Output();

  /// Prepares `path`: creates the temporary file now, so an unwritable directory or a path
  /// that is a directory is reported before anything is computed. Empty path: stdout stays.
  /// Returns false with a message naming `option` (e.g. "--output").
  bool open_file(const std::string& path, const char* option, std::string& error);

  /// Appends bytes; false (and stays false) after any failure.
  bool write(const char* data, std::size_t size) noexcept;

  /// Flushes and, for a file, syncs, closes and renames it into place.
  bool commit(std::string& error);

  bool ok() const noexcept { return ok_; }
  bool is_file() const noexcept { return file_ != nullptr; }

 private:
  std::ostream* stream_;
  std::FILE* file_{nullptr};
  std::string path_;
  std::string temp_path_;
  const char* option_{""};
  int errno_{0};
  bool ok_{true};
  bool committed_{false};
};

}  // namespace flatarm::cli
