#include "limit_options.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <limits>
#include <sstream>

#include "number.hpp"
#include "text_file.hpp"

namespace flatarm::cli {

namespace {

bool parse_limit(const char* option, const std::string& text, double& out, std::string& error) {
  if (text.empty()) return true;
  double v = 0;
  if (!parse_finite(text, v) || !(v > 0)) {
    error = std::string(option) + ": '" + text + "' is not a positive number";
    return false;
  }
  out = v;
  return true;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

const char* unit(Quantity q) {
  switch (q) {
    case Quantity::Voltage: return "V";
    case Quantity::Torque: return "N m";
    case Quantity::Deflection: return "rad";
    case Quantity::Current: return "A";
    case Quantity::None: break;
  }
  return "";
}

}  // namespace

void add_limit_options(CLI::App& app, LimitOptions& o) {
  app.add_flag("--min-time", o.min_time,
               "choose the shortest duration under the limits (no --t2/--duration)");
  app.add_option("--vmax", o.vmax,
                 "|voltage| limit for --min-time and timeless --via [V] (default: parameter vmax)")
      ->type_name("VOLTS");
  app.add_option("--tau-max", o.tau_max, "|motor torque| limit [N m]")->type_name("NM");
  app.add_option("--alpha-max", o.alpha_max, "|joint deflection| limit [rad]")->type_name("RAD");
  app.add_option("--imax", o.imax, "|armature current| limit [A] (not applied unless given)")
      ->type_name("AMPS");
  app.add_option("--via", o.via,
                 "via point y [rad] reached at time T [s]; no @T: minimum-time segment (repeatable)")
      ->type_name("Y[@T]");
  app.add_option("--waypoints", o.waypoints, "via points from FILE, one Y[@T] per line ('#' comments)")
      ->type_name("FILE");
}

bool needs_limits(const LimitOptions& o) {
  if (o.min_time) return true;
  for (const std::string& v : o.via)
    if (v.find('@') == std::string::npos) return true;
  return !o.waypoints.empty();  // a file may hold timeless points
}

bool parse_limits(const LimitOptions& o, const Amplifier<double>& amp, Limits<double>& lim,
                  std::string& error) {
  Limits<double> l{};
  l.voltage = amp.vmax;
  if (!parse_limit("--vmax", o.vmax, l.voltage, error) ||
      !parse_limit("--tau-max", o.tau_max, l.torque, error) ||
      !parse_limit("--alpha-max", o.alpha_max, l.deflection, error) ||
      !parse_limit("--imax", o.imax, l.current, error))
    return false;
  lim = l;
  return true;
}

bool parse_via(const std::string& text, const std::string& where, Via<double>& out, std::string& error) {
  const auto at = text.find('@');
  Via<double> v{};
  if (!parse_finite(trim(text.substr(0, at)), v.y)) {
    error = where + ": '" + shown_text(text) + "': the position " + number_problem(trim(text.substr(0, at)));
    return false;
  }
  if (at != std::string::npos && !parse_finite(trim(text.substr(at + 1)), v.t)) {
    error = where + ": '" + shown_text(text) + "': the time after '@' " +
            number_problem(trim(text.substr(at + 1)));
    return false;
  }
  out = v;
  return true;
}

bool resolve_vias(const LimitOptions& o, std::vector<Via<double>>& via, std::string& error) {
  std::vector<Via<double>> out;
  for (const std::string& text : o.via) {
    Via<double> v{};
    if (!parse_via(text, "--via", v, error)) return false;
    out.push_back(v);
  }
  if (!o.waypoints.empty()) {
    std::string file;
    if (!read_text_file(o.waypoints, "--waypoints", file, error)) return false;
    std::istringstream in(file);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      const std::string text = trim(line.substr(0, line.find('#')));
      if (text.empty()) continue;
      Via<double> v{};
      if (!parse_via(text, shown_text(o.waypoints, 200) + ":" + std::to_string(n), v, error)) return false;
      out.push_back(v);
    }
  }
  if (static_cast<int>(out.size()) + 1 > kMaxSegments) {
    error = "at most " + std::to_string(kMaxSegments - 1) + " via points (got " + std::to_string(out.size()) +
            ")";
    return false;
  }
  via = std::move(out);
  return true;
}

std::string explain(const MinTime<double>& mt, const Limits<double>& lim) {
  std::ostringstream os;
  os.precision(4);
  os << describe(mt.status.result);
  if (mt.limiting != Quantity::None) {
    const double limit = lim.of(mt.limiting);
    os << ": " << describe(mt.limiting) << " needs about " << mt.ratio * limit << " " << unit(mt.limiting)
       << " > " << limit << " " << unit(mt.limiting);
    if (mt.status.result == Result::InfeasibleInRange) os << " at best over durations of 1 ms to 1000 s";
    if (mt.status.result == Result::InfeasibleAtBoundary) os << " at a boundary state, for any duration";
  }
  return os.str();
}

}  // namespace flatarm::cli
