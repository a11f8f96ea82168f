// libFuzzer target: random parameters, boundary jets and times -> Generator::plan + sample.
// Checks, for float and double: no crash or UB (ASan/UBSan); plan() returns exactly the
// status code its documentation promises, in the documented order; a failed plan leaves the
// generator unchanged; a successful one reproduces its held jets exactly at t1 and t2,
// reports the right Phase for every t, and, inside the sane domain below, gives finite outputs.

#include <cmath>
#include <cstdint>
#include <cstring>

#include "flatarm/flatarm.hpp"
#include "fuzz_bytes.hpp"

namespace {

using flatarm::fuzz::Bytes;
using flatarm::fuzz::fail;

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

/// Equal as numbers (-0 == +0: Horner at x = 0 may turn a -0 coefficient into +0).
template <class S>
bool same_jet(const flatarm::Jet<S>& a, const flatarm::Jet<S>& b) {
  for (std::size_t r = 0; r < a.size(); ++r)
    if (!(a[r] == b[r])) return false;
  return true;
}

template <class S>
bool finite_sample(const flatarm::Sample<S>& s) {
  for (S v : s.y)
    if (!std::isfinite(v)) return false;
  const flatarm::MotionState<S>& x = s.x;
  for (S v : {x.theta, x.theta_dot, x.alpha, x.alpha_dot, x.theta_ddot, x.alpha_ddot, x.torque, x.current,
              x.voltage})
    if (!std::isfinite(v)) return false;
  return true;
}

/// Moves a physicist would plan: parameters within 2^+-8 of Table 1, boundary values up to
/// 1e3, 1 ms <= t2 - t1 <= 1e6 s, |t1| <= 1e6 s. There every output must be finite.
template <class S>
bool sane(const flatarm::Parameters<S>& p, const typename flatarm::Generator<S>::Boundary& from,
          const typename flatarm::Generator<S>::Boundary& to, S t1, S t2) {
  const auto ref = flatarm::Parameters<S>::table1();
  for (std::size_t i = 0; i < flatarm::kParameterCount; ++i) {
    const auto& info = flatarm::kFields[i];
    const double v = double(flatarm::field_value(p, info.field));
    const double r = double(flatarm::field_value(ref, info.field));
    if (!(std::fabs(v) <= std::fabs(r) * 256.0 && std::fabs(v) >= std::fabs(r) / 256.0)) return false;
  }
  for (std::size_t r = 0; r < from.size(); ++r)
    if (!(std::fabs(double(from[r])) <= 1e3 && std::fabs(double(to[r])) <= 1e3)) return false;
  const double T = double(t2) - double(t1);
  return std::fabs(double(t1)) <= 1e6 && T >= 1e-3 && T <= 1e6;
}

template <class S>
void fuzz_generator(Bytes& in) {
  using Gen = flatarm::Generator<S>;
  using flatarm::Phase;
  using flatarm::Result;
  auto p = flatarm::Parameters<S>::table1();
  for (std::size_t i = 0; i < flatarm::kParameterCount; ++i)
    if (const auto& info = flatarm::kFields[i]; in.byte() % 4 == 0)
      flatarm::field_ref(p, info.field) = S(in.number(double(flatarm::field_value(p, info.field))));
  typename Gen::Boundary from{}, to{};
  from[0] = S(in.number(0.1));
  to[0] = S(in.number(1.0));
  for (std::size_t r = 1; r < from.size(); ++r) {
    if (in.byte() % 3 == 0) from[r] = S(in.number(0.5));
    if (in.byte() % 3 == 0) to[r] = S(in.number(0.5));
  }
  const S t1 = (in.byte() % 2 == 0) ? S(0) : S(in.number(1.0));
  const S t2 = (in.byte() % 2 == 0) ? S(t1 + S(in.number(1.0))) : S(in.number(1.0));

  Gen gen;
  if (!gen.plan_rest_to_rest(flatarm::Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok())
    fail("the paper's move does not plan");
  const Gen before = gen;
  const flatarm::Status st = gen.plan(p, from, to, t1, t2);

  // The documented order: parameters, then the model's derived constants (Model::make), then
  // times, then the interval, then the boundaries.
  const flatarm::Status check = flatarm::validate(p);
  flatarm::Model<S> md{};
  const flatarm::Status model_check = check.ok() ? flatarm::Model<S>::make(p, md) : check;
  bool finite_from = true;
  for (std::size_t r = 0; r < from.size(); ++r)
    finite_from = finite_from && std::isfinite(from[r]) && std::isfinite(to[r]);
  if (!check.ok()) {
    if (st.result != check.result || st.field != check.field)
      fail("invalid parameters not reported as InvalidParameter naming the first bad field");
  } else if (!model_check.ok()) {
    if (st != model_check || !flatarm::is_range_error(st.result))
      fail("a derived model constant out of range not reported as its range result");
  } else if (!std::isfinite(t1) || !std::isfinite(t2)) {
    if (st.result != Result::NonFiniteTime) fail("non-finite time not reported as NonFiniteTime");
  } else if (!(t2 > t1)) {
    if (st.result != Result::EmptyInterval) fail("t2 <= t1 not reported as EmptyInterval");
  } else if (!finite_from) {
    if (st.result != Result::NonFiniteBoundary) fail("non-finite boundary not reported as NonFiniteBoundary");
  } else if (st.result != Result::Ok && !flatarm::is_range_error(st.result) &&
             st.result != Result::EmptyInterval) {
    fail("valid input gave an undocumented status");
  }
  if (st.ok() != (st.result == Result::Ok)) fail("Status::ok() disagrees with result");

  if (!st.ok()) {
    if (!same_bits(gen.polynomial().coefficients(), before.polynomial().coefficients()) ||
        !same_bits(gen.polynomial().start_jet(), before.polynomial().start_jet()) ||
        !same_bits(gen.polynomial().end_jet(), before.polynomial().end_jet()) ||
        !same_bits(gen.polynomial().t1(), before.polynomial().t1()) ||
        !same_bits(gen.polynomial().t2(), before.polynomial().t2()) ||
        !same_bits(gen.model(), before.model()))
      fail("a failed plan changed the generator");
    if (sane(p, from, to, t1, t2) && check.ok()) fail("a sane move failed to plan");
    return;
  }
  if (!same_bits(gen.polynomial().t1(), t1) || !same_bits(gen.polynomial().t2(), t2))
    fail("t1/t2 not stored");
  // A plan that succeeds has a finite feed-forward everywhere (derived quantities are checked).
  for (const S t : {t1, S(t1 + S(0.5) * (t2 - t1)), t2, S(t2 + S(1))}) {
    flatarm::Sample<S> at{};
    gen.sample(t, at);
    if (!std::isfinite(at.x.voltage) || !std::isfinite(at.x.current) || !std::isfinite(at.x.theta))
      fail("a successful plan gave a non-finite feed-forward");
  }

  const bool in_domain = sane(p, from, to, t1, t2);
  flatarm::Sample<S> s{};
  // The ends reproduce the held jets exactly: no jump when the phase changes.
  if (gen.sample(t1, s) != Phase::Moving || !same_jet(s.y, gen.polynomial().start_jet()))
    fail("sample(t1) is not the start jet");
  if (gen.sample(t2, s) != Phase::Moving || !same_jet(s.y, gen.polynomial().end_jet()))
    fail("sample(t2) is not the end jet");
  if (in_domain) {
    for (std::size_t r = 0; r < from.size(); ++r) {
      const S tol = S(1e-3) * std::fmax(S(1), std::fabs(from[r]) + std::fabs(to[r]));
      if (!(std::fabs(gen.polynomial().start_jet()[r] - from[r]) <= tol) ||
          !(std::fabs(gen.polynomial().end_jet()[r] - to[r]) <= tol))
        fail("the boundary jets are not met");
    }
  }
  const S probes[] = {t1,
                      t2,
                      S(t1 + (t2 - t1) / S(2)),
                      S(t1 - S(1)),
                      S(t2 + S(1)),
                      S(in.number(1.0)),
                      S(in.number(1.0)),
                      std::numeric_limits<S>::quiet_NaN(),
                      std::numeric_limits<S>::infinity()};
  for (const S t : probes) {
    const Phase ph = gen.sample(t, s);
    const Phase want = !std::isfinite(t) ? Phase::InvalidTime
                       : t < t1          ? Phase::Before
                       : t > t2          ? Phase::After
                                         : Phase::Moving;
    if (ph != want || s.phase != ph) fail("wrong phase");
    if (!same_bits(s.t, t)) fail("sample time not stored");
    if (ph == Phase::Before && !same_jet(s.y, gen.polynomial().start_jet())) fail("start jet not held");
    if (ph == Phase::After && !same_jet(s.y, gen.polynomial().end_jet())) fail("end jet not held");
    if (in_domain && ph != Phase::InvalidTime && !finite_sample(s))
      fail("non-finite output in the sane domain");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  if (in.byte() % 2 == 0)
    fuzz_generator<double>(in);
  else
    fuzz_generator<float>(in);
  return 0;
}
