#pragma once
// In-process runs of the `flatarm` command line and CSV parsing for the CLI tests.

#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run.hpp"

namespace flatarm::test {

struct CliResult {
  int status;
  std::string out;
  std::string err;
};

/// Runs `flatarm args...` in-process with string streams.
inline CliResult run_cli(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"flatarm"};
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int status = cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {status, out.str(), err.str()};
}

inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (true) {
    const auto pos = s.find(sep, start);
    parts.push_back(s.substr(start, pos - start));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return parts;
}

/// CSV text into its header and rows of numbers (strictly parsed; a bad field fails the test).
template <class Scalar>
struct Csv {
  std::string header;
  std::vector<std::vector<Scalar>> rows;
};

template <class Scalar>
Csv<Scalar> parse_csv(const std::string& text) {
  Csv<Scalar> csv;
  std::vector<std::string> lines = split(text, '\n');
  EXPECT_FALSE(lines.empty());
  EXPECT_EQ(lines.back(), "") << "CSV must end with a newline";
  lines.pop_back();
  if (lines.empty()) return csv;
  csv.header = lines.front();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<Scalar> row;
    for (const auto& f : split(lines[i], ',')) {
      Scalar v{};
      const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
      EXPECT_TRUE(r.ec == std::errc{} && r.ptr == f.data() + f.size()) << "bad field '" << f << "'";
      row.push_back(v);
    }
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

/// Bitwise equality (distinguishes -0 from 0, as round-trip output must).
template <class Scalar>
bool same_bits(Scalar a, Scalar b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// A fresh, empty directory for one test.
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("flatarm_cli_" + std::string(info->test_suite_name()) + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

inline std::size_t entries_in(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace flatarm::test
