#pragma once
/// @file identify.hpp
/// System identification of the single-link arm from one recorded experiment: the excitation
/// to apply, the recording reader and the estimator of Ks, JL, m, Jh, b and fc. Not part of
/// the real-time core: it allocates and runs the CVODE plant.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "flatarm/parameters.hpp"
#include "flatarm/sim/input.hpp"
#include "flatarm/sim/simulate.hpp"

namespace flatarm::identify {

// ---------------------------------------------------------------------------------------------
// Experiment

/// Default length of the excitation [s]. The parameter targets (Ks, JL, m within 1 %; Jh, b,
/// fc within 5 %) hold from 6 s on plants up to 30 % off; the residual vibration of a plan
/// made with the estimate needs fc within about 0.03 %, which improves up to this length
/// (measured, see docs/identify.md).
inline constexpr double kDefaultDuration = 30.0;
inline constexpr double kDefaultRate = 1000.0;

/// The excitation's voltage at time t >= 0 for the nominal parameters and the amplifier's
/// voltage limit vmax (a piecewise-constant pattern; see experiment.cpp for its design).
double experiment_voltage(const Parameters<double>& nominal, double vmax, double t);

/// The excitation sampled at t_k = k / rate for t_k < duration, to be held (zero-order hold)
/// until the next sample. False with a message when the duration or rate is unusable or the
/// amplifier limit is too low to make the motor slip.
bool design_experiment(const Parameters<double>& nominal, double vmax, double duration, double rate,
                       std::vector<double>& t, std::vector<double>& voltage, std::string& error);

// ---------------------------------------------------------------------------------------------
// Recording

/// A recorded experiment, SI units: time, the voltage applied from t_k until t_{k+1}, the
/// motor angle and the joint deflection.
struct Recording {
  std::vector<double> t, voltage, theta, alpha;
  std::size_t size() const noexcept { return t.size(); }
};

/// Largest recording file read [bytes]; a larger (or endless) input is refused.
inline constexpr std::size_t kMaxRecordingBytes = std::size_t(256) << 20;
/// Fewest samples a recording must have.
inline constexpr std::size_t kMinSamples = 200;

/// The columns a CSV must name: a recording's, or an excitation's (t and voltage only; theta
/// and alpha are then left empty).
enum class Columns { Recording, Excitation };

/// Parses CSV text with a header naming at least t, voltage, theta and alpha (any order, other
/// columns ignored; t and voltage only for Columns::Excitation). False with a message naming
/// the problem (line and column).
bool parse_recording(const std::string& text, const std::string& source, Recording& out, std::string& error,
                     Columns columns = Columns::Recording);

/// Reads and parses a file, refusing more than max_bytes (a device or pipe that never ends).
bool read_recording(const std::string& path, Recording& out, std::string& error,
                    std::size_t max_bytes = kMaxRecordingBytes, Columns columns = Columns::Recording);

/// The recording's voltage as a simulator input, held between samples.
sim::Input recorded_voltage(const Recording& r);

// ---------------------------------------------------------------------------------------------
// Estimation

/// The estimated parameters, in this order.
inline constexpr std::array<Field, 6> kEstimated{Field::Ks, Field::JL, Field::m,
                                                 Field::Jh, Field::b,  Field::fc};

struct FitSummary {
  std::size_t samples{};         ///< rows in the recording
  std::size_t edge{};            ///< samples too close to either end for the filter window
  std::size_t link_rows{};       ///< link-equation rows used (every interior sample)
  std::size_t motor_rows{};      ///< motor-equation rows used (motor sliding over the whole window)
  std::size_t motor_stuck{};     ///< interior samples left out of the motor equation: motor at rest nearby
  std::size_t motor_positive{};  ///< motor rows sliding forward
  std::size_t motor_negative{};  ///< motor rows sliding backward
  std::size_t motor_slides{};    ///< whole slides (stick or reversal to the next) added as one row each
  double filter_sigma{};         ///< width of the motor equation's Gaussian filter [s]
  double filter_sigma_link{};    ///< width of the link equation's filter [s]
  double motor_rms{};            ///< RMS residual of the filtered motor equation [N m]
  double link_rms{};             ///< RMS residual of the filtered link equation [N m]
  double motor_scale{};          ///< RMS of the filtered motor torque G V, for comparison [N m]
  double link_scale{};           ///< RMS of the filtered spring torque Ks alpha [N m]
  double condition{};            ///< condition number of the column-scaled motor regressor
  double condition_link{};       ///< the same for the link regressor
  double theta_rms{};            ///< RMS of measured - re-simulated theta [rad] (0 if not simulated)
  double alpha_rms{};            ///< RMS of measured - re-simulated alpha [rad]
  int iv_passes{};               ///< instrumental-variable passes done (each simulates once)
  double seconds{};              ///< wall-clock time of the estimate
};

struct Estimate {
  Parameters<double> params;          ///< the nominal parameters with the estimated fields replaced
  std::array<double, 6> value{};      ///< in kEstimated order
  std::array<double, 6> std_error{};  ///< standard errors, same order
  FitSummary fit;
};

/// Estimates kEstimated from a recording; every other field is kept from `nominal` (h too:
/// the data fix only m h). False with a message when the data cannot determine a parameter
/// (the motor never slid, the link never moved, ...).
bool estimate(const Recording& r, const Parameters<double>& nominal, Estimate& out, std::string& error);

/// The plant driven by the recording's voltage from its first sample (motor and link at the
/// recorded angles, rates estimated from the first samples), reported at the recorded times.
sim::Simulation resimulate(const Recording& r, const Parameters<double>& p);

}  // namespace flatarm::identify
