#include "study.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <thread>

namespace flatarm::compare {

std::string mismatch_label(const Mismatch& m) {
  if (m.param == Field::none || m.error == 0.0) return "exact";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s%+g%%", field_name(m.param), m.error * 100.0);
  return buf;
}

std::vector<Move> study_moves() {
  // The 1 rad move in 1 s keeps the flat feed-forward's peak |V| at 12.4 V, under the
  // amplifier's 15 V with room for feedback. Coulomb friction alone needs fc Rm/(Kg Km) = 8.4 V,
  // so |V| depends little on the duration: 13.0 V in 0.8 s, 10.8 V in 2 s.
  return {{"paper", 0.0, 0.06, 1.0}, {"fast", 0.0, 0.06, 0.5}, {"large", 0.0, 1.0, 1.0}};
}

bool find_move(const std::string& name, Move& out) {
  for (const Move& m : study_moves())
    if (m.name == name) {
      out = m;
      return true;
    }
  return false;
}

std::vector<Field> study_params() { return {Field::Ks, Field::JL, Field::fc, Field::b, Field::m}; }

std::vector<Case> grid(const GridOptions& g) {
  std::vector<Move> moves;
  for (const Move& m : study_moves())
    if (g.moves.empty() ? (!g.quick || m.name == "paper")
                        : std::find(g.moves.begin(), g.moves.end(), m.name) != g.moves.end())
      moves.push_back(m);
  std::vector<double> levels = g.levels;
  if (levels.empty())
    levels = g.quick ? std::vector<double>{-0.2, 0.2} : std::vector<double>{-0.2, -0.1, 0.1, 0.2};
  std::vector<Mismatch> mismatches{{Field::none, 0.0}};
  for (Field f : g.params.empty() ? study_params() : g.params)
    for (double e : levels)
      if (e != 0.0) mismatches.push_back({f, e});
  std::vector<Case> out;
  for (const Move& mv : moves)
    for (const Mismatch& mm : mismatches)
      for (StrategyKind k : kAllStrategies) out.push_back({k, mv, mm});
  return out;
}

Parameters<double> plant_for(const Parameters<double>& nominal, const Mismatch& m) {
  Parameters<double> p = nominal;
  if (m.param != Field::none) field_ref(p, m.param) *= 1.0 + m.error;
  return p;
}

Row run_case(const Case& c, const Parameters<double>& nominal, const Gains& gains, const RunOptions& opt) {
  Row r{c, {}, {}};
  try {
    const Strategy s(c.strategy, nominal, c.move, gains);
    const double move_time = s.end_time();
    const Trace tr = simulate(s, plant_for(nominal, c.mismatch), c.move.y1, move_time + opt.window, opt);
    r.m = measure(tr, move_time, c.move.y2);
  } catch (const std::exception& e) { r.failure = e.what(); }
  return r;
}

std::vector<Row> run_all(const std::vector<Case>& cases, const Parameters<double>& nominal,
                         const Gains& gains, const RunOptions& opt, unsigned threads) {
  std::vector<Row> rows(cases.size());
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, cases.size())));
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < cases.size(); i = next++)
      rows[i] = run_case(cases[i], nominal, gains, opt);
  };
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return rows;
}

namespace {
std::string g(double v, int prec = 4) {
  std::ostringstream os;
  os << std::setprecision(prec) << v;
  return os.str();
}
std::string settle(double s) { return s < 0 ? std::string("never") : g(s, 4); }
}  // namespace

void write_csv(std::ostream& os, const std::vector<Row>& rows) {
  os << "move,y1,y2,duration,param,error_pct,strategy,max_error,rms_error,residual,offset,settling,"
        "peak_voltage,move_time,failure\n";
  for (const Row& r : rows) {
    const Case& c = r.c;
    os << c.move.name << ',' << g(c.move.y1, 10) << ',' << g(c.move.y2, 10) << ',' << g(c.move.duration, 10)
       << ',' << (c.mismatch.param == Field::none ? "none" : field_name(c.mismatch.param)) << ','
       << g(c.mismatch.error * 100.0, 6) << ',' << strategy_name(c.strategy) << ',';
    if (r.failure.empty()) {
      os << g(r.m.max_error, 6) << ',' << g(r.m.rms_error, 6) << ',' << g(r.m.residual, 6) << ','
         << g(r.m.offset, 6) << ',' << (r.m.settling < 0 ? std::string("") : g(r.m.settling, 6)) << ','
         << g(r.m.peak_voltage, 6) << ',' << g(r.m.move_time, 6) << ",\n";
    } else {
      std::string f = r.failure;
      std::replace(f.begin(), f.end(), '"', '\'');
      os << ",,,,,,,\"" << f << "\"\n";
    }
  }
}

void write_markdown(std::ostream& os, const std::vector<Row>& rows) {
  std::string move;
  for (const Row& r : rows) {
    if (r.c.move.name != move) {
      move = r.c.move.name;
      os << (os.tellp() > 0 ? "\n" : "") << "### Move " << move << " (y " << g(r.c.move.y1) << " -> "
         << g(r.c.move.y2) << " rad in " << g(r.c.move.duration) << " s)\n\n"
         << "| plant | strategy | max err [rad] | RMS err [rad] | residual [rad] | offset [rad] | "
            "settle 1e-4 [s] | peak V [V] | move [s] |\n"
         << "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
    }
    os << "| " << mismatch_label(r.c.mismatch) << " | " << strategy_name(r.c.strategy) << " | ";
    if (!r.failure.empty()) {
      os << "failed: " << r.failure << " ||||||||\n";
      continue;
    }
    os << g(r.m.max_error, 3) << " | " << g(r.m.rms_error, 3) << " | " << g(r.m.residual, 3) << " | "
       << g(r.m.offset, 3) << " | " << settle(r.m.settling) << " | " << g(r.m.peak_voltage, 3) << " | "
       << g(r.m.move_time, 3) << " |\n";
  }
}

void write_traces(std::ostream& os, const Move& mv, const Mismatch& mm, const Parameters<double>& nominal,
                  const Gains& gains, const RunOptions& opt) {
  std::vector<Strategy> strategies;
  double t_end = 0.0;
  for (StrategyKind k : kAllStrategies) {
    strategies.emplace_back(k, nominal, mv, gains);
    t_end = std::max(t_end, strategies.back().end_time() + opt.window);
  }
  const Parameters<double> plant = plant_for(nominal, mm);
  std::vector<Trace> traces(strategies.size());
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(strategies.size());
  for (std::size_t i = 0; i < strategies.size(); ++i)
    pool.emplace_back([&, i] {
      try {
        traces[i] = simulate(strategies[i], plant, mv.y1, t_end, opt);
      } catch (...) { errors[i] = std::current_exception(); }
    });
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  os << "t,y_ref";
  for (StrategyKind k : kAllStrategies) os << ',' << strategy_name(k);
  os << '\n';
  std::size_t n = traces[0].t.size();
  for (const Trace& tr : traces) n = std::min(n, tr.t.size());
  for (std::size_t j = 0; j < n; ++j) {
    os << g(traces[0].t[j], 8) << ',' << g(traces[0].y_ref[j], 12);
    for (const Trace& tr : traces) os << ',' << g(tr.y[j], 12);
    os << '\n';
  }
}

}  // namespace flatarm::compare
