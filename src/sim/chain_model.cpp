// The chain plant's model side: checks, rigid-body dynamics in double, energy, inputs (the
// rigid computed-torque feed-forward).
#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "chain_dynamics.hpp"
#include "flatarm/sim/chain.hpp"
#include "flatarm/sim/chain_feedforward.hpp"

namespace flatarm::sim {

ChainPlant chain_plant(const Parameters<double>& p) {
  ChainPlant c;
  chain::JointFrame<double> f;
  f.axis = Eigen::Vector3d::UnitY();
  chain::LinkInertia<double> l;
  l.mass = p.m;
  l.com = Eigen::Vector3d(0, 0, -p.h);
  l.inertia = Eigen::Matrix3d::Zero();
  l.inertia(1, 1) = p.JL - p.m * p.h * p.h;  // JL is about the joint axis (parallel axes)
  chain::JointDrive<double> d;
  d.Ks = p.Ks;
  d.Jh = p.Jh;
  d.b = p.b;
  d.fc = p.fc;
  d.Km = p.Km;
  d.Kg = p.Kg;
  d.Rm = p.Rm;
  d.eta_g = p.eta_g;
  d.eta_m = p.eta_m;
  c.joints = {f};
  c.links = {l};
  c.drives = {d};
  c.gravity = Eigen::Vector3d(0, 0, p.g);
  return c;
}

namespace {
bool finite(const Eigen::MatrixXd& m) { return m.allFinite(); }
}  // namespace

std::string check_chain_plant(const ChainPlant& plant) {
  const std::size_t n = plant.joints.size();
  if (n == 0) return "has no joints";
  if (plant.links.size() != n || plant.drives.size() != n)
    return "has " + std::to_string(n) + " joints but " + std::to_string(plant.links.size()) + " links and " +
           std::to_string(plant.drives.size()) + " drives";
  if (!plant.gravity.allFinite()) return "gravity is not finite";
  for (std::size_t j = 0; j < n; ++j) {
    const std::string at = "joint " + std::to_string(j) + ": ";
    const auto& f = plant.joints[j];
    const auto& l = plant.links[j];
    const auto& d = plant.drives[j];
    if (!finite(f.origin_R) || !finite(f.origin_p) || !finite(f.axis))
      return at + "origin or axis not finite";
    if (!((f.origin_R.transpose() * f.origin_R - Eigen::Matrix3d::Identity()).norm() < 1e-9))
      return at + "origin rotation is not orthonormal";
    if (!(std::fabs(f.axis.norm() - 1) < 1e-9)) return at + "axis is not a unit vector";
    if (!(l.mass >= 0) || !std::isfinite(l.mass)) return at + "mass must be a finite number >= 0";
    if (!finite(l.com) || !finite(l.inertia)) return at + "centre of mass or inertia not finite";
    if (!((l.inertia - l.inertia.transpose()).norm() <= 1e-12 * (1 + l.inertia.norm())))
      return at + "inertia is not symmetric";
    const struct {
      const char* name;
      double v;
      bool zero_ok;
    } positive[] = {{"Ks", d.Ks, false}, {"Jh", d.Jh, false}, {"b", d.b, true},   {"fc", d.fc, true},
                    {"Km", d.Km, false}, {"Kg", d.Kg, false}, {"Rm", d.Rm, false}};
    for (const auto& p : positive)
      if (!std::isfinite(p.v) || !(p.zero_ok ? p.v >= 0 : p.v > 0))
        return at + p.name + (p.zero_ok ? " must be a finite number >= 0" : " must be a finite number > 0");
    if (!(d.eta_g > 0 && d.eta_g <= 1)) return at + "eta_g must be in (0, 1]";
    if (!(d.eta_m > 0 && d.eta_m <= 1)) return at + "eta_m must be in (0, 1]";
  }
  return {};
}

Eigen::VectorXd rigid_inverse_dynamics(const ChainPlant& plant, const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& q_dot, const Eigen::VectorXd& q_ddot) {
  detail::ChainDynamics dyn(plant);
  Eigen::VectorXd tau(plant.size());
  dyn.kinematics(q.data());
  dyn.newton_euler(q_dot.data(), q_ddot.data(), true, tau.data());
  return tau;
}

Eigen::MatrixXd mass_matrix(const ChainPlant& plant, const Eigen::VectorXd& q) {
  detail::ChainDynamics dyn(plant);
  dyn.kinematics(q.data());
  return dyn.mass_matrix();
}

double chain_energy(const ChainPlant& plant, const std::vector<PlantState>& x) {
  detail::ChainDynamics dyn(plant);
  const int n = plant.size();
  Eigen::VectorXd q(n), qd(n);
  double E = 0;
  for (int j = 0; j < n; ++j) {
    const PlantState& s = x[static_cast<std::size_t>(j)];
    const auto& d = plant.drives[static_cast<std::size_t>(j)];
    q[j] = s.theta + s.alpha;
    qd[j] = s.theta_dot + s.alpha_dot;
    E += 0.5 * d.Jh * s.theta_dot * s.theta_dot + 0.5 * d.Ks * s.alpha * s.alpha;
  }
  dyn.kinematics(q.data());
  return E + dyn.kinetic_energy(qd.data()) + dyn.potential_energy();
}

ChainInput constant_chain_input(InputKind kind, std::vector<double> values) {
  ChainInput in;
  in.kinds.assign(values.size(), kind);
  in.value = [v = std::move(values)](double, double* out) { std::copy(v.begin(), v.end(), out); };
  return in;
}

namespace {

int sign(double v) { return (v > 0) - (v < 0); }

}  // namespace

std::vector<double> sign_changes(const std::function<double(double)>& f, double t1, double t2) {
  constexpr int kGrid = 4096;
  std::vector<double> out;
  double last_t = t1;
  int last_sign = 0;
  for (int k = 1; k < kGrid; ++k) {
    const double t = t1 + (t2 - t1) * k / kGrid;
    const int s = sign(f(t));
    if (s == 0) continue;
    if (last_sign != 0 && s != last_sign) {
      double lo = last_t, hi = t;  // sign(lo) == last_sign, sign(hi) != last_sign
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (sign(f(mid)) == last_sign ? lo : hi) = mid;
      }
      out.push_back(hi);
    }
    last_sign = s;
    last_t = t;
  }
  return out;
}

ChainInput rigid_feedforward_input(const ChainPlant& model, const std::vector<BoundaryPolynomial<double>>& q,
                                   InputKind kind) {
  const int n = model.size();
  ChainInput in;
  in.kinds.assign(static_cast<std::size_t>(n), kind);
  for (const auto& p : q) {
    in.breakpoints.push_back(p.t1());
    in.breakpoints.push_back(p.t2());
    const std::vector<double> b = sign_changes(
        [&p](double t) {
          Jet<double> y{};
          p.evaluate(t, y);
          return y[1];
        },
        p.t1(), p.t2());
    in.breakpoints.insert(in.breakpoints.end(), b.begin(), b.end());
  }
  // Shared state: std::function needs a copyable callable; the workspace is reused per call.
  struct State {
    ChainPlant model;
    std::vector<BoundaryPolynomial<double>> q;
    std::unique_ptr<detail::ChainDynamics> dyn;
    Eigen::VectorXd y, yd, ydd, tau;
  };
  auto s = std::make_shared<State>();
  s->model = model;
  s->q = q;
  s->dyn = std::make_unique<detail::ChainDynamics>(s->model);
  s->y.resize(n);
  s->yd.resize(n);
  s->ydd.resize(n);
  s->tau.resize(n);
  in.value = [s, kind, n](double t, double* out) {
    for (int j = 0; j < n; ++j) {
      Jet<double> jet{};
      s->q[static_cast<std::size_t>(j)].evaluate(t, jet);
      s->y[j] = jet[0];
      s->yd[j] = jet[1];
      s->ydd[j] = jet[2];
    }
    s->dyn->kinematics(s->y.data());
    s->dyn->newton_euler(s->yd.data(), s->ydd.data(), true, s->tau.data());
    for (int j = 0; j < n; ++j) {
      const auto& d = s->model.drives[static_cast<std::size_t>(j)];
      const double w = s->yd[j];
      // Stiff joint: theta = q, so the motor carries the link torque and its own inertia and friction.
      const double tau = s->tau[j] + d.Jh * s->ydd[j] + d.b * w + d.fc * sign(w);
      const double k = d.Kg * d.Km;
      out[j] = kind == InputKind::Torque ? tau : d.Rm * tau / (d.eta_g * d.eta_m * k) + k * w;
    }
  };
  return in;
}

}  // namespace flatarm::sim
