#include "output_file.hpp"

#include <CLI/CLI.hpp>

#include <fcntl.h>
#include <climits>
#include <csignal>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>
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

/// realpath(3) as a string; empty when it fails (errno set).
std::string real_path(const std::string& path) {
  char* r = ::realpath(path.c_str(), nullptr);
  if (r == nullptr) return {};
  std::string s(r);
  std::free(r);  // NOLINT(cppcoreguidelines-no-malloc): realpath(3) returns malloc()ed memory
  return s;
}

// --- Temporaries to remove when the process is interrupted --------------------------------
// The handler may only make async-signal-safe calls: it unlinks paths from a fixed table
// (no allocation, no locks), restores the default action and re-raises the signal, so the
// process still ends "killed by SIGINT" for its parent (a shell sees 130, not 0 or 1).

constexpr int kSlots = 16;  // outputs open at once: compare has 4
char g_temp_paths[kSlots][PATH_MAX];
std::atomic<bool> g_temp_used[kSlots];
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler reads these");
constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_temporaries_and_reraise(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (g_temp_used[i].load()) ::unlink(g_temp_paths[i]);
  // SA_RESETHAND restored the default action; the signal is blocked until we return, and
  // then ends the process as it would have without us.
  ::raise(sig);
}

void install_cleanup_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : kCleanupSignals) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0) continue;
      if (old.sa_handler == SIG_IGN) continue;  // nohup: stay immune
      if (old.sa_handler != SIG_DFL) continue;  // an embedding program's own handler wins
      struct sigaction sa {};
      sa.sa_handler = remove_temporaries_and_reraise;
      sigemptyset(&sa.sa_mask);
      sa.sa_flags = SA_RESETHAND;
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

std::mutex g_slot_mutex;  // between threads; the handler only reads

int register_temporary(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  install_cleanup_handlers();
  std::lock_guard<std::mutex> lock(g_slot_mutex);
  for (int i = 0; i < kSlots; ++i)
    if (!g_temp_used[i].load()) {
      std::memcpy(g_temp_paths[i], path.c_str(), path.size() + 1);
      g_temp_used[i].store(true);  // after the path is complete
      return i;
    }
  return -1;  // no room: the destructor still removes it on a normal exit
}

void unregister_temporary(int slot) {
  if (slot < 0) return;
  std::lock_guard<std::mutex> lock(g_slot_mutex);
  g_temp_used[slot].store(false);
}

}  // namespace

const CLI::Validator& non_empty_path() {
  static const CLI::Validator check(
      [](const std::string& s) { return s.empty() ? std::string("the path is empty") : std::string(); }, "");
  return check;
}

void add_output_option(CLI::App& app, std::string& path) {
  app.add_option("--output,-o", path, "write to FILE (atomically) instead of stdout; - is stdout")
      ->type_name("FILE")
      ->check(non_empty_path());
}

bool same_output_file(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty() || a == "-" || b == "-") return false;
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  // At least one does not exist yet: compare where they would be created.
  auto where = [](const std::string& p) {
    const std::string dir = real_path(dir_of(p));
    return dir.empty() ? p : dir + "/" + base_of(p);
  };
  return where(a) == where(b);
}

void ignore_file_size_signal() noexcept { ::signal(SIGXFSZ, SIG_IGN); }

Output::~Output() {
  if (file_ != nullptr) std::fclose(file_);
  if (spool_ != nullptr) std::fclose(spool_);
  if (!committed_) drop_temporary();
}

void Output::drop_temporary() noexcept {
  unregister_temporary(slot_);
  slot_ = -1;
  if (!temp_path_.empty()) ::unlink(temp_path_.c_str());
  temp_path_.clear();
}

bool Output::open_file(const std::string& path, const char* option, std::string& error) {
  if (path.empty() || path == "-") return true;
  option_ = option;
  const std::string shown = std::string(option) + " '" + path + "': ";
  std::string target = path;
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    // Write through: replace the file the link points to and keep the link, as a plain
    // `> link` would. A dangling link is refused rather than guessed at.
    target = real_path(path);
    if (target.empty()) {
      error = shown + "is a symbolic link that does not lead to a file (" + std::strerror(errno) + ")";
      return false;
    }
  }
  mode_t mode = default_mode();
  if (::stat(target.c_str(), &st) == 0) {
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      // /dev/null, /dev/stdout, a pipe: nothing to replace, so write to it directly.
      file_ = std::fopen(target.c_str(), "wb");
      if (file_ == nullptr) {
        error = shown + std::strerror(errno);
        return false;
      }
      path_ = path;
      target_ = target;
      return true;
    }
    if (!S_ISREG(st.st_mode)) {
      error = shown + "exists and is neither a regular file nor a device or pipe";
      return false;
    }
    mode = st.st_mode & 07777;  // replacing a file keeps its permissions
  }
  if (base_of(target).empty()) {
    error = shown + "is a directory";
    return false;
  }
  // A short name, whatever the target's: a target name near NAME_MAX must still work.
  std::string tmpl = dir_of(target) + "/.flatarm-XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) {
    error = shown + "cannot write in '" + dir_of(target) + "': " + std::strerror(errno);
    return false;
  }
  temp_path_ = buf.data();
  slot_ = register_temporary(temp_path_);
  ::fchmod(fd, mode);
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    error = shown + std::strerror(errno);
    ::close(fd);
    drop_temporary();
    return false;
  }
  path_ = path;
  target_ = target;
  return true;
}

bool Output::spool_stdout(std::string& error) {
  if (file_ != nullptr || spool_ != nullptr) return true;
  spool_ = std::tmpfile();
  if (spool_ == nullptr) {
    error = std::string("cannot create a temporary file to hold the output: ") + std::strerror(errno);
    return false;
  }
  return true;
}

bool Output::write(const char* data, std::size_t size) noexcept {
  if (!ok_ || size == 0) return ok_;
  if (file_ != nullptr || spool_ != nullptr) {
    std::FILE* f = file_ != nullptr ? file_ : spool_;
    if (std::fwrite(data, 1, size, f) != size) {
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
  if (spool_ != nullptr) {
    if (ok_ && (std::fflush(spool_) != 0 || std::fseek(spool_, 0, SEEK_SET) != 0)) {
      errno_ = errno;
      ok_ = false;
    }
    std::vector<char> chunk(std::size_t(1) << 20);
    while (ok_) {
      const std::size_t n = std::fread(chunk.data(), 1, chunk.size(), spool_);
      if (n > 0) stream_->write(chunk.data(), static_cast<std::streamsize>(n));
      if (!*stream_) ok_ = false;
      if (n < chunk.size()) break;
    }
    if (ok_ && std::ferror(spool_)) ok_ = false;
    std::fclose(spool_);
    spool_ = nullptr;
    if (!ok_) {
      error = "cannot write to standard output" +
              (errno_ != 0 ? std::string(" (temporary file: ") + std::strerror(errno_) + ")" : std::string());
      return false;
    }
  }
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
  if (ok_ && !temp_path_.empty() && std::rename(temp_path_.c_str(), target_.c_str()) != 0) fail();
  if (!ok_) {
    drop_temporary();
    error =
        std::string(option_) + " '" + path_ + "': write failed: " + std::strerror(errno_ != 0 ? errno_ : EIO);
    return false;
  }
  unregister_temporary(slot_);
  slot_ = -1;
  committed_ = true;
  return true;
}

}  // namespace flatarm::cli
