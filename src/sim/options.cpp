#include "flatarm/sim/options.hpp"

#include <cmath>

namespace flatarm::sim {

std::vector<double> sample_times(double t0, double t_end, double rate) {
  std::vector<double> out;
  if (!std::isfinite(t0) || !std::isfinite(t_end) || !(rate > 0) || !std::isfinite(rate) || t_end < t0)
    return out;
  const double n = std::floor((t_end - t0) * rate + 1e-9);
  if (n > 1e8) return out;
  const long count = static_cast<long>(n);
  out.reserve(static_cast<std::size_t>(count) + 1);
  for (long k = 0; k <= count; ++k) out.push_back(std::fmin(t0 + static_cast<double>(k) / rate, t_end));
  return out;
}

}  // namespace flatarm::sim
