// libFuzzer target: the TOML parameter loader and --set KEY=VALUE of the CLI.
// Checks: no crash, leak or UB on any text; a refusal always comes with a message; what loads
// writes back (dump_toml) and reloads to the same bits; the validation message never crashes.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "flatarm/parameters.hpp"
#include "fuzz_bytes.hpp"
#include "params_io.hpp"

namespace {

using flatarm::fuzz::fail;

bool same(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

void check_round_trip(const flatarm::ParameterSet<double>& p) {
  std::string error;
  flatarm::ParameterSet<double> back{};
  const std::string dumped = flatarm::cli::dump_toml(p);
  if (!flatarm::cli::load_toml(dumped, "dump", back, error)) fail("dump_toml output does not load back");
  for (const auto& info : flatarm::kFields)
    if (!same(flatarm::field_value(p, info.field), flatarm::field_value(back, info.field)))
      fail("dump_toml -> load_toml changed a value");
  (void)flatarm::cli::check_parameters(p);
  (void)flatarm::cli::check_parameters(p.arm.cast<float>());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  flatarm::ParameterSet<double> p{};
  std::string error;
  bool ok = false;
  if (data[0] % 4 == 0) {
    ok = flatarm::cli::apply_set(text, p, error);
    if (ok &&
        !std::isfinite(flatarm::field_value(p, flatarm::field_from_name(text.substr(0, text.find('='))))))
      fail("--set accepted a non-finite value");
  } else {
    ok = flatarm::cli::load_toml(text, "fuzz.toml", p, error);
  }
  if (!ok && error.empty()) fail("refused without a message");
  if (ok && !error.empty()) fail("accepted with a message");
  if (ok) check_round_trip(p);
  return 0;
}
