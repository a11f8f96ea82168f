#include "plan_limits.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "flatarm/min_time.hpp"
#include "flatarm/sequence.hpp"
#include "params_io.hpp"

namespace flatarm::cli {

namespace {

bool at_rest_jet(const Generatord::Boundary& b) {
  for (std::size_t r = 1; r < b.size(); ++r)
    if (b[r] != 0) return false;
  return true;
}

std::string seconds(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v << " s";
  return os.str();
}

void describe_choice(std::ostringstream& info, const char* what, const MinTime<double>& mt) {
  info << what << ": minimum duration " << seconds(mt.duration);
  if (mt.limiting == Quantity::None) {
    info << " (the shortest tried: no limit binds)";
  } else {
    info << " (limited by " << describe(mt.limiting) << "; " << seconds(mt.lower) << " violates it"
         << (mt.lower_certified ? "" : " by the bound") << ")";
  }
}

bool build_sequence(Plan& p, std::vector<Via<double>>& via, std::string& error) {
  if (!at_rest_jet(p.from) || !at_rest_jet(p.to)) {
    error = "--via/--waypoints: the sequence starts and ends at rest; --from and --to take a position only";
    return false;
  }
  via.push_back({p.to[0], p.t2});
  const Status st = p.sequence.d.plan(p.model_d, p.from[0], p.t1, via.data(), static_cast<int>(via.size()));
  if (!st.ok()) {
    error = "cannot plan the sequence: ";
    if (st.segment >= 0 && st.result != Result::MissingTime) {
      error +=
          "a segment failed to plan: segment " + std::to_string(st.segment + 1) + ": " + describe(st.result);
      if (st.result == Result::EmptyInterval) error += " (via times must increase from --t1)";
    } else {
      error += describe(st.result);
    }
    return false;
  }
  if (p.scalar == ScalarType::Float) {
    std::vector<Via<float>> vf;
    vf.reserve(via.size());
    for (const Via<double>& v : via) vf.push_back({static_cast<float>(v.y), static_cast<float>(v.t)});
    const Status sf = p.sequence.f.plan(p.model_f, static_cast<float>(p.from[0]), static_cast<float>(p.t1),
                                        vf.data(), static_cast<int>(vf.size()));
    if (!sf.ok()) {
      error = std::string("cannot plan the sequence in float: ") + describe(sf.result);
      if (sf.segment >= 0) error += " (segment " + std::to_string(sf.segment + 1) + ")";
      return false;
    }
  }
  p.sequence.active = true;
  return true;
}

}  // namespace

bool resolve_limits(const PlanOptions& o, Plan& p, std::string& error) {
  const LimitOptions& lo = o.limits;
  std::vector<Via<double>> via;
  if (!resolve_vias(lo, via, error)) return false;
  const bool timeless = lo.min_time || std::any_of(via.begin(), via.end(),
                                                   [](const Via<double>& v) { return std::isnan(v.t); });
  if (!timeless && via.empty()) {  // a plain timed move: limits would be silently ignored
    for (const auto& [name, text] : {std::pair{"--vmax", &lo.vmax},
                                     {"--tau-max", &lo.tau_max},
                                     {"--alpha-max", &lo.alpha_max},
                                     {"--imax", &lo.imax}})
      if (!text->empty()) {
        error = std::string(name) + " needs --min-time or a via point without a time";
        return false;
      }
    return true;
  }
  Limits<double> lim{};
  if (!parse_limits(lo, p.amplifier, lim, error)) return false;
  std::ostringstream info;
  info.precision(6);

  if (via.empty()) {  // one move, minimum time
    const MinTime<double> mt = min_time<double>(p.params, p.from, p.to, lim);
    if (!mt.ok()) {
      error = "--min-time: " + explain(mt, lim);
      return false;
    }
    p.t2 = p.t1 + mt.duration;
    describe_choice(info, "--min-time", mt);
    p.info = info.str();
    return true;
  }

  // A sequence: minimum-time segments where a via point (or, with --min-time, the end) has no time.
  via.push_back({p.to[0], lo.min_time ? std::nan("") : p.t2});
  double y_prev = p.from[0], t_prev = p.t1;
  for (std::size_t i = 0; i < via.size(); ++i) {
    if (std::isnan(via[i].t)) {
      const MinTime<double> mt = min_time_rest_to_rest<double>(p.params, y_prev, via[i].y, lim);
      if (!mt.ok()) {
        error = "segment " + std::to_string(i + 1) + ": " + explain(mt, lim);
        return false;
      }
      via[i].t = t_prev + mt.duration;
      if (!info.str().empty()) info << "\n";
      describe_choice(info, ("segment " + std::to_string(i + 1)).c_str(), mt);
    }
    y_prev = via[i].y;
    t_prev = via[i].t;
  }
  p.t2 = via.back().t;
  via.pop_back();  // build_sequence appends the end again, at p.t2
  if (!build_sequence(p, via, error)) return false;
  if (!info.str().empty()) info << "\n";
  info << "sequence of " << via.size() << " segments from " << seconds(p.t1) << " to " << seconds(p.t2);
  p.info = info.str();
  return true;
}

std::string prefix_lines(const std::string& prefix, const std::string& text) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out += prefix + line + "\n";
  return out;
}

}  // namespace flatarm::cli
