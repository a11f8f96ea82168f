#pragma once
/// @file simulate.hpp
/// Reference simulation of the vertical flexible-joint arm with CVODE: gravity, viscous and
/// stick-slip Coulomb friction at the motor, voltage or torque input, plant parameters that
/// may differ from the planner's. Not real-time (allocates, uses std::function).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flatarm/parameters.hpp"
#include "flatarm/status.hpp"
#include "flatarm/sim/input.hpp"
#include "flatarm/sim/options.hpp"
#include "flatarm/sim/state.hpp"

namespace flatarm::sim {

/// The plant at one output time.
struct SimSample {
  double t{};
  PlantState x{};
  double input{};     ///< the input function's value at t (V or N m)
  double torque{};    ///< motor-side torque tau [N m] (equals input for a torque input)
  double friction{};  ///< Coulomb torque acting at the motor [N m] (static friction when stuck)
  FrictionMode mode{FrictionMode::None};
};

struct SimStats {
  long steps{};      ///< CVODE steps, all pieces
  long rhs_evals{};  ///< right-hand side evaluations
  long pieces{};     ///< integrations between breakpoints and switches (CVODE (re)starts)
  int switches{};    ///< friction mode changes
  int sticks{};      ///< times the motor stuck (entered Stuck)
  int slips{};       ///< times the motor started slipping (Slip entered from Stuck or at t0/a reversal)
  double seconds{};  ///< wall-clock time of simulate()
};

enum class ErrorCode {
  InvalidParameter,  ///< a plant parameter fails flatarm::validate()
  InvalidInput,      ///< bad x0, times, options or no input function
  InputNotFinite,    ///< the input function returned NaN or infinity
  InputFailed,       ///< the input function threw
  SolverFailure,     ///< a SUNDIALS call failed; message carries CVODE's text
  TooManySteps,      ///< Options::max_steps reached
  TooManySwitches,   ///< Options::max_switches reached
  OutOfMemory,       ///< an allocation failed (std::bad_alloc), in the simulator or the input
  Stopped,           ///< a SampleStream's sink returned false
};

const char* describe(ErrorCode code) noexcept;

struct SimError {
  ErrorCode code{ErrorCode::SolverFailure};
  std::string message;  ///< what failed, at what time; CVODE's own message when it has one
  int cvode_flag{0};    ///< the SUNDIALS return flag when there is one
  Status param{};       ///< InvalidParameter: the core's Status (result and field)
};

/// The core's vocabulary (status.hpp) for a simulator error.
inline Status to_status(const SimError& e) noexcept {
  switch (e.code) {
    case ErrorCode::InvalidParameter: return e.param;
    case ErrorCode::InvalidInput: return {Result::InvalidInput};
    case ErrorCode::InputNotFinite: return {Result::InputNotFinite};
    case ErrorCode::InputFailed: return {Result::InputFailed};
    case ErrorCode::SolverFailure: return {Result::SolverFailure};
    case ErrorCode::TooManySteps: return {Result::TooManySteps};
    case ErrorCode::TooManySwitches: return {Result::TooManySwitches};
    case ErrorCode::OutOfMemory: return {Result::OutOfMemory};
    case ErrorCode::Stopped: return {Result::Stopped};
  }
  return {Result::SolverFailure};
}

/// Samples at the output times (up to the failure when there is one), statistics, error.
struct Simulation {
  std::vector<SimSample> samples;  ///< empty when the samples went to a SampleStream
  std::uint64_t sample_count{0};   ///< samples produced (kept or streamed)
  std::optional<SimSample> last;   ///< the last sample produced, if any
  SimStats stats;
  std::optional<SimError> error;
  bool ok() const noexcept { return !error.has_value(); }
};

/// Integrates the plant from x0 at t0 to t_end. The input is integrated piecewise between its
/// breakpoints (CVodeSetStopTime + reinit), and evaluated there only as one-sided limits; the
/// friction mode is decided at t0, at each breakpoint and at each CVODE root (stick: the net
/// motor torque tau + Ks alpha leaves [-fc, fc]; slip: theta' returns to zero). Never throws
/// for bad input; returns an error instead.
Simulation simulate(const Parameters<double>& plant, const Input& input, const PlantState& x0, double t0,
                    double t_end, const Options& options = {});

/// Output times given as a function and samples handed over one by one, so that a long run
/// needs memory independent of its number of samples (Options::output_times is ignored).
struct SampleStream {
  std::uint64_t count{0};                     ///< number of output times (0: t0 and t_end)
  std::function<double(std::uint64_t)> time;  ///< k-th output time: ascending, in [t0, t_end]
  /// Each sample in time order; false (or an exception) stops the run with ErrorCode::Stopped.
  std::function<bool(const SimSample&)> sink;
};

/// simulate() with the samples streamed to `stream.sink` instead of kept: the result's
/// `samples` stays empty; `sample_count` and `last` are set. The output times are checked
/// (finite, ascending, inside [t0, t_end]) before anything is integrated.
Simulation simulate(const Parameters<double>& plant, const Input& input, const PlantState& x0, double t0,
                    double t_end, const Options& options, const SampleStream& stream);

}  // namespace flatarm::sim
