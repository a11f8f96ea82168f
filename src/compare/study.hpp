#pragma once
/// @file study.hpp
/// The comparison grid: strategies x moves x one-parameter mismatches, run on all cores.

#include <iosfwd>
#include <string>
#include <vector>

#include "flatarm/parameters.hpp"
#include "metrics.hpp"
#include "plant.hpp"
#include "strategy.hpp"

namespace flatarm::compare {

/// The plant's parameter `param` is (1 + error) times the planner's; Field::none is the exact model.
struct Mismatch {
  Field param{Field::none};
  double error{0.0};
};

std::string mismatch_label(const Mismatch& m);  ///< "exact" or e.g. "Ks-20%"

struct Case {
  StrategyKind strategy{};
  Move move;
  Mismatch mismatch;
};

struct Row {
  Case c;
  Metrics m{};
  std::string failure;  ///< empty when the run succeeded
};

/// The moves: "paper" (0 -> 0.06 rad in 1 s), "fast" (the same in 0.5 s), "large" (0 -> 1 rad in 1 s).
std::vector<Move> study_moves();
/// The parameters perturbed: Ks, JL, fc, b, m.
std::vector<Field> study_params();

struct GridOptions {
  bool quick = false;              ///< the paper's move and +-20 % only
  std::vector<std::string> moves;  ///< move names to keep (empty: all)
  std::vector<Field> params;       ///< parameters to perturb (empty: study_params())
  std::vector<double> levels;      ///< relative errors, e.g. -0.2 (empty: -20, -10, +10, +20 %)
};

/// The move called `name` ("paper", "fast", "large"); false if there is none.
bool find_move(const std::string& name, Move& out);

/// Every case, in output order: move, then mismatch (exact first), then strategy.
std::vector<Case> grid(const GridOptions& g);

/// Parameters of the plant for a mismatch.
Parameters<double> plant_for(const Parameters<double>& nominal, const Mismatch& m);

/// Runs one case.
Row run_case(const Case& c, const Parameters<double>& nominal, const Gains& gains, const RunOptions& opt);

/// Runs all cases on `threads` std::threads (0: hardware concurrency); rows keep the cases' order.
std::vector<Row> run_all(const std::vector<Case>& cases, const Parameters<double>& nominal,
                         const Gains& gains, const RunOptions& opt, unsigned threads);

void write_csv(std::ostream& os, const std::vector<Row>& rows);
/// One table per move: rows mismatch x strategy, columns the metrics.
void write_markdown(std::ostream& os, const std::vector<Row>& rows);

/// y(t) of every strategy for one move and mismatch on a common grid, as CSV:
/// t,y_ref,<strategy>... (y_ref is the flat plan y*). Every run lasts as long as the longest.
void write_traces(std::ostream& os, const Move& mv, const Mismatch& mm, const Parameters<double>& nominal,
                  const Gains& gains, const RunOptions& opt);

}  // namespace flatarm::compare
