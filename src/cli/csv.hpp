#pragma once
/// @file csv.hpp
/// Fast CSV: numbers in shortest round-trip form (std::to_chars), so double output reads back
/// to the same bits and float output to the same float. Rows are formatted into memory
/// (CsvBuffer) and handed to an Output in large blocks; write_rows() formats blocks of rows
/// on several threads (to_chars is most of the cost) and writes them in order.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <future>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "output_file.hpp"

namespace flatarm::cli {

/// Shortest round-trip text of a number ("0.06", "-9.81", "1e-05").
std::string format_number(double v);
std::string format_number(float v);

/// A growing in-memory block of CSV text.
class CsvBuffer {
 public:
  /// Longest field to_chars can produce for a double ("-2.2250738585072014e-308" is 24).
  static constexpr std::size_t kMaxField = 32;

  explicit CsvBuffer(std::size_t reserve_bytes = std::size_t(1) << 20) { grow(reserve_bytes); }

  /// Appends one field; separators are added here.
  template <class Scalar>
  void field(Scalar v) {
    if (static_cast<std::size_t>(end_ - pos_) < kMaxField + 2) grow(2 * buffer_.size());
    if (!first_) *pos_++ = ',';
    first_ = false;
    pos_ = std::to_chars(pos_, end_, v).ptr;
  }

  /// Ends the current row.
  void end_row() {
    if (pos_ == end_) grow(2 * buffer_.size());
    *pos_++ = '\n';
    first_ = true;
  }

  /// Appends a whole line (e.g. the header) and ends it.
  void line(std::string_view text);

  std::size_t size() const noexcept { return static_cast<std::size_t>(pos_ - buffer_.data()); }
  void clear() noexcept {
    pos_ = buffer_.data();
    first_ = true;
  }

  /// Writes the text to `out` and clears; false after any write failure.
  bool write_to(Output& out) noexcept;

 private:
  void grow(std::size_t bytes);

  std::vector<char> buffer_;
  char* pos_{nullptr};
  char* end_{nullptr};
  bool first_{true};
};

/// Number of formatting threads write_rows uses (hardware threads, at most 4).
unsigned csv_threads() noexcept;

/// Writes `header` and then rows 0..count-1 to `out`, in order; `row(buffer, k)` appends row k
/// (fields and end_row). Blocks of rows are formatted on up to `max_threads` threads
/// (0: csv_threads()), so `row` must then be safe to call concurrently for different k; with
/// max_threads = 1 it is called for k = 0, 1, ... in order on this thread (for stateful rows,
/// e.g. a simulation). While one round of blocks is formatted, the previous one is written.
/// Returns false after a write failure (stopping early).
template <class RowFn>
bool write_rows(Output& out, std::string_view header, std::uint64_t count, RowFn row,
                unsigned max_threads = 0) {
  constexpr std::uint64_t kBlockRows = 8192;
  const std::uint64_t blocks = (count + kBlockRows - 1) / kBlockRows;
  const unsigned wanted = max_threads == 0 ? csv_threads() : max_threads;
  const unsigned threads = blocks < 2 ? 1u : wanted;
  auto format_block = [&](CsvBuffer& buf, std::uint64_t block) {
    const std::uint64_t first = block * kBlockRows;
    const std::uint64_t last = first + kBlockRows < count ? first + kBlockRows : count;
    for (std::uint64_t k = first; k < last; ++k) row(buf, k);
  };
  auto write_all = [&out](std::vector<CsvBuffer>& bufs) {
    for (auto& b : bufs)
      if (!b.write_to(out)) return false;
    return true;
  };
  // Two sets of buffers: one being formatted, the other being written.
  std::vector<CsvBuffer> formatting(threads), writing(threads);
  formatting[0].line(header);
  std::future<bool> writer;
  for (std::uint64_t first = 0; first < blocks; first += threads) {
    std::vector<std::future<void>> helpers;
    for (unsigned i = 1; i < threads && first + i < blocks; ++i)
      helpers.push_back(std::async(std::launch::async, format_block, std::ref(formatting[i]), first + i));
    format_block(formatting[0], first);
    for (auto& h : helpers) h.get();
    if (writer.valid() && !writer.get()) return false;
    std::swap(formatting, writing);
    if (threads == 1) {
      if (!write_all(writing)) return false;
    } else {
      writer = std::async(std::launch::async, write_all, std::ref(writing));
    }
  }
  if (writer.valid() && !writer.get()) return false;
  return write_all(formatting);  // the header alone when count == 0
}

}  // namespace flatarm::cli
