// libFuzzer target: the whole command line, flatarm::cli::run(argc, argv, out, err), in-process.
// The input is split at '\n' into at most 24 arguments. Checks: no crash, leak, UB or escaped
// exception; the exit status is 0 or 2, never 1 (internal error); on status 2 nothing was
// written to stdout and there is a message on stderr.
//
// Safety of the fuzzing machine: arguments that could name an output file (-o..., --output...,
// or any short-option cluster containing 'o') or a path ('/') are dropped, so the fuzzer never
// writes files (but for `simulate`'s spool, an anonymous std::tmpfile the system removes); output
// to stdout is counted, not stored, and capped at 1 MiB (a move with 1e8 samples
// would otherwise take minutes per input): past the cap the stream fails like a full disk
// and the run is not judged.

#include <cstdint>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "fuzz_bytes.hpp"
#include "run.hpp"

namespace {

using flatarm::fuzz::fail;

/// Counts what the CLI writes and fails the stream once the cap is passed: the CLI's writer
/// then stops as on a full disk (ends long runs early).
class CountingBuf : public std::streambuf {
 public:
  explicit CountingBuf(std::size_t cap) : cap_(cap) {}
  std::size_t count() const { return count_; }
  bool capped() const { return capped_; }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    return add(1) ? c : traits_type::eof();
  }
  std::streamsize xsputn(const char*, std::streamsize n) override {
    return add(static_cast<std::size_t>(n)) ? n : 0;
  }

 private:
  bool add(std::size_t n) {
    count_ += n;
    if (count_ > cap_) capped_ = true;
    return !capped_;
  }
  std::size_t cap_;
  std::size_t count_{0};
  bool capped_{false};
};

bool unsafe(const std::string& a) {
  if (a.find('/') != std::string::npos) return true;
  if (a.rfind("--o", 0) == 0) return true;  // --output, --o...
  if (a.size() >= 2 && a[0] == '-' && a[1] != '-' && a.find('o') != std::string::npos)
    return true;  // -o, -xo
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"flatarm"};
  std::string cur;
  for (std::size_t i = 0; i < size && args.size() < 25; ++i) {
    if (data[i] == '\n') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(static_cast<char>(data[i]));
    }
  }
  if (args.size() < 25) args.push_back(cur);
  for (const auto& a : args)
    if (unsafe(a)) return 0;
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());

  CountingBuf outbuf(1 << 20);
  std::ostream out(&outbuf);
  std::ostringstream err;
  const int status = flatarm::cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  if (outbuf.capped()) return 0;  // a long but valid output, cut by the cap: nothing to judge
  if (status == 1) {
    std::fprintf(stderr, "stderr: %s\n", err.str().c_str());
    fail("exit status 1 (internal error)");
  }
  if (status != 0 && status != 2) fail("exit status neither 0 nor 2");
  if (status == 2 && outbuf.count() != 0) fail("status 2 but something was written to stdout");
  if (status == 2 && err.str().empty()) fail("status 2 without a message");
  return 0;
}
