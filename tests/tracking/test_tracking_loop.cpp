// The sampled-data loop on the CVODE plant: the hold rules open loop, the exact case with exact
// angles, quantization and noise, the mismatch grid of docs/tracking.md against the targets
// (the moves x one-parameter mismatches; about 15 s) and the hold's settling.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tracking_run.hpp"

namespace flatarm {
namespace {

using test::kTrackMoves;
using test::mismatched;
using test::run_tracking;
using test::TrackResult;
using test::TrackSetup;

const Parameters<double> kNominal = Parameters<double>::table1();

TEST(SampledLoop, QuantizesToTheNearestCount) {
  const double q = 2 * M_PI / 4096;
  EXPECT_EQ(sim::quantize(0.3 * q, 4096), 0.0);
  EXPECT_DOUBLE_EQ(sim::quantize(0.7 * q, 4096), q);
  EXPECT_DOUBLE_EQ(sim::quantize(-2.6 * q, 4096), -3 * q);
  EXPECT_EQ(sim::quantize(0.123, 0), 0.123);
}

TEST(SampledLoop, MidpointHoldIsTheSmallestErrorOpenLoop) {
  // The hold-aware feed-forward alone on the exact plant, 1 kHz: the three rules measured.
  TrackSetup su;
  su.closed = false;
  su.counts = 0;
  double err[3];
  for (int rule = 0; rule < 3; ++rule) {
    su.rule = static_cast<HoldRule>(rule);
    const TrackResult r = run_tracking(kTrackMoves[0], kNominal, su);
    ASSERT_TRUE(r.ok) << r.error;
    err[rule] = r.max_error;
  }
  EXPECT_LT(err[1], 3e-8);           // middle (measured 2.4e-8)
  EXPECT_LT(err[1], err[2]);         // the Gauss average (4.7e-8)
  EXPECT_GT(err[0], 1000 * err[1]);  // the start (7.4e-5)
}

TEST(SampledLoop, ExactPlantAndAnglesStayOnThePlan) {
  TrackSetup su;
  su.counts = 0;
  su.design.counts_per_rev = 0;
  for (const auto& mv : kTrackMoves) {
    const TrackResult r = run_tracking(mv, kNominal, su);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_LE(r.max_error, 1e-7) << mv.name;
  }
}

TEST(SampledLoop, QuantizedExactPlantStaysOnThePlan) {
  // Innovations inside half a count are ignored: with 4096 counts the loop adds next to
  // nothing to the midpoint hold (an innovation a hair past half a count now and then).
  TrackSetup open, closed;
  open.closed = false;
  for (const auto& mv : kTrackMoves) {
    const TrackResult a = run_tracking(mv, kNominal, open), b = run_tracking(mv, kNominal, closed);
    ASSERT_TRUE(a.ok && b.ok);
    EXPECT_LE(b.max_error, 2e-5) << mv.name;  // 1/75 of a count
    EXPECT_LE(b.offset, 2e-5) << mv.name;
  }
  const TrackResult a = run_tracking(kTrackMoves[0], kNominal, open);
  const TrackResult b = run_tracking(kTrackMoves[0], kNominal, closed);
  EXPECT_NEAR(a.max_error, b.max_error, 1e-12);  // the paper's move: the feed-forward exactly
}

TEST(SampledLoop, NoiseIsSeededAndBounded) {
  TrackSetup su;
  su.noise = 2e-4;
  const Parameters<double> plant = mismatched(kNominal, Field::fc, -0.1);
  const TrackResult a = run_tracking(kTrackMoves[0], plant, su), b = run_tracking(kTrackMoves[0], plant, su);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.y, b.y);
  EXPECT_LE(a.peak_voltage, 15.0);
  EXPECT_LE(a.max_move_error, 1e-2);  // measured 6.8e-3 (5e-3 without the noise)
  EXPECT_LE(a.offset, 2e-3);
}

struct GridCase {
  Field f;
  double level;
};

TEST(SampledLoop, MismatchGridMeetsTheTargets) {
  // 4096 counts, 1 kHz, 2 s hold. Asserted: |V| <= 15 V everywhere; at fc -10 % on the paper's
  // move max |y - y*| <= 5e-3; the final offset <= 2e-3 rad in every case (measured <= 1.4e-3,
  // the hold's settling); the motor stuck over the last 0.5 s and the residual oscillation of
  // the stuck link < 8e-3 (measured <= 5.1e-3; the residual target 1e-4 is not met: see
  // docs/tracking.md).
  const GridCase cases[] = {{Field::none, 0}, {Field::fc, -0.2}, {Field::fc, -0.1}, {Field::fc, 0.1},
                            {Field::fc, 0.2}, {Field::b, -0.2},  {Field::b, 0.2},   {Field::Ks, -0.2},
                            {Field::Ks, 0.2}, {Field::JL, -0.2}, {Field::JL, 0.2},  {Field::m, -0.2},
                            {Field::m, 0.2}};
  TrackSetup su;
  for (const auto& mv : kTrackMoves)
    for (const GridCase& c : cases) {
      const TrackResult r = run_tracking(mv, mismatched(kNominal, c.f, c.level), su);
      const std::string what = std::string(mv.name) + " " + field_name(c.f) + " " + std::to_string(c.level);
      ASSERT_TRUE(r.ok) << what << ": " << r.error;
      EXPECT_LE(r.peak_voltage, 15.0) << what;
      EXPECT_LT(r.residual, 8e-3) << what;
      EXPECT_EQ(r.moving_late, 0) << what;  // the motor stays stuck over the last 0.5 s: no hunting
      EXPECT_LE(r.offset, 2e-3) << what;
      if (c.f == Field::fc && c.level == -0.1 && std::string(mv.name) == "paper") {
        EXPECT_LE(r.max_move_error, 5e-3) << what;
      }
    }
}

TEST(SampledLoop, SettlingRemovesTheStaticErrorOfALinkSideMismatch) {
  // Ks and m 20 % off on the 1 rad move: a static error of y that the motor-side disturbance
  // cannot explain. Frozen at t2 the loop leaves 1e-2 rad and more; the hold's settling drives
  // the measured y to y2. Float and double controllers.
  TrackSetup frozen, settled;
  frozen.design.settle_corrections = 0;
  for (const GridCase c : {GridCase{Field::Ks, -0.2}, GridCase{Field::m, 0.2}}) {
    const Parameters<double> plant = mismatched(kNominal, c.f, c.level);
    const TrackResult a = run_tracking(kTrackMoves[2], plant, frozen);
    const TrackResult b = run_tracking(kTrackMoves[2], plant, settled);
    const TrackResult f = run_tracking<float>(kTrackMoves[2], plant, settled);
    ASSERT_TRUE(a.ok && b.ok && f.ok) << field_name(c.f);
    EXPECT_GT(a.offset, 1e-2) << field_name(c.f);  // measured 2.1e-2, 1.3e-2
    EXPECT_LE(b.offset, 2e-3) << field_name(c.f);
    EXPECT_LE(f.offset, 2e-3) << field_name(c.f);
    EXPECT_EQ(b.moving_late, 0);
    EXPECT_EQ(f.moving_late, 0);
    EXPECT_LE(f.peak_voltage, 15.0);
  }
}

}  // namespace
}  // namespace flatarm
