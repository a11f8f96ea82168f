#pragma once
/// @file rigid.hpp
/// The rigid-arm baseline: a motor-angle reference (the same 9th-order polynomial, optionally
/// convolved with an input shaper) and computed torque for an arm with no joint elasticity.

#include "flatarm/parameters.hpp"
#include "flatarm/polynomial.hpp"
#include "shaper.hpp"

namespace flatarm::compare {

/// theta, theta', theta'' of a reference.
struct RigidJet {
  double theta;
  double theta_dot;
  double theta_ddot;
};

/// V for a rigid arm of inertia Jh + JL following the jet: computed torque
///   tau = (Jh + JL) theta'' + b theta' + fc sgn(theta') - m g h sin(theta),
///   V = Rm tau / (eta_g eta_m Kg Km) + Kg Km theta'.
double rigid_voltage(const Parameters<double>& p, const RigidJet& r);

/// The polynomial reference convolved with the shaper's impulses:
///   theta_s(t) = sum_i a_i p(t - t_i), and likewise for each derivative (the convolution
/// commutes with differentiation). Outside [t1, t2] the polynomial holds its end jets, so the
/// shaped move ends at t2 + shaper.duration().
class ShapedReference {
 public:
  ShapedReference(const BoundaryPolynomial<double>& poly, Shaper shaper);
  RigidJet at(double t) const;
  double end_time() const { return poly_.t2() + shaper_.duration(); }
  const Shaper& shaper() const { return shaper_; }

 private:
  BoundaryPolynomial<double> poly_;
  Shaper shaper_;
};

}  // namespace flatarm::compare
