// `flatarm identify`: the excitation to record (--experiment), its recording on the simulated
// plant (--record), or the arm's Ks, JL, m, Jh, b and fc estimated from a recording of it,
// written as a parameter file for --params.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <cerrno>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "command.hpp"
#include "csv.hpp"
#include "encoder_options.hpp"
#include "flatarm/sim/sampled.hpp"
#include "identify.hpp"
#include "number.hpp"
#include "output_file.hpp"
#include "params_io.hpp"
#include "run.hpp"

namespace flatarm::cli {

namespace {

struct IdentifyCommand {
  std::string data;
  bool experiment{false};
  std::string record;  ///< --record EXPERIMENT.csv: simulate the recording of an excitation
  ParamSource plant;   ///< --plant-params, --plant-set: the simulated arm (over --params/--set)
  std::string encoder_counts;
  std::string noise;
  std::string seed;
  std::string duration;
  std::string rate;
  ParamSource source;
  std::string output;
  std::string plot;
};

std::string g(double v, int prec = 4) {
  std::ostringstream os;
  os.precision(prec);
  os << v;
  return os.str();
}

int fail(std::ostream& err, const std::string& message, int code = kExitUsage) {
  err << "flatarm identify: " << message << "\n";
  return code;
}

int run_experiment(const IdentifyCommand& cmd, const ParameterSet<double>& ps, std::ostream& out,
                   std::ostream& err) {
  double duration = identify::kDefaultDuration, rate = identify::kDefaultRate;
  if (!cmd.duration.empty() && !parse_finite(cmd.duration, duration))
    return fail(err, "--duration: '" + cmd.duration + "' is not a finite number");
  if (!cmd.rate.empty() && !parse_finite(cmd.rate, rate))
    return fail(err, "--rate: '" + cmd.rate + "' is not a finite number");
  std::vector<double> t, v;
  std::string error;
  if (!identify::design_experiment(ps.arm, ps.amplifier.vmax, duration, rate, t, v, error))
    return fail(err, error);
  Output sink(out);
  if (!sink.open_file(cmd.output, "--output", error)) return fail(err, error);
  const bool wrote = write_rows(
      sink, "t,voltage", t.size(),
      [&](CsvBuffer& csv, std::uint64_t k) {
        csv.field(t[k]);
        csv.field(v[k]);
        csv.end_row();
      },
      1);
  if (!wrote || !sink.commit(error)) return fail(err, error.empty() ? std::string("write failed") : error);
  err << "flatarm identify: experiment of " << g(duration) << " s at " << g(rate) << " Hz (" << t.size()
      << " samples), |V| <= " << g(ps.amplifier.vmax)
      << " V; apply each voltage until the next sample and record "
      << "t,voltage,theta,alpha\n";
  return kExitOk;
}

/// Longest excitation simulated [s]: the longest --experiment designs.
constexpr double kMaxRecordSpan = 3600;

/// The recording of an excitation on the simulated arm: the voltage held from each sample to
/// the next on the CVODE plant at rest at y = 0, the encoders read at each sample time.
int run_record(const IdentifyCommand& cmd, const ParameterSet<double>& ps, std::ostream& out,
               std::ostream& err) {
  if (!cmd.data.empty()) return fail(err, "--record takes no recording DATA (got '" + cmd.data + "')");
  if (cmd.experiment) return fail(err, "--record and --experiment exclude each other");
  if (!cmd.duration.empty() || !cmd.rate.empty())
    return fail(err, "--duration and --rate go with --experiment");
  if (!cmd.plot.empty()) return fail(err, "--plot goes with a recording, not --record");
  std::string error;
  ParameterSet<double> plant = ps;
  if (!load_plant_parameters(cmd.plant, plant, error)) return fail(err, error);
  std::uint32_t counts = 4096;
  double noise = 0;
  std::uint64_t seed = 0;
  if (!parse_encoder_options(cmd.encoder_counts, cmd.noise, cmd.seed, counts, noise, seed, error))
    return fail(err, error);
  identify::Recording r;
  if (!identify::read_recording(cmd.record, r, error, identify::kMaxRecordingBytes,
                                identify::Columns::Excitation))
    return fail(err, error);
  // A voltage the amplifier cannot apply is a wrong file, not an experiment (and an absurd one
  // would only make the solver fail).
  const double vmax = plant.amplifier.vmax;
  for (std::size_t k = 0; k < r.size(); ++k)
    if (std::fabs(r.voltage[k]) > vmax)
      return fail(err, cmd.record + ": voltage " + g(r.voltage[k], 17) + " V at t = " + g(r.t[k], 17) +
                           " s exceeds the amplifier limit vmax = " + g(vmax, 17) +
                           " V (set the plant's with --plant-set vmax=V)");
  const double span = r.t.back() - r.t.front();
  if (!(span <= kMaxRecordSpan))
    return fail(
        err, cmd.record + ": spans " + g(span, 6) + " s; at most " + g(kMaxRecordSpan) + " s are simulated");
  Output sink(out);
  if (!sink.open_file(cmd.output, "--output", error)) return fail(err, error);
  sim::Options opt;
  opt.output_times = r.t;
  const sim::Simulation s =
      sim::simulate(plant.arm, identify::recorded_voltage(r), {}, r.t.front(), r.t.back(), opt);
  if (!s.ok())
    return fail(err, std::string(sim::describe(s.error->code)) + ": " + s.error->message, kExitInternal);
  if (s.samples.size() != r.size()) return fail(err, "the simulation missed sample times", kExitInternal);
  // Per sample theta then alpha, as simulate --control tracking reads its encoders.
  sim::Measurement measure(counts, noise, seed);
  r.theta.resize(r.size());
  r.alpha.resize(r.size());
  for (std::size_t k = 0; k < r.size(); ++k) {
    r.theta[k] = measure(s.samples[k].x.theta);
    r.alpha[k] = measure(s.samples[k].x.alpha);
  }
  const bool wrote =
      write_rows(sink, "t,voltage,theta,alpha", r.size(), [&](CsvBuffer& csv, std::uint64_t k) {
        csv.field(r.t[k]);
        csv.field(r.voltage[k]);
        csv.field(r.theta[k]);
        csv.field(r.alpha[k]);
        csv.end_row();
      });
  if (!wrote || !sink.commit(error))
    return fail(err, error.empty() ? std::string("write failed") : error, kExitInternal);
  err << "flatarm identify: recorded " << r.size() << " samples over " << g(span) << " s on the plant";
  for (const Field f : identify::kEstimated)
    err << " " << field_name(f) << " = " << g(field_value(plant.arm, f), 6);
  err << "; encoders " << counts << " counts/rev" << (counts == 0 ? " (exact)" : "") << ", noise " << g(noise)
      << " rad (seed " << seed << "); CVODE " << s.stats.steps << " steps, stick/slip switches "
      << s.stats.switches << "\n";
  return kExitOk;
}

/// The parameter file: every key, the estimated ones preceded by their standard error.
std::string parameter_file(const identify::Estimate& est, const Amplifier<double>& amplifier,
                           const std::string& data) {
  std::string text = dump_toml(ParameterSet<double>{est.params, amplifier});
  for (std::size_t k = 0; k < identify::kEstimated.size(); ++k) {
    const std::string key = std::string("\n") + field_name(identify::kEstimated[k]) + " = ";
    const std::size_t at = text.find(key);
    if (at == std::string::npos) continue;
    const double v = est.value[k], se = est.std_error[k];
    text.insert(at + 1, "# identified from " + data + ": standard error " + g(se, 3) + " (" +
                            g(100 * se / std::fabs(v), 2) + " %)\n");
  }
  return text;
}

/// gnuplot's PNG of the measured against the re-simulated theta and alpha, into `sink`. The
/// script, with the data inline, reaches gnuplot on its stdin from an anonymous temporary
/// file, and the PNG comes back on its stdout: no path of the user's enters the script (a
/// quote in it cannot become a gnuplot command), and nothing is left in /tmp however the
/// process ends. False with a message.
bool draw(const identify::Recording& r, const sim::Simulation& s, Output& sink, std::string& error) {
  std::FILE* script = std::tmpfile();
  if (script == nullptr) {
    error = "--plot: cannot create a temporary file for gnuplot's script";
    return false;
  }
  std::fputs("set terminal pngcairo size 1200,800 font 'Sans,10'\nset output\n$fit << EOD\n", script);
  for (std::size_t k = 0; k < r.size() && k < s.samples.size(); ++k)
    std::fprintf(script, "%.9g %.9g %.9g %.9g %.9g\n", r.t[k], r.theta[k], s.samples[k].x.theta, r.alpha[k],
                 s.samples[k].x.alpha);
  std::fputs(
      "EOD\nset grid\nset multiplot layout 2,1 title 'measured and re-simulated with the identified "
      "parameters'\nset ylabel 'theta [rad]'\nplot $fit using 1:2 with lines title 'measured', $fit using "
      "1:3 with lines title 'simulated'\nset xlabel 't [s]'\nset ylabel 'alpha [rad]'\nplot $fit using 1:4 "
      "with lines title 'measured', $fit using 1:5 with lines title 'simulated'\nunset multiplot\n",
      script);
  int png[2] = {-1, -1};
  if (std::fflush(script) != 0 || std::fseek(script, 0, SEEK_SET) != 0 || pipe(png) != 0) {
    std::fclose(script);
    error = "--plot: cannot write gnuplot's script";
    return false;
  }
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    if (null < 0 || dup2(fileno(script), 0) < 0 || dup2(png[1], 1) < 0 || dup2(null, 2) < 0) _exit(127);
    close(png[0]);
    execlp("gnuplot", "gnuplot", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(png[1]);
  std::fclose(script);
  std::size_t bytes = 0;
  if (pid > 0) {
    char buf[1 << 16];
    while (true) {
      const ssize_t n = read(png[0], buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      sink.write(buf, static_cast<std::size_t>(n));
      bytes += static_cast<std::size_t>(n);
    }
  }
  close(png[0]);
  int status = 0;
  while (pid > 0 && waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  if (pid < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || bytes == 0) {
    error = "--plot: gnuplot failed (is gnuplot with the pngcairo terminal installed?)";
    return false;
  }
  return true;
}

int run_identify(const IdentifyCommand& cmd, const ParameterSet<double>& ps, std::ostream& out,
                 std::ostream& err) {
  if (!cmd.duration.empty() || !cmd.rate.empty())
    return fail(err, "--duration and --rate go with --experiment");
  if (cmd.data.empty()) return fail(err, "expected a recording DATA.csv (or --experiment)");
  std::string error;
  const bool output_is_stdout = cmd.output.empty() || cmd.output == "-";
  if (!cmd.plot.empty() && (cmd.plot == "-" ? output_is_stdout : same_output_file(cmd.plot, cmd.output)))
    return fail(err, "--plot and --output name the same file");
  // Both files are made (as temporaries) before any work, so that an unwritable place is
  // reported at once; each replaces its target only when complete.
  Output sink(out), plot(out);
  if (!sink.open_file(cmd.output, "--output", error)) return fail(err, error);
  if (!cmd.plot.empty() && !plot.open_file(cmd.plot, "--plot", error)) return fail(err, error);
  identify::Recording r;
  if (!identify::read_recording(cmd.data, r, error)) return fail(err, error);
  identify::Estimate est;
  if (!identify::estimate(r, ps.arm, est, error)) return fail(err, cmd.data + ": " + error);
  const sim::Simulation s = identify::resimulate(r, est.params);
  if (!s.ok()) return fail(err, "re-simulation failed: " + s.error->message, kExitInternal);
  double eth = 0, eal = 0;
  for (std::size_t k = 0; k < s.samples.size(); ++k) {
    eth += std::pow(s.samples[k].x.theta - r.theta[k], 2);
    eal += std::pow(s.samples[k].x.alpha - r.alpha[k], 2);
  }
  eth = std::sqrt(eth / double(s.samples.size()));
  eal = std::sqrt(eal / double(s.samples.size()));

  if (!cmd.plot.empty() && !draw(r, s, plot, error)) return fail(err, error, kExitInternal);
  const std::string text = parameter_file(est, ps.amplifier, cmd.data);
  if (!sink.write(text.data(), text.size())) return fail(err, "--output: write failed", kExitInternal);
  if (!cmd.plot.empty() && !plot.commit(error)) return fail(err, error, kExitInternal);
  if (!sink.commit(error)) return fail(err, error, kExitInternal);

  const identify::FitSummary& f = est.fit;
  const std::string pre = "flatarm identify: ";
  err << pre << f.samples << " samples; " << f.edge << " within a filter window of either end; link equation "
      << f.link_rows << " rows (Gaussian filter sigma " << g(f.filter_sigma_link * 1e3)
      << " ms); motor equation " << f.motor_rows << " rows while sliding (" << f.motor_positive
      << " forward, " << f.motor_negative << " backward; sigma " << g(f.filter_sigma * 1e3) << " ms), "
      << f.motor_stuck
      << " left out: the motor at rest or reversing within the window (static friction unknown); "
      << f.motor_slides << " whole slides, each integrated against a smooth weight\n";
  for (std::size_t k = 0; k < identify::kEstimated.size(); ++k)
    err << pre << field_name(identify::kEstimated[k]) << " = " << g(est.value[k], 6) << " +- "
        << g(est.std_error[k], 2) << " (nominal " << g(field_value(ps.arm, identify::kEstimated[k]), 6)
        << ")\n";
  err << pre << "equation residuals RMS: motor " << g(f.motor_rms, 3) << " N m (of " << g(f.motor_scale, 3)
      << " N m driving torque), link " << g(f.link_rms, 3) << " N m (of " << g(f.link_scale, 3)
      << " N m spring torque); condition numbers " << g(f.condition, 3) << " (motor), "
      << g(f.condition_link, 3) << " (link); " << f.iv_passes << " instrumental-variable passes\n";
  err << pre << "re-simulated with the estimates: RMS error theta " << g(eth, 3) << " rad, alpha "
      << g(eal, 3) << " rad; estimate " << g(f.seconds, 3) << " s\n";
  return kExitOk;
}

int run(const IdentifyCommand& cmd, std::ostream& out, std::ostream& err) {
  ParameterSet<double> ps;
  std::string error;
  if (!load_parameters(cmd.source, ps, error) || !(error = check_parameters(ps)).empty())
    return fail(err, error);
  if (!cmd.record.empty()) return run_record(cmd, ps, out, err);
  if (!cmd.plant.file.empty() || !cmd.plant.sets.empty() || !cmd.encoder_counts.empty() ||
      !cmd.noise.empty() || !cmd.seed.empty())
    return fail(err, "--plant-params, --plant-set, --encoder-counts, --noise and --seed go with --record");
  if (cmd.experiment) {
    if (!cmd.data.empty()) return fail(err, "--experiment takes no recording (got '" + cmd.data + "')");
    if (!cmd.plot.empty()) return fail(err, "--plot goes with a recording, not --experiment");
    return run_experiment(cmd, ps, out, err);
  }
  return run_identify(cmd, ps, out, err);
}

}  // namespace

void add_identify_command(CLI::App& app, Commands& commands) {
  auto cmd = std::make_shared<IdentifyCommand>();
  CLI::App* sub = app.add_subcommand(
      "identify",
      "write the identification experiment (--experiment), simulate recording it (--record), or "
      "estimate Ks, JL, m, Jh, b, fc from a recording of it as a parameter file for --params");
  sub->add_option("DATA", cmd->data, "recording: CSV with columns t,voltage,theta,alpha (SI units)")
      ->type_name("DATA.csv");
  sub->add_flag("--experiment", cmd->experiment, "write the excitation t,voltage (CSV) instead");
  sub->add_option("--duration", cmd->duration, "experiment length [s] (default 30)")->type_name("S");
  sub->add_option("--rate", cmd->rate, "experiment sample rate [Hz] (default 1000)")->type_name("HZ");
  sub->add_option("--record", cmd->record,
                  "simulate recording the excitation EXPERIMENT.csv (t,voltage) on the CVODE plant: "
                  "writes t,voltage,theta,alpha")
      ->type_name("EXPERIMENT.csv")
      ->check(non_empty_path());
  add_param_options(*sub, cmd->source);
  add_plant_options(*sub, cmd->plant);
  sub->add_option("--encoder-counts", cmd->encoder_counts,
                  "--record: counts per revolution of the theta and alpha encoders (default 4096; 0 = exact)")
      ->type_name("N");
  sub->add_option("--noise", cmd->noise, "--record: white noise on each measured angle [rad] (default 0)")
      ->type_name("SIGMA");
  sub->add_option("--seed", cmd->seed, "--record: seed of the measurement noise (default 0)")->type_name("N");
  add_output_option(*sub, cmd->output);
  sub->add_option("--plot", cmd->plot, "draw measured and re-simulated theta, alpha (PNG, gnuplot)")
      ->type_name("FILE.png")
      ->check(non_empty_path());
  commands.add(sub, [cmd](std::ostream& out, std::ostream& err) { return run(*cmd, out, err); });
}

}  // namespace flatarm::cli
