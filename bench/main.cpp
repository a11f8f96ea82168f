// flatarm_bench: per-sample latency against the arithmetic floor, planning, batch evaluation
// and the simulator, as a human table or (--json FILE) one flat JSON object.
// See docs/performance.md.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "bench_config.hpp"
#include "chain.hpp"
#include "distribution.hpp"
#include "flatarm/batch.hpp"
#include "flatarm/generator.hpp"
#include "floor_kernel.hpp"
#include "latency.hpp"
#include "report.hpp"
#include "simulate.hpp"
#include "tick_timer.hpp"

namespace fb = flatarm::bench;
using flatarm::Generator;
using flatarm::Parameters;

namespace {

struct Options {
  bool quick = false;
  std::string json;
};

struct Sizes {
  int grid;          // distinct times over the move
  int passes;        // timed passes over them
  int plans;         // timed plan() calls
  int batch;         // samples per batch
  int batch_reps;    // timed batches
  int sim_reps;      // simulator runs (best taken)
  int calibrate_ms;  // TSC calibration time
};

Sizes sizes(bool quick) {
  if (quick) return {200'000, 1, 100'000, 100'000, 10, 1, 50};
  return {1'000'000, 4, 1'000'000, 100'000, 100, 5, 200};
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown";
}

/// Times spread uniformly over the move [t1, t2] (cell centres).
template <class S>
std::vector<S> move_grid(int n, double t1, double t2) {
  std::vector<S> t(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) t[static_cast<std::size_t>(k)] = S(t1 + (t2 - t1) * (k + 0.5) / n);
  return t;
}

template <class S>
fb::Distribution sample_latency(const Generator<S>& gen, const std::vector<S>& grid, const Sizes& z,
                                const fb::TimeBase& tb) {
  flatarm::Sample<S> s{};
  return fb::latency_ns(grid, z.passes, tb, [&](S t) {
    gen.sample(t, s);
    fb::keep(s);
  });
}

/// The same with a fresh, value-initialised (zeroed) Sample in every call, as a control cycle
/// with a local `Sample s{}` has: the cost of zeroing what sample() then overwrites.
template <class S>
fb::Distribution sample_zeroed_latency(const Generator<S>& gen, const std::vector<S>& grid, const Sizes& z,
                                       const fb::TimeBase& tb) {
  return fb::latency_ns(grid, z.passes, tb, [&](S t) {
    flatarm::Sample<S> s{};
    fb::keep(s);  // the zeroing happens: it cannot be merged with sample()'s stores
    gen.sample(t, s);
    fb::keep(s);
  });
}

template <class S>
fb::Distribution floor_latency(const Generator<S>& gen, const std::vector<S>& grid, const Sizes& z,
                               const fb::TimeBase& tb) {
  // The paper's move has t1 = 0 and T = 1, so x = t is the normalised time.
  const auto floor = fb::FloorKernel<S>::from(gen.polynomial().coefficients());
  typename fb::FloorKernel<S>::Out o{};
  return fb::latency_ns(grid, z.passes, tb, [&](S t) {
    floor(t, o);
    fb::keep(o);
  });
}

/// Arbitrary (non-rest) boundary conditions and durations.
struct Move {
  flatarm::BoundaryJet<double, 4> from, to;
  double T;
};

std::vector<Move> random_moves(int n) {
  std::mt19937_64 g(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0), d(0.2, 3.0);
  std::vector<Move> moves(static_cast<std::size_t>(n));
  for (Move& m : moves) {
    for (int r = 0; r <= 4; ++r) {
      m.from[static_cast<std::size_t>(r)] = u(g);
      m.to[static_cast<std::size_t>(r)] = u(g);
    }
    m.T = d(g);
  }
  return moves;
}

struct PlanResult {
  fb::Distribution plan, build, plan_new_model;
};

PlanResult plan_latency(const Sizes& z, const fb::TimeBase& tb) {
  const std::vector<Move> moves = random_moves(4096);
  std::vector<int> idx(static_cast<std::size_t>(z.plans));
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i % moves.size());
  const Parameters<double> p = Parameters<double>::table1();
  Generator<double> gen;
  flatarm::BoundaryPolynomial<double> poly;
  PlanResult r;
  r.plan = fb::latency_ns(idx, 1, tb, [&](int i) {
    const Move& m = moves[static_cast<std::size_t>(i)];
    const flatarm::Status st = gen.plan(p, m.from, m.to, 0.0, m.T);
    fb::keep(st);
    fb::keep(gen);
  });
  // Parameters that change at every plan (two sets alternating): the model is made and the
  // parameters validated each time, where plan() with the last plan's parameters reuses it.
  Parameters<double> q = p;
  q.fc *= 1.01;
  r.plan_new_model = fb::latency_ns(idx, 1, tb, [&](int i) {
    const Move& m = moves[static_cast<std::size_t>(i)];
    const flatarm::Status st = gen.plan((i & 1) != 0 ? q : p, m.from, m.to, 0.0, m.T);
    fb::keep(st);
    fb::keep(gen);
  });
  r.build = fb::latency_ns(idx, 1, tb, [&](int i) {
    const Move& m = moves[static_cast<std::size_t>(i)];
    const flatarm::Result res = poly.build(m.from, m.to, 0.0, m.T);
    fb::keep(res);
    fb::keep(poly);
  });
  return r;
}

struct BatchResult {
  double batch_ns, loop_ns;  // per sample
};

/// ns/sample of evaluate_batch over a whole move, and of the per-sample loop writing the same
/// table (the throughput the batch is compared with); the best of the repetitions, since on a
/// shared machine a repetition of ~1 ms is often preempted.
template <class S>
BatchResult batch_throughput(const Generator<S>& gen, const Sizes& z) {
  using Clock = std::chrono::steady_clock;
  const Eigen::Array<S, Eigen::Dynamic, 1> t =
      Eigen::Array<S, Eigen::Dynamic, 1>::LinSpaced(z.batch, S(0), S(1));
  flatarm::BatchTable<S> table(z.batch, flatarm::kBatchColumns);
  auto per_sample = [&](auto&& run) {
    std::vector<double> ns;
    run();  // warm-up
    for (int r = 0; r < z.batch_reps; ++r) {
      const auto a = Clock::now();
      run();
      fb::keep(table(z.batch - 1, flatarm::kBatchColumns - 1));
      const auto b = Clock::now();
      ns.push_back(std::chrono::duration<double, std::nano>(b - a).count() / z.batch);
    }
    return fb::summarise(ns).min;
  };
  BatchResult res;
  res.batch_ns = per_sample([&] { flatarm::evaluate_batch(gen, t, table); });
  res.loop_ns = per_sample([&] {
    flatarm::Sample<S> s{};
    for (Eigen::Index i = 0; i < t.size(); ++i) {
      gen.sample(t[i], s);
      for (int r = 0; r < 5; ++r) table(i, r) = s.y[static_cast<std::size_t>(r)];
      const S x[] = {s.x.theta,      s.x.theta_dot, s.x.alpha,   s.x.alpha_dot, s.x.theta_ddot,
                     s.x.alpha_ddot, s.x.torque,    s.x.current, s.x.voltage};
      for (int c = 0; c < 9; ++c) table(i, 5 + c) = x[c];
    }
  });
  return res;
}

void print_row(const char* name, const fb::Distribution& d) {
  std::printf("  %-28s %8.1f %8.1f %8.1f %8.1f %10.1f   (n = %zu)\n", name, d.min, d.median, d.p99, d.p999,
              d.max, d.count);
}

int usage(const char* argv0) {
  std::fprintf(stderr, "usage: %s [--quick] [--json FILE]\n", argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      opt.quick = true;
    } else if (std::strcmp(argv[i], "--json") == 0 && i + 1 < argc) {
      opt.json = argv[++i];
    } else if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      usage(argv[0]);
      return 0;
    } else {
      return usage(argv[0]);
    }
  }
  const Sizes z = sizes(opt.quick);

  // The paper's move: 0 -> 0.06 rad in 1 s, Table 1.
  Generator<double> gd;
  Generator<float> gf;
  if (!gd.plan_rest_to_rest(Parameters<double>::table1(), 0.0, 0.06, 0.0, 1.0).ok() ||
      !gf.plan_rest_to_rest(Parameters<float>::table1(), 0.0f, 0.06f, 0.0f, 1.0f).ok()) {
    std::fprintf(stderr, "flatarm_bench: planning the paper's move failed\n");
    return 1;
  }
  const std::vector<double> grid_d = move_grid<double>(z.grid, 0.0, 1.0);
  const std::vector<float> grid_f = move_grid<float>(z.grid, 0.0, 1.0);
  const fb::TimeBase tb = fb::time_base(grid_d, z.calibrate_ms);
  const double ovh_ns = tb.overhead * tb.ns_per_tick, res_ns = tb.resolution * tb.ns_per_tick;

  const fb::Distribution sd = sample_latency(gd, grid_d, z, tb);
  const fb::Distribution sf = sample_latency(gf, grid_f, z, tb);
  const fb::Distribution szd = sample_zeroed_latency(gd, grid_d, z, tb);
  const fb::Distribution szf = sample_zeroed_latency(gf, grid_f, z, tb);
  const fb::Distribution fd = floor_latency(gd, grid_d, z, tb);
  const fb::Distribution ff = floor_latency(gf, grid_f, z, tb);
  const PlanResult pl = plan_latency(z, tb);
  const BatchResult bd = batch_throughput(gd, z);
  const BatchResult bf = batch_throughput(gf, z);
  const fb::SimulateResult sim = fb::simulate_paper(z.sim_reps);

  const std::string cpu = cpu_model();
  std::printf("flatarm_bench%s: %s, %s, flags \"%s\"\n", opt.quick ? " --quick" : "", cpu.c_str(),
              FLATARM_BENCH_COMPILER, FLATARM_BENCH_FLAGS);
  std::printf("timer %s: step %.1f ns (quantiles dequantised), overhead %.1f ns subtracted\n",
              fb::tick_source(), res_ns, ovh_ns);
  std::printf("\n  latency [ns]                      min   median      p99    p99.9        max\n");
  print_row("sample, double", sd);
  print_row("sample, float", sf);
  print_row("  zeroed Sample{} each call, d", szd);
  print_row("  zeroed Sample{} each call, f", szf);
  print_row("floor (Horner jet+sin+cos), d", fd);
  print_row("floor, float", ff);
  print_row("plan, arbitrary BCs, double", pl.plan);
  print_row("  of which polynomial build", pl.build);
  print_row("plan, new params each, double", pl.plan_new_model);
  std::printf("\n  sample / floor (medians): double %.2f, float %.2f\n", sd.median / fd.median,
              sf.median / ff.median);
  std::printf("\n  throughput [ns/sample]          batch  per-sample loop  speed-up   (%d samples)\n",
              z.batch);
  std::printf("  %-28s %8.2f %16.2f %9.2f\n", "double", bd.batch_ns, bd.loop_ns, bd.loop_ns / bd.batch_ns);
  std::printf("  %-28s %8.2f %16.2f %9.2f\n", "float", bf.batch_ns, bf.loop_ns, bf.loop_ns / bf.batch_ns);
  if (sim.available)
    std::printf(
        "\n  simulator: paper's move + 1 s hold on the CVODE plant: %.2f ms, %ld steps (best of %d)\n",
        sim.ms, sim.steps, z.sim_reps);
  else
    std::printf("\n  simulator: not measured (%s)\n", sim.why.c_str());

  const fb::ChainBench chain = fb::chain_bench(tb, opt.quick);  // bench/chain.cpp

  if (!opt.json.empty()) {
    fb::Report r;
    fb::report_chain(r, chain);
    r.number("sample_double_min_ns", sd.min);
    r.number("sample_double_median_ns", sd.median);
    r.number("sample_double_p99_ns", sd.p99);
    r.number("sample_double_p999_ns", sd.p999);
    r.number("sample_double_max_ns", sd.max);
    r.number("sample_float_min_ns", sf.min);
    r.number("sample_float_median_ns", sf.median);
    r.number("sample_float_p99_ns", sf.p99);
    r.number("sample_float_p999_ns", sf.p999);
    r.number("sample_float_max_ns", sf.max);
    r.number("sample_double_zeroed_median_ns", szd.median);
    r.number("sample_float_zeroed_median_ns", szf.median);
    r.number("floor_median_ns", fd.median);
    r.number("floor_p999_ns", fd.p999);
    r.number("floor_float_median_ns", ff.median);
    r.number("sample_over_floor", sd.median / fd.median);
    r.number("sample_float_over_floor", sf.median / ff.median);
    r.number("plan_median_ns", pl.plan.median);
    r.number("plan_p99_ns", pl.plan.p99);
    r.number("build_median_ns", pl.build.median);
    r.number("build_p99_ns", pl.build.p99);
    r.number("plan_new_model_median_ns", pl.plan_new_model.median);
    r.number("batch_double_ns_per_sample", bd.batch_ns);
    r.number("batch_float_ns_per_sample", bf.batch_ns);
    r.number("loop_double_ns_per_sample", bd.loop_ns);
    r.number("loop_float_ns_per_sample", bf.loop_ns);
    r.number("batch_double_speedup", bd.loop_ns / bd.batch_ns);
    r.number("batch_float_speedup", bf.loop_ns / bf.batch_ns);
    r.number("simulate_paper_ms", sim.available ? sim.ms : NAN);
    r.number("simulate_paper_steps", sim.available ? static_cast<double>(sim.steps) : NAN);
    r.number("latency_samples", static_cast<double>(sd.count));
    r.number("timer_overhead_ns", ovh_ns);
    r.number("timer_resolution_ns", res_ns);
    r.text("timer", fb::tick_source());
    r.text("compiler", FLATARM_BENCH_COMPILER);
    r.text("flags", FLATARM_BENCH_FLAGS);
    r.text("build_type", FLATARM_BENCH_BUILD_TYPE);
    r.text("cpu_model", cpu);
    r.text("mode", opt.quick ? "quick" : "full");
    if (!r.write_json(opt.json)) {
      std::fprintf(stderr, "flatarm_bench: cannot write %s\n", opt.json.c_str());
      return 1;
    }
  }
  return 0;
}
