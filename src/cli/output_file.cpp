#include "output_file.hpp"

#include <CLI/CLI.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace flatarm::cli {

namespace {

std::string dir_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string base_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// The mode a newly created file would get (0666 minus the umask); mkstemp uses 0600.
mode_t default_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

const CLI::Validator& non_empty_path() {
  static const CLI::Validator check(
      [](const std::string& s) { return s.empty() ? std::string("the path is empty") : std::string(); }, "");
  return check;
}

void add_output_option(CLI::App& app, std::string& path) {
  app.add_option("--output,-o", path, "write to FILE (atomically) instead of stdout")
      ->type_name("FILE")
      ->check(non_empty_path());
}

Output::~Output() {
  if (file_ != nullptr) std::fclose(file_);
  if (!temp_path_.empty() && !committed_) ::unlink(temp_path_.c_str());
}

bool Output::open_file(const std::string& path, const char* option, std::string& error) {
  if (path.empty()) return true;
  option_ = option;
  const std::string shown = std::string(option) + " '" + path + "': ";
  struct stat st {};
  mode_t mode = default_mode();
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      // /dev/null, /dev/stdout, a pipe: nothing to replace, so write to it directly.
      file_ = std::fopen(path.c_str(), "wb");
      if (file_ == nullptr) {
        error = shown + std::strerror(errno);
        return false;
      }
      path_ = path;
      return true;
    }
    if (!S_ISREG(st.st_mode)) {
      error = shown + "exists and is neither a regular file nor a device or pipe";
      return false;
    }
    mode = st.st_mode & 07777;  // replacing a file keeps its permissions
  }
  if (base_of(path).empty()) {
    error = shown + "is a directory";
    return false;
  }
  std::string tmpl = dir_of(path) + "/." + base_of(path) + ".tmp.XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) {
    error = shown + "cannot write in '" + dir_of(path) + "': " + std::strerror(errno);
    return false;
  }
  temp_path_ = buf.data();
  ::fchmod(fd, mode);
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    error = shown + std::strerror(errno);
    ::close(fd);
    return false;
  }
  path_ = path;
  return true;
}

bool Output::write(const char* data, std::size_t size) noexcept {
  if (!ok_ || size == 0) return ok_;
  if (file_ != nullptr) {
    if (std::fwrite(data, 1, size, file_) != size) {
      errno_ = errno;
      ok_ = false;
    }
  } else {
    stream_->write(data, static_cast<std::streamsize>(size));
    if (!*stream_) ok_ = false;
  }
  return ok_;
}

bool Output::commit(std::string& error) {
  if (file_ == nullptr) {
    if (ok_) stream_->flush();
    if (!ok_ || !*stream_) {
      error = "cannot write to standard output";
      ok_ = false;
    }
    return ok_;
  }
  auto fail = [this] {
    if (ok_) errno_ = errno;
    ok_ = false;
  };
  // No fsync: the rename protects against failed runs, not against power loss, and syncing
  // hundreds of megabytes would dominate the run time.
  if (std::fflush(file_) != 0) fail();
  if (std::fclose(file_) != 0) fail();
  file_ = nullptr;
  if (ok_ && !temp_path_.empty() && std::rename(temp_path_.c_str(), path_.c_str()) != 0) fail();
  if (!ok_) {
    error =
        std::string(option_) + " '" + path_ + "': write failed: " + std::strerror(errno_ != 0 ? errno_ : EIO);
    return false;
  }
  committed_ = true;
  return true;
}

}  // namespace flatarm::cli
