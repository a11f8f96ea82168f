// The one status vocabulary (every Result described, Status small and trivially copyable), the
// field table (names, defaults, rules and accessors round trip), and plans refused because a
// quantity derived from valid, finite inputs overflows or underflows.

#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <type_traits>

#include "flatarm/generator.hpp"
#include "flatarm_test.hpp"

namespace flatarm {
namespace {

TEST(Status, EveryResultIsDescribedOnceAndStatusStaysSmall) {
  std::set<std::string> seen;
  for (int k = 0; k <= static_cast<int>(kLastResult); ++k) {
    const Result r = static_cast<Result>(k);
    const std::string text = describe(r);
    EXPECT_FALSE(text.empty()) << k;
    EXPECT_NE(text, "unknown result") << k;
    EXPECT_TRUE(seen.insert(text).second) << "two results share '" << text << "'";
    EXPECT_EQ(std::string(describe(Status{r})), text);
    EXPECT_EQ(Status{r}.ok(), r == Result::Ok);
  }
  EXPECT_STREQ(describe(static_cast<Result>(static_cast<int>(kLastResult) + 1)), "unknown result");
  // The parameter results read as the rule they break.
  EXPECT_STREQ(describe(Result::ParameterNotPositive), describe(Rule::Positive));
  EXPECT_STREQ(describe(Result::ParameterNegative), describe(Rule::NonNegative));
  EXPECT_STREQ(describe(Result::ParameterNotEfficiency), describe(Rule::Efficiency));
  EXPECT_STREQ(describe(Result::ParameterNotFinite), describe(Rule::Finite));
  static_assert(std::is_trivially_copyable_v<Status>);
  static_assert(sizeof(Status) == 4);  // one register (plan() speed)
  constexpr Status def{};
  static_assert(def.ok() && def.field == Field::none && def.segment == -1 && def.joint == -1);
  // The bit-fields hold every index a Sequence or a chain can report, and -1.
  for (int seg : {-1, 0, 1, 31, Status::kMaxSegment})
    for (int joint : {-1, 0, 6, Status::kMaxJoint}) {
      const Status st{Result::EmptyInterval, Field::Ks, seg, joint};
      EXPECT_EQ(st.segment, seg);
      EXPECT_EQ(st.joint, joint);
      EXPECT_EQ(st.field, Field::Ks);
      EXPECT_EQ(st.result, Result::EmptyInterval);
      EXPECT_NE(st, (Status{Result::EmptyInterval, Field::Ks, seg, joint == 0 ? 1 : 0}));
    }
}

template <class Scalar>
class FieldTableTest : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(FieldTableTest, Scalars);

TYPED_TEST(FieldTableTest, NamesDefaultsRulesAndMembersRoundTrip) {
  using S = TypeParam;
  const ParameterSet<S> table1{};
  EXPECT_EQ(kFields.size(), kFieldCount);
  for (std::size_t i = 0; i < kFields.size(); ++i) {
    const FieldInfo& info = kFields[i];
    SCOPED_TRACE(info.name);
    EXPECT_EQ(static_cast<std::size_t>(info.field), i);  // table order is the enum's
    EXPECT_EQ(field_from_name(info.name), info.field);
    EXPECT_STREQ(field_name(info.field), info.name);
    EXPECT_EQ(field_value(table1, info.field), S(info.default_value));
    EXPECT_EQ(is_amplifier_field(info.field), i >= kParameterCount);
    // Writing a field changes that member only.
    ParameterSet<S> p = table1;
    field_ref(p, info.field) = S(-1234.5);
    for (const FieldInfo& other : kFields)
      EXPECT_EQ(field_value(p, other.field),
                other.field == info.field ? S(-1234.5) : field_value(table1, other.field));
    // cast() carries every field.
    const ParameterSet<double> d = p.template cast<double>();
    for (const FieldInfo& other : kFields)
      EXPECT_EQ(field_value(d, other.field), double(field_value(p, other.field)));
    // The rule from the table decides validation, of the struct that holds the field.
    const Status st = validate(p);
    EXPECT_EQ(st, is_amplifier_field(info.field) ? validate(p.amplifier) : validate(p.arm));
    if (info.rule == Rule::Finite) {
      EXPECT_TRUE(st.ok());
    } else {
      EXPECT_EQ(st.field, info.field);
      EXPECT_EQ(st.result, info.rule == Rule::NonNegative ? Result::ParameterNegative
                           : info.rule == Rule::Positive  ? Result::ParameterNotPositive
                                                          : Result::ParameterNotEfficiency);
    }
  }
  EXPECT_EQ(field_from_name("mass"), Field::none);
  EXPECT_EQ(field_from_name(""), Field::none);
  // The Table 1 values as printed (independent of the table).
  EXPECT_EQ(table1.arm.m, S(0.403));
  EXPECT_EQ(table1.arm.Ks, S(1.61));
  EXPECT_EQ(table1.arm.fc, S(1.734));
  EXPECT_EQ(table1.arm.g, S(-9.81));
  EXPECT_EQ(table1.amplifier.vmax, S(15));
  EXPECT_EQ(table1.amplifier.imax, S(3));
  // vmax and imax are not physics: Parameters holds the table's first kParameterCount fields.
  static_assert(sizeof(Parameters<S>) == kParameterCount * sizeof(S));
  static_assert(sizeof(Amplifier<S>) == (kFieldCount - kParameterCount) * sizeof(S));
}

/// A case of valid, finite inputs whose derived quantity is out of range in Scalar.
template <class S>
struct RangeCase {
  const char* name;
  Field f1;
  S v1;
  Field f2;
  S v2;
  S y2;  ///< target (rest to rest from 0 in `T`)
  S T;
  Result expected;
};

template <class S>
std::vector<RangeCase<S>> range_cases() {
  constexpr bool dbl = std::is_same_v<S, double>;
  // Exponents chosen so that every input is far inside the type's range, but a product is not.
  const S big = dbl ? S(1e300) : S(1e30), huge = dbl ? S(1e308) : S(3e38);
  const S tiny = dbl ? S(1e-300) : S(1e-30), deep = dbl ? S(1e-30) : S(1e-20);
  const S sub = dbl ? S(1e-310) : S(1e-40);  // positive subnormal: valid, 1/x overflows
  const S k = dbl ? S(1e200) : S(1e20);
  return {
      {"m g h overflows", Field::m, big, Field::h, S(1e10), S(0.06), S(1), Result::GravityTorqueOutOfRange},
      {"m g h underflows", Field::m, tiny, Field::h, deep, S(0.06), S(1), Result::GravityTorqueOutOfRange},
      {"1/Ks overflows", Field::Ks, sub, Field::none, S(0), S(0.06), S(1), Result::ComplianceOutOfRange},
      {"JL/Ks underflows", Field::Ks, huge, Field::JL, deep, S(0.06), S(1), Result::DeflectionGainOutOfRange},
      {"Kg Km overflows", Field::Kg, k, Field::Km, k, S(0.06), S(1), Result::MotorGainOutOfRange},
      {"eta_g eta_m Kg Km underflows", Field::eta_g, dbl ? S(1e-200) : S(1e-30), Field::eta_m,
       dbl ? S(1e-200) : S(1e-30), S(0.06), S(1), Result::MotorGainOutOfRange},
      {"Rm/(Kg Km) overflows", Field::Rm, huge, Field::none, S(0), S(0.06), S(1),
       Result::VoltageGainOutOfRange},
      {"polynomial overflows", Field::none, S(0), Field::none, S(0), huge / S(10), S(1),
       Result::PolynomialOutOfRange},
      {"voltage overflows", Field::Jh, huge, Field::none, S(0), S(1), S(1), Result::FeedForwardOutOfRange},
  };
}

template <class Scalar>
class RangeTest : public ::testing::Test {};
TYPED_TEST_SUITE(RangeTest, Scalars);

TYPED_TEST(RangeTest, DerivedQuantitiesOutOfRangeAreNamedAndLeaveThePlan) {
  using S = TypeParam;
  for (const RangeCase<S>& c : range_cases<S>()) {
    SCOPED_TRACE(c.name);
    Parameters<S> p = Parameters<S>::table1();
    if (c.f1 != Field::none) field_ref(p, c.f1) = c.v1;
    if (c.f2 != Field::none) field_ref(p, c.f2) = c.v2;
    ASSERT_TRUE(validate(p).ok()) << "every input is valid";
    Generator<S> gen;
    ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
    const Status st = gen.plan_rest_to_rest(p, S(0), c.y2, S(0), c.T);
    EXPECT_EQ(st.result, c.expected) << describe(st);
    EXPECT_TRUE(is_range_error(st.result));
    EXPECT_EQ(gen.polynomial().t2(), S(1));  // unchanged
    EXPECT_EQ(gen.model().mgh, Model<S>::from(Parameters<S>::table1()).mgh);

    // The refusal is real: without the checks, the model or the feed-forward is broken.
    const Model<S> md = Model<S>::from(p);
    const bool flushed = (md.mgh == S(0) && p.h != S(0)) || md.alpha_per_yddot == S(0) ||
                         md.amps_per_nm == S(0) || md.volts_per_nm == S(0);
    bool broken = flushed || !std::isfinite(md.mgh) || !std::isfinite(md.inv_Ks) ||
                  !std::isfinite(md.k_emf) || !std::isfinite(md.volts_per_nm);
    BoundaryPolynomial<S> poly;
    const Result built = poly.build_rest_to_rest(S(0), c.y2, S(0), c.T);
    broken = broken || built != Result::Ok;
    if (!broken) {
      const FeedForward<BoundaryPolynomial<S>, Model<S>> unchecked(poly, md);
      for (int i = 0; i <= 1000 && !broken; ++i) {
        Sample<S> s;
        unchecked.sample(c.T * S(i) / S(1000), s);
        broken = !std::isfinite(s.x.voltage) || !std::isfinite(s.x.current) || !std::isfinite(s.x.torque);
      }
    }
    EXPECT_TRUE(broken) << "the unchecked feed-forward would have been fine";
  }
}

TYPED_TEST(RangeTest, LargeButRepresentableInputsStillPlan) {
  using S = TypeParam;
  constexpr bool dbl = std::is_same_v<S, double>;
  Parameters<S> p = Parameters<S>::table1();
  p.m = dbl ? S(1e100) : S(1e10);
  p.Ks = dbl ? S(1e100) : S(1e10);
  p.Jh = dbl ? S(1e-100) : S(1e-10);
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(p, S(0), S(3), S(0), S(0.5)).ok());
  for (int i = 0; i <= 100; ++i) {
    Sample<S> s;
    gen.sample(S(0.5) * S(i) / S(100), s);
    ASSERT_TRUE(std::isfinite(s.x.voltage) && std::isfinite(s.x.current)) << i;
  }
  // Near the end of the range the cheap bound in plan() cannot decide and the exact one does:
  // the plan succeeds, equals the polynomial built directly, and its feed-forward is finite.
  Parameters<S> heavy = Parameters<S>::table1();
  heavy.Jh = dbl ? S(1e295) : S(1e30);
  Generator<S> edge;
  ASSERT_TRUE(edge.plan_rest_to_rest(heavy, S(0), S(1), S(0), S(1)).ok());
  BoundaryPolynomial<S> direct;
  ASSERT_EQ(direct.build_rest_to_rest(S(0), S(1), S(0), S(1)), Result::Ok);
  EXPECT_EQ(std::memcmp(&edge.polynomial(), &direct, sizeof direct), 0);
  for (int i = 0; i <= 100; ++i) {
    Sample<S> s;
    edge.sample(S(i) / S(100), s);
    ASSERT_TRUE(std::isfinite(s.x.voltage) && std::isfinite(s.x.current)) << i;
  }
  // A boundary derivative that overflows only after scaling by the duration.
  typename Generator<S>::Boundary from{}, to{};
  to[0] = S(1);
  to[4] = dbl ? S(1e300) : S(1e35);
  EXPECT_EQ(gen.plan(Parameters<S>::table1(), from, to, S(0), S(1e3)).result, Result::PolynomialOutOfRange);
  to[4] = std::numeric_limits<S>::infinity();
  EXPECT_EQ(gen.plan(Parameters<S>::table1(), from, to, S(0), S(1)).result, Result::NonFiniteBoundary);
}

}  // namespace
}  // namespace flatarm
