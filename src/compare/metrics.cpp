#include "metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flatarm::compare {

Metrics measure(const Trace& tr, double move_time, double y2, double band, double hold) {
  Metrics m{0.0, 0.0, 0.0, 0.0, -1.0, 0.0, move_time};
  double sq = 0.0;
  std::size_t n_move = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  double last_out = 0.0;  // last time |y - y2| > band
  bool ever_out = false;
  // A tiny slack so that a sample that lands on move_time counts as part of the move.
  const double t_end_move = move_time + 1e-12;
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    const double t = tr.t[i], y = tr.y[i];
    m.peak_voltage = std::max(m.peak_voltage, std::fabs(tr.V[i]));
    if (t <= t_end_move) {
      const double e = y - tr.y_ref[i];
      m.max_error = std::max(m.max_error, std::fabs(e));
      sq += e * e;
      ++n_move;
    } else {
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    if (!(std::fabs(y - y2) <= band)) {
      last_out = t;
      ever_out = true;
    }
  }
  m.rms_error = n_move ? std::sqrt(sq / double(n_move)) : 0.0;
  if (hi >= lo) {
    m.residual = 0.5 * (hi - lo);
    m.offset = std::fabs(0.5 * (hi + lo) - y2);
  }
  const bool settled = tr.t.empty() || !ever_out || last_out <= tr.t.back() - hold;
  if (settled) m.settling = ever_out ? last_out : 0.0;
  return m;
}

}  // namespace flatarm::compare
