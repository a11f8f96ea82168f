#pragma once
/// @file metrics.hpp
/// What the study measures on one simulated run.

#include <vector>

namespace flatarm::compare {

/// A run sampled on a uniform grid: time, flat output y = theta + alpha, the strategy's
/// reference for y, and the applied voltage.
struct Trace {
  std::vector<double> t, y, y_ref, V;
};

struct Metrics {
  double max_error;     ///< max |y - y_ref| over [0, move_time] [rad]
  double rms_error;     ///< RMS of y - y_ref over [0, move_time] [rad]
  double residual;      ///< half peak-to-peak of y over (move_time, move_time + window] [rad]
  double offset;        ///< |mid-range of y - y2| over the same window: static error [rad]
  double settling;      ///< time from 0 after which |y - y2| <= band to the end; -1 if it is
                        ///< not inside for at least the run's last `hold` seconds (never settles)
  double peak_voltage;  ///< max |V| over the whole run [V]
  double move_time;     ///< the commanded motion's length (the move plus the shaper) [s]
};

/// Metrics of a trace whose commanded motion ends at move_time, with target y2; the
/// residual window is everything after move_time (the caller simulates window seconds more).
/// The link mode is undamped once the motor sticks, so a trace that is inside the band only
/// for a moment at the end has not settled: it must stay inside for the last `hold` seconds
/// (1 s: about three periods of the Table 1 link mode).
Metrics measure(const Trace& tr, double move_time, double y2, double band = 1e-4, double hold = 1.0);

}  // namespace flatarm::compare
