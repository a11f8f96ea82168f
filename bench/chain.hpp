#pragma once
/// @file chain.hpp
/// Cost of one sample of the elastic chain's feed-forward (polynomials + Newton-Euler in
/// Taylor arithmetic) for the example robots, and of KDL's rigid Newton-Euler on the same
/// six-joint chain in the same run.

#include "latency.hpp"
#include "report.hpp"

namespace flatarm::bench {

struct ChainBench {
  double chain1_ns{NAN}, chain2_ns{NAN}, chain6_ns{NAN}, chain6_float_ns{NAN};  ///< medians
  double kdl6_ns{NAN};       ///< KDL ChainIdSolver_RNE::CartToJnt, median (NaN without KDL)
  double kdl6_max_rel{NAN};  ///< largest |tau_KDL - tau_L| / max |tau_KDL| over the timed states
};

/// Measures and prints a table (stdout).
ChainBench chain_bench(const TimeBase& tb, bool quick);

/// chain1_sample_ns, chain2_sample_ns, chain6_sample_ns, chain6_float_sample_ns, kdl6_rne_ns,
/// chain6_over_kdl6, kdl6_max_rel_diff.
void report_chain(Report& r, const ChainBench& c);

}  // namespace flatarm::bench
