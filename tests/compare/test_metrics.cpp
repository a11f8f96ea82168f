// The metrics on synthetic traces whose answers are known.
#include <gtest/gtest.h>

#include <cmath>

#include "flatarm_test.hpp"
#include "metrics.hpp"
#include "study.hpp"

namespace fc = flatarm::compare;

TEST(CompareMetrics, KnownTrace) {
  // Move [0, 1]: y = y_ref + 0.01 sin(2 pi t) (max 0.01, RMS 0.01/sqrt 2); then a 3e-4
  // oscillation about y2 + 5e-5 for 2 s.
  fc::Trace tr;
  const double y2 = 0.06;
  for (int i = 0; i <= 3000; ++i) {
    const double t = i * 1e-3;
    tr.t.push_back(t);
    tr.y_ref.push_back(t < 1 ? y2 * t : y2);
    tr.y.push_back(t <= 1 ? y2 * t + 0.01 * std::sin(2 * M_PI * t)
                          : y2 + 5e-5 + 3e-4 * std::cos(2 * M_PI * 3 * t));
    tr.V.push_back(t < 0.5 ? -7.0 : 2.0);
  }
  const fc::Metrics m = fc::measure(tr, 1.0, y2);
  EXPECT_NEAR(m.max_error, 0.01, 1e-7);
  EXPECT_NEAR(m.rms_error, 0.01 / std::sqrt(2.0), 1e-5);
  EXPECT_NEAR(m.residual, 3e-4, 1e-9);
  EXPECT_NEAR(m.offset, 5e-5, 1e-9);
  EXPECT_EQ(m.settling, -1.0);  // the oscillation never enters the 1e-4 band
  EXPECT_EQ(m.peak_voltage, 7.0);
  // With a looser band it settles at the end of the move's last excursion.
  const fc::Metrics loose = fc::measure(tr, 1.0, y2, 0.011);
  EXPECT_GE(loose.settling, 0.0);
  EXPECT_LT(loose.settling, 1.0);
  // Inside the band only for the last 0.5 s: not settled with the default 1 s hold.
  fc::Trace late = tr;
  for (std::size_t i = 0; i < late.t.size(); ++i)
    if (late.t[i] > 2.5) late.y[i] = y2;
  EXPECT_EQ(fc::measure(late, 1.0, y2).settling, -1.0);
  EXPECT_NEAR(fc::measure(late, 1.0, y2, 1e-4, 0.4).settling, 2.5, 2e-3);
}

TEST(CompareGrid, OrderAndSize) {
  fc::GridOptions q;
  q.quick = true;
  const auto quick = fc::grid(q);
  ASSERT_EQ(quick.size(), 7u * (1 + 5 * 2));  // strategies x (exact + 5 parameters x 2 levels)
  EXPECT_EQ(quick[0].mismatch.param, flatarm::Field::none);
  EXPECT_EQ(quick[0].strategy, fc::StrategyKind::Flat);
  EXPECT_EQ(fc::mismatch_label(quick[7].mismatch), "Ks-20%");
  EXPECT_EQ(fc::grid({}).size(), 3u * 7u * (1 + 5 * 4));
  const auto p = fc::plant_for(flatarm::Parameters<double>::table1(), {flatarm::Field::Ks, -0.2});
  EXPECT_NEAR(p.Ks, 1.61 * 0.8, 1e-15);
}
