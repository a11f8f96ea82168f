// Reading a recorded experiment (CSV) and turning its voltage back into a simulator input.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "identify.hpp"

namespace flatarm::identify {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

enum class Cell { Ok, NotNumber, NotFinite };

Cell parse_cell(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return Cell::NotNumber;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec == std::errc::result_out_of_range) return Cell::NotFinite;
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return Cell::NotNumber;
  return std::isfinite(v) ? Cell::Ok : Cell::NotFinite;
}

}  // namespace

bool parse_recording(const std::string& text, const std::string& source, Recording& out, std::string& error,
                     Columns columns) {
  out = {};
  static constexpr const char* kNames[4] = {"t", "voltage", "theta", "alpha"};
  const int n_columns = columns == Columns::Recording ? 4 : 2;
  const std::string expected = columns == Columns::Recording ? "t,voltage,theta,alpha" : "t,voltage";
  std::size_t pos = 0, line_no = 0;
  auto next_line = [&](std::string_view& line) {
    if (pos >= text.size()) return false;
    const std::size_t nl = text.find('\n', pos);
    const std::size_t end = nl == std::string::npos ? text.size() : nl;
    line = std::string_view(text).substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    return true;
  };
  std::string_view line;
  if (!next_line(line) || trim(line).empty()) {
    error = source + ": empty file: expected a header naming " + expected;
    return false;
  }
  const std::vector<std::string_view> header = split(line);
  long column[4] = {-1, -1, -1, -1};
  for (std::size_t c = 0; c < header.size(); ++c)
    for (int k = 0; k < n_columns; ++k)
      if (header[c] == kNames[k]) {
        if (column[k] >= 0) {
          error = source + ":1: duplicate column '" + kNames[k] + "' (columns " +
                  std::to_string(column[k] + 1) + " and " + std::to_string(c + 1) + ")";
          return false;
        }
        column[k] = static_cast<long>(c);
      }
  for (int k = 0; k < n_columns; ++k)
    if (column[k] < 0) {
      error = source + ":1: missing column '" + kNames[k] + "' (the header must name ";
      error += expected;
      error += ')';
      return false;
    }
  std::vector<double>* dest[4] = {&out.t, &out.voltage, &out.theta, &out.alpha};
  const std::size_t guess = std::count(text.begin(), text.end(), '\n');
  for (int k = 0; k < n_columns; ++k) dest[k]->reserve(guess);
  while (next_line(line)) {
    if (trim(line).empty()) continue;  // blank lines (e.g. a trailing one) are skipped
    const std::vector<std::string_view> cells = split(line);
    if (cells.size() != header.size()) {
      error = source + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
              " fields, the header has " + std::to_string(header.size());
      return false;
    }
    for (int k = 0; k < n_columns; ++k) {
      double v = 0;
      const std::string_view cell = cells[static_cast<std::size_t>(column[k])];
      const Cell c = parse_cell(cell, v);
      if (c != Cell::Ok) {
        error = source + ":" + std::to_string(line_no) + ": column " + kNames[k] + ": '" + std::string(cell) +
                "' " +
                (c == Cell::NotNumber ? "is not a number" : "is not finite (NaN and infinity are not data)");
        return false;
      }
      dest[k]->push_back(v);
    }
    const std::size_t n = out.t.size();
    if (n >= 2 && !(out.t[n - 1] > out.t[n - 2])) {
      error = source + ":" + std::to_string(line_no) +
              ": t = " + std::string(cells[static_cast<std::size_t>(column[0])]) +
              " does not increase (previous t = " + std::to_string(out.t[n - 2]) +
              "); t must be strictly increasing";
      return false;
    }
  }
  if (out.size() < kMinSamples) {
    error = source + ": " + std::to_string(out.size()) + " samples; identification needs at least " +
            std::to_string(kMinSamples);
    return false;
  }
  return true;
}

bool read_recording(const std::string& path, Recording& out, std::string& error, std::size_t max_bytes,
                    Columns columns) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) {
    error = path + ": cannot open for reading";
    return false;
  }
  std::string text;
  char buf[1 << 16];
  while (true) {
    const std::size_t got = std::fread(buf, 1, sizeof buf, f.get());
    if (got == 0) break;
    if (text.size() + got > max_bytes) {
      error = path + ": larger than " + std::to_string(max_bytes) + " bytes (" +
              std::to_string(max_bytes >> 20) + " MiB, about " + std::to_string(max_bytes / 64) +
              " samples); refusing to read further";
      return false;
    }
    text.append(buf, got);
  }
  if (std::ferror(f.get())) {
    error = path + ": read error";
    return false;
  }
  return parse_recording(text, path, out, error, columns);
}

sim::Input recorded_voltage(const Recording& r) {
  // Runs of equal samples are one piece: a bang-bang excitation restarts CVODE only at its jumps.
  std::vector<double> times, values;
  for (std::size_t k = 0; k < r.size(); ++k)
    if (k == 0 || r.voltage[k] != r.voltage[k - 1]) {
      times.push_back(r.t[k]);
      values.push_back(r.voltage[k]);
    }
  sim::Input in;
  in.kind = sim::InputKind::Voltage;
  in.breakpoints.assign(times.begin() + 1, times.end());
  auto t = std::make_shared<const std::vector<double>>(std::move(times));
  auto v = std::make_shared<const std::vector<double>>(std::move(values));
  in.value = [t, v](double time) {
    const auto it = std::upper_bound(t->begin(), t->end(), time);
    return (*v)[it == t->begin() ? 0 : static_cast<std::size_t>(it - t->begin()) - 1];
  };
  return in;
}

}  // namespace flatarm::identify
