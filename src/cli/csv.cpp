#include "csv.hpp"

#include <algorithm>

namespace flatarm::cli {

namespace {
template <class Scalar>
std::string shortest(Scalar v) {
  char buf[CsvBuffer::kMaxField];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
}  // namespace

std::string format_number(double v) { return shortest(v); }
std::string format_number(float v) { return shortest(v); }

void CsvBuffer::grow(std::size_t bytes) {
  const std::size_t used = size();
  buffer_.resize(std::max(bytes, 4 * kMaxField));
  pos_ = buffer_.data() + used;
  end_ = buffer_.data() + buffer_.size();
}

void CsvBuffer::line(std::string_view text) {
  if (static_cast<std::size_t>(end_ - pos_) < text.size() + 1) grow(2 * (size() + text.size() + 1));
  pos_ = std::copy(text.begin(), text.end(), pos_);
  *pos_++ = '\n';
  first_ = true;
}

bool CsvBuffer::write_to(Output& out) noexcept {
  const bool ok = out.write(buffer_.data(), size());
  clear();
  return ok;
}

unsigned csv_threads() noexcept {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1u : std::min(n, 4u);
}

}  // namespace flatarm::cli
