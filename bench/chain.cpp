// The chain's per-sample latency against N, and KDL's rigid Newton-Euler (the cost of tau_L
// alone, without its derivatives) on the same six-joint chain.
#include "chain.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "flatarm/chain/generator.hpp"
#include "tick_timer.hpp"
#if FLATARM_BENCH_CHAIN
#include "urdf_robot.hpp"
#endif

#if FLATARM_BENCH_KDL
#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#endif

namespace flatarm::bench {

#if FLATARM_BENCH_CHAIN
namespace {

urdf::Robot load(const std::string& stem) {
  urdf::Robot r;
  std::string error;
  const std::string dir = FLATARM_ROBOTS_DIR;
  if (!urdf::read_urdf_file(dir + "/" + stem + ".urdf", r, error) ||
      !urdf::load_joints_file(dir + "/" + stem + ".toml", r, error))
    std::fprintf(stderr, "flatarm_bench: %s\n", error.c_str());
  return r;
}

template <class S>
std::vector<S> grid(int n, double t1, double t2) {
  std::vector<S> g(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) g[static_cast<std::size_t>(k)] = S(t1 + (t2 - t1) * (k + 0.5) / n);
  return g;
}

/// Median sample latency of the robot's move from `from` to `to` over 1 s.
template <class S, int N>
double sample_ns(const urdf::Robot& robot, const std::array<S, N>& from, const std::array<S, N>& to,
                 const TimeBase& tb, int n, int passes) {
  if (robot.size() != N) return NAN;
  chain::ChainGenerator<S, N> gen;
  if (!gen.plan_rest_to_rest(chain::cast<S>(urdf::description<N>(robot)), from, to, S(0), S(1)).ok())
    return NAN;
  chain::ChainSample<S, N> s{};
  const std::vector<S> g = grid<S>(n, 0, 1);
  const Distribution d = latency_ns(g, passes, tb, [&](S t) {
    gen.sample(t, s);
    keep(s);
  });
  return d.median;
}

#if FLATARM_BENCH_KDL
/// KDL's chain from the description (joint at the URDF joint origin, inertia about the COM).
template <int N>
KDL::Chain kdl_chain(const chain::ChainDescription<double, N>& d) {
  KDL::Chain c;
  for (int j = 0; j < N; ++j) {
    const auto& f = d.joints[j];
    const auto& l = d.links[j];
    KDL::Rotation R(f.origin_R(0, 0), f.origin_R(0, 1), f.origin_R(0, 2), f.origin_R(1, 0), f.origin_R(1, 1),
                    f.origin_R(1, 2), f.origin_R(2, 0), f.origin_R(2, 1), f.origin_R(2, 2));
    const KDL::Vector p(f.origin_p.x(), f.origin_p.y(), f.origin_p.z());
    const KDL::Joint joint("j" + std::to_string(j), p, R * KDL::Vector(f.axis.x(), f.axis.y(), f.axis.z()),
                           KDL::Joint::RotAxis);
    const KDL::RotationalInertia I(l.inertia(0, 0), l.inertia(1, 1), l.inertia(2, 2), l.inertia(0, 1),
                                   l.inertia(0, 2), l.inertia(1, 2));
    c.addSegment(
        KDL::Segment("l" + std::to_string(j), joint, KDL::Frame(R, p),
                     KDL::RigidBodyInertia(l.mass, KDL::Vector(l.com.x(), l.com.y(), l.com.z()), I)));
  }
  return c;
}
#endif

}  // namespace

ChainBench chain_bench(const TimeBase& tb, bool quick) {
  const int n = quick ? 20'000 : 100'000;
  const int passes = quick ? 1 : 3;
  ChainBench c;
  const urdf::Robot one = load("paper_arm"), two = load("two_link"), six = load("six_joint");
  c.chain1_ns = sample_ns<double, 1>(one, {0.0}, {0.06}, tb, n, passes);
  c.chain2_ns = sample_ns<double, 2>(two, {0.0, 0.0}, {1.0, -0.5}, tb, n, passes);
  const std::array<double, 6> a{0, -1.2, 0.6, -0.9, 0.3, 0}, b{1.0, -0.4, 1.3, -1.8, 1.1, 0.7};
  c.chain6_ns = sample_ns<double, 6>(six, a, b, tb, n, passes);
  c.chain6_float_ns = sample_ns<float, 6>(six, {0.f, -1.2f, 0.6f, -0.9f, 0.3f, 0.f},
                                          {1.0f, -0.4f, 1.3f, -1.8f, 1.1f, 0.7f}, tb, n, passes);
#if FLATARM_BENCH_KDL
  if (six.size() == 6) {
    const auto d = urdf::description<6>(six);
    const KDL::Chain kc = kdl_chain<6>(d);
    KDL::ChainIdSolver_RNE solver(kc, KDL::Vector(d.gravity.x(), d.gravity.y(), d.gravity.z()));
    chain::ChainGenerator<double, 6> gen;
    if (gen.plan_rest_to_rest(d, a, b, 0.0, 1.0).ok()) {
      // The states of the same move, prepared outside the timed call.
      struct State {
        KDL::JntArray q{6}, qd{6}, qdd{6};
      };
      const std::vector<double> g = grid<double>(quick ? 2'000 : 10'000, 0, 1);
      std::vector<State> states(g.size());
      std::vector<std::array<double, 6>> expect(g.size());
      for (std::size_t k = 0; k < g.size(); ++k) {
        chain::ChainSample<double, 6> s{};
        gen.sample(g[k], s);
        for (unsigned j = 0; j < 6; ++j) {
          states[k].q(j) = s.y[j][0];
          states[k].qd(j) = s.y[j][1];
          states[k].qdd(j) = s.y[j][2];
          expect[k][j] = s.x.load[j][0];
        }
      }
      KDL::Wrenches wrenches(kc.getNrOfSegments(), KDL::Wrench::Zero());
      KDL::JntArray tau(6);
      double worst = 0;
      for (std::size_t k = 0; k < g.size(); ++k) {
        (void)solver.CartToJnt(states[k].q, states[k].qd, states[k].qdd, wrenches, tau);
        double scale = 0, diff = 0;
        for (unsigned j = 0; j < 6; ++j) {
          scale = std::fmax(scale, std::fabs(tau(j)));
          diff = std::fmax(diff, std::fabs(tau(j) - expect[k][j]));
        }
        worst = std::fmax(worst, diff / scale);
      }
      c.kdl6_max_rel = worst;
      std::vector<std::size_t> idx(g.size());
      for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
      const Distribution dk = latency_ns(idx, passes * (quick ? 10 : 10), tb, [&](std::size_t k) {
        (void)solver.CartToJnt(states[k].q, states[k].qd, states[k].qdd, wrenches, tau);
        keep(tau(5));
      });
      c.kdl6_ns = dk.median;
    }
  }
#endif
#else
ChainBench chain_bench(const TimeBase&, bool) {
  ChainBench c;
#endif
  std::printf("\n  elastic chain, one sample [ns, median]: N = 1 %.1f, N = 2 %.1f, N = 6 %.1f (float %.1f)\n",
              c.chain1_ns, c.chain2_ns, c.chain6_ns, c.chain6_float_ns);
  std::printf(
      "  KDL rigid Newton-Euler, N = 6: %.1f ns (tau_L only); chain6 / kdl6 = %.2f; |tau diff| %.1e\n",
      c.kdl6_ns, c.chain6_ns / c.kdl6_ns, c.kdl6_max_rel);
  return c;
}

void report_chain(Report& r, const ChainBench& c) {
  r.number("chain1_sample_ns", c.chain1_ns);
  r.number("chain2_sample_ns", c.chain2_ns);
  r.number("chain6_sample_ns", c.chain6_ns);
  r.number("chain6_float_sample_ns", c.chain6_float_ns);
  r.number("kdl6_rne_ns", c.kdl6_ns);
  r.number("chain6_over_kdl6", c.chain6_ns / c.kdl6_ns);
  r.number("kdl6_max_rel_diff", c.kdl6_max_rel);
}

}  // namespace flatarm::bench
