#include "text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace flatarm::cli {

bool read_text_file(const std::string& path, const char* option, std::string& text, std::string& error) {
  const std::string shown = std::string(option) + ": '" + shown_text(path, 200) + "': ";
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = shown + "cannot read: " + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    error = shown + (S_ISDIR(st.st_mode) ? std::string("is a directory") : std::strerror(errno));
    ::close(fd);
    return false;
  }
  // Read at most cap + 1 bytes whatever the file claims: /dev/zero and FIFOs have no size.
  std::string buf(kMaxTextFileBytes + 1, '\0');
  std::size_t got = 0;
  while (got < buf.size()) {
    const ssize_t n = ::read(fd, &buf[got], buf.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = shown + "cannot read: " + std::strerror(errno);
      ::close(fd);
      return false;
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (got > kMaxTextFileBytes) {
    error = shown + "is larger than 1 MiB (not a text file of via points?)";
    return false;
  }
  buf.resize(got);
  if (const auto nul = buf.find('\0'); nul != std::string::npos) {
    error = shown + "is binary (a NUL byte at offset " + std::to_string(nul) + ")";
    return false;
  }
  if (buf.compare(0, 3, "\xEF\xBB\xBF") == 0) buf.erase(0, 3);  // as TOML (--params) allows
  text = std::move(buf);
  return true;
}

std::string shown_text(std::string_view text, std::size_t max_bytes) {
  std::string s;
  const std::size_t n = text.size() < max_bytes ? text.size() : max_bytes;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      s += static_cast<char>(c);
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      s += hex;
    }
  }
  if (n < text.size()) s += "... (" + std::to_string(text.size()) + " bytes)";
  return s;
}

}  // namespace flatarm::cli
