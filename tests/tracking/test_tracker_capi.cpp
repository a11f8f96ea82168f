// The C interface of the tracker (flatarm/c/tracker.h): the same numbers as the C++ Tracker,
// the design defaults, bad designs and NULL arguments, float and double.
#include <gtest/gtest.h>

#include <cmath>

#include "flatarm/c/tracker.h"
#include "flatarm/generator.hpp"
#include "flatarm/hold.hpp"
#include "flatarm/tracker.hpp"

namespace {

TEST(TrackerCApi, MatchesTheCppTrackerInFloat) {
  flatarm_generator_f gen;
  flatarm_params_f p;
  flatarm_params_default_f(&p);
  flatarm_generator_init_f(&gen);
  ASSERT_EQ(flatarm_plan_rest_to_rest_f(&gen, &p, 0.0f, 0.06f, 0.0f, 1.0f, nullptr), FLATARM_OK);
  flatarm_tracker_f trk;
  ASSERT_EQ(flatarm_tracker_init_f(&trk, &gen, nullptr), FLATARM_TRACKER_OK);

  flatarm::Generatorf g;
  ASSERT_TRUE(g.plan_rest_to_rest(flatarm::Parameters<float>::table1(), 0.0f, 0.06f, 0.0f, 1.0f).ok());
  flatarm::Tracker<float> t;
  ASSERT_EQ(t.configure(g.model(), flatarm::TrackerDesign<float>{}, 0.06f), flatarm::TrackerResult::Ok);
  for (int k = 0; k < 1500; ++k) {
    const float tk = float(k) * 1e-3f, theta = tk * 0.07f, alpha = -0.008f;
    flatarm_tracker_output_f c;
    flatarm::TrackerOutput<float> cpp;
    const flatarm_phase pc = flatarm_track_f(&trk, &gen, tk, theta, alpha, &c);
    const flatarm::Phase pp = flatarm::track(g, t, tk, theta, alpha, cpp);
    ASSERT_EQ(int(pc), int(pp));
    ASSERT_EQ(c.voltage, cpp.voltage) << k;
    ASSERT_EQ(c.error, cpp.error) << k;
    ASSERT_EQ(c.saturated, cpp.saturated ? 1 : 0);
  }
  flatarm_values_f v;
  flatarm::Sample<float> s{};
  EXPECT_EQ(flatarm_sample_hold_f(&gen, 0.25f, 1e-3f, &v), FLATARM_PHASE_MOVING);
  flatarm::sample_hold(g, 0.25f, 1e-3f, s);
  EXPECT_EQ(v.t, s.t);
  EXPECT_EQ(v.voltage, s.x.voltage);
  EXPECT_EQ(v.theta, s.x.theta);
}

TEST(TrackerCApi, DoubleDesignAndReset) {
  flatarm_generator_d gen;
  flatarm_params_d p;
  flatarm_params_default_d(&p);
  flatarm_generator_init_d(&gen);
  ASSERT_EQ(flatarm_plan_rest_to_rest_d(&gen, &p, 0.0, 1.0, 0.0, 1.0, nullptr), FLATARM_OK);
  flatarm_tracker_design_d d;
  flatarm_tracker_design_default_d(&d);
  const flatarm::TrackerDesign<double> cpp{};
  EXPECT_EQ(d.rate, cpp.rate);
  EXPECT_EQ(d.poles[4], cpp.poles[4]);
  EXPECT_EQ(d.vmax, cpp.vmax);
  d.poles[0] = 10;
  flatarm_tracker_d trk;
  ASSERT_EQ(flatarm_tracker_init_d(&trk, &gen, &d), FLATARM_TRACKER_OK);
  flatarm_values_d at;
  flatarm_sample_d(&gen, 0.5, &at);
  const double q = 2 * M_PI / 4096;  // the motor 3 counts behind the plan
  flatarm_tracker_output_d a, b;
  flatarm_track_d(&trk, &gen, 0.5, at.theta - 3 * q, at.alpha, &a);
  flatarm_track_d(&trk, &gen, 0.501, at.theta - 3 * q, at.alpha, &b);
  flatarm_tracker_reset_d(&trk);
  flatarm_tracker_output_d again;
  flatarm_track_d(&trk, &gen, 0.5, at.theta - 3 * q, at.alpha, &again);
  EXPECT_EQ(again.voltage, a.voltage);
  EXPECT_NE(b.voltage, a.voltage);
  EXPECT_GT(a.feedback, 0.0);  // pushes the motor forward
  EXPECT_EQ(a.saturated, 0);
}

TEST(TrackerCApi, BadDesignAndNullArguments) {
  flatarm_generator_f gen;
  flatarm_generator_init_f(&gen);
  flatarm_tracker_design_f d;
  flatarm_tracker_design_default_f(&d);
  d.rate = -1;
  flatarm_tracker_f trk;
  EXPECT_EQ(flatarm_tracker_init_f(&trk, &gen, &d), FLATARM_TRACKER_INVALID_DESIGN);
  EXPECT_EQ(flatarm_tracker_init_f(nullptr, &gen, nullptr), FLATARM_TRACKER_NULL_ARGUMENT);
  EXPECT_EQ(flatarm_tracker_init_f(&trk, nullptr, nullptr), FLATARM_TRACKER_NULL_ARGUMENT);
  ASSERT_EQ(flatarm_tracker_init_f(&trk, &gen, nullptr), FLATARM_TRACKER_OK);
  flatarm_tracker_output_f out;
  out.voltage = 99;
  EXPECT_EQ(flatarm_track_f(nullptr, &gen, 0, 0, 0, &out), FLATARM_PHASE_INVALID_TIME);
  EXPECT_EQ(out.voltage, 0.0f);
  EXPECT_EQ(flatarm_track_f(&trk, &gen, 0, 0, 0, nullptr), FLATARM_PHASE_INVALID_TIME);
  EXPECT_EQ(flatarm_sample_hold_f(nullptr, 0, 1e-3f, nullptr), FLATARM_PHASE_INVALID_TIME);
  flatarm_values_f v;
  EXPECT_EQ(flatarm_sample_hold_f(&gen, 0, 0, &v), FLATARM_PHASE_INVALID_TIME);
  EXPECT_STREQ(flatarm_tracker_result_name(FLATARM_TRACKER_OK), "ok");
  EXPECT_STREQ(flatarm_tracker_result_name(FLATARM_TRACKER_NULL_ARGUMENT), "null argument");
  flatarm_tracker_reset_f(nullptr);  // no crash
}

}  // namespace
