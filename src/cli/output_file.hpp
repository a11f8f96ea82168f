#pragma once
/// @file output_file.hpp
/// Where a command's bytes go: the caller's stream (stdout), or a file that is replaced
/// atomically. A file is written to a temporary next to it and renamed over it only on
/// commit(), so a failed run never creates, truncates or half-writes the target. A device or
/// pipe (/dev/null, /dev/stdout) is written directly. The path "-" means stdout. A symbolic
/// link is written through: its target is replaced, the link stays (docs/hardening.md).
/// The temporary is also removed when the process is killed by SIGINT, SIGTERM or SIGHUP.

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

/// Adds "--output,-o FILE" (non-empty) bound to `path`; empty `path` or "-" means stdout.
void add_output_option(CLI::App& app, std::string& path);

/// True when `a` and `b` (output paths, existing or not) name the same file: the same inode,
/// or the same place after resolving symbolic links and "." / ".." in the directory. "-" is
/// no file.
bool same_output_file(const std::string& a, const std::string& b);

/// Makes SIGXFSZ ignored, so that writing past a file-size limit (ulimit -f) fails with
/// EFBIG and is reported, instead of killing the process without a word. Called by main().
void ignore_file_size_signal() noexcept;

class Output {
 public:
  /// Writes to `stream`.
  explicit Output(std::ostream& stream) noexcept : stream_(&stream) {}
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;
  /// Removes the temporary file unless commit() succeeded.
  ~Output();

  /// Prepares `path`: creates the temporary file now, so an unwritable directory or a path
  /// that is a directory is reported before anything is computed. Empty path or "-": stdout
  /// stays. Returns false with a message naming `option` (e.g. "--output").
  bool open_file(const std::string& path, const char* option, std::string& error);

  /// For output that is produced while a computation may still fail (a streamed simulation):
  /// bytes for stdout are held in an anonymous temporary file (std::tmpfile: removed by the
  /// system however the process ends) and copied to the stream by commit(), so a failure
  /// leaves stdout empty without holding the output in memory. No effect for a file.
  /// False when no temporary file can be made.
  bool spool_stdout(std::string& error);

  /// Appends bytes; false (and stays false) after any failure.
  bool write(const char* data, std::size_t size) noexcept;

  /// Flushes and, for a file, closes and renames it into place. On failure (a full disk,
  /// a file-size limit, a failing stdout) the message names the option and the system's
  /// reason, and the temporary is removed; commands exit with status 1 then.
  bool commit(std::string& error);

  bool ok() const noexcept { return ok_; }
  bool is_file() const noexcept { return file_ != nullptr; }

 private:
  void drop_temporary() noexcept;

  std::ostream* stream_;
  std::FILE* file_{nullptr};
  std::FILE* spool_{nullptr};  ///< see spool_stdout()
  std::string path_;           ///< as the user wrote it (for messages)
  std::string target_;         ///< what is replaced: path_, or the file a symbolic link points to
  std::string temp_path_;
  const char* option_{""};
  int slot_{-1};  ///< the temporary's entry in the signal handler's list, -1: none
  int errno_{0};
  bool ok_{true};
  bool committed_{false};
};

}  // namespace flatarm::cli
