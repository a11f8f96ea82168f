// The estimator: least squares on the motor and link equations, both of them linear in the
// unknowns, after one Gaussian filter g (zero phase) is applied to both sides. The filter's
// derivatives carry the time derivatives, (g * x)'' = g'' * x, so no derivative of the
// quantized angles is ever taken:
//   motor (while sliding, sign s):  Jh g''*theta + b g'*theta + fc s - Ks g*alpha
//                                     = G g*V - G Kg Km g'*theta
//   link (always):                  JL g''*y + Ks g*alpha - m g h g*sin(y) = 0
// with G = eta_g eta_m Kg Km / Rm known from the datasheet constants. The motor rows fix the
// scale (Ks in N m/rad); the link rows add JL/Ks and m g h/Ks. The voltage is integrated
// against g exactly as the zero-order hold it is. Beside the filtered rows, every whole slide
// of the motor gives one more row, the motor equation integrated against a smooth weight that
// spans the slide: far less quantization noise per unit of fc, which the feed-forward needs
// most precisely. Each row is weighted by the inverse of its quantization noise.
#include <Eigen/Dense>

#include <algorithm>
#include <cstdio>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "identify.hpp"

namespace flatarm::identify {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Filter width: ~40 Hz of bandwidth, above the motor's electrical-mechanical pole
/// (Jh / (b + G Kg Km), about 7 ms for Table 1) so that Jh shows.
constexpr double kSigma = 4e-3;
constexpr double kSigmaLink = 8e-3;
constexpr double kHalfWidth = 6.0;       // kernel truncated at +-6 sigma (tails below 1e-8)
constexpr double kSlideRate = 0.1;       // |theta'| above which the motor is sliding [rad/s]
constexpr double kMinAlphaRange = 2e-3;  // alpha must move more than this [rad] (~1.3 counts)
constexpr double kMaxRelativeError = 0.5;
constexpr int kIvPasses = 2;
/// Slides: the modulating function's support starts and ends this far (in sigma) inside a run
/// of sliding rows; the filtered data blur a stick over about 2 sigma, the simulation's stick
/// times are exact for the simulated plant.
constexpr double kSlideMarginData = 3.0;
constexpr double kSlideMarginSim = 0.5;
constexpr double kSlideMin = 0.02;  // shortest support used [s]

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

struct Filtered {
  std::vector<std::size_t> idx;                 // sample of each filtered row
  std::vector<double> th1, th2, al, y2, sn, V;  // g'*theta, g''*theta, g*alpha, g''*y, g*sin y, g*V
};

double phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

}  // namespace

namespace {

/// The filtered signals at every sample whose +-6 sigma window lies inside the record.
Filtered filter(const Recording& r, double sigma) {
  const std::size_t n = r.size();
  const double H = kHalfWidth * sigma;
  Filtered f;
  std::vector<double> y(n), sy(n);
  for (std::size_t k = 0; k < n; ++k) y[k] = r.theta[k] + r.alpha[k], sy[k] = std::sin(y[k]);
  const double c0 = 1 / (sigma * std::sqrt(2 * kPi)), s2 = sigma * sigma;
  // On a uniform grid (the usual case) the kernel samples are the same for every row.
  const double step = (r.t[n - 1] - r.t[0]) / double(n - 1);
  bool uniform = true;
  for (std::size_t k = 0; k + 1 < n && uniform; ++k)
    uniform = std::fabs(r.t[k + 1] - r.t[k] - step) <= 1e-9 * step;
  std::vector<double> k0, k1, k2, kv;
  std::size_t K = 0;
  if (uniform) {
    K = static_cast<std::size_t>(std::floor(H / step + 1e-9));
    for (std::size_t jj = 0; jj <= 2 * K; ++jj) {
      const double u = (double(K) - double(jj)) * step;  // t_i - t_j for j = i - K + jj
      const double w = (jj == 0 || jj == 2 * K) ? 0.5 * step : step;
      const double g0 = c0 * std::exp(-0.5 * u * u / s2);
      k0.push_back(w * g0);
      k1.push_back(w * -u / s2 * g0);
      k2.push_back(w * (u * u / (s2 * s2) - 1 / s2) * g0);
      kv.push_back(jj < 2 * K ? phi(u / sigma) - phi((u - step) / sigma) : 0.0);
    }
  }
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ti = r.t[i];
    if (ti - H < r.t[0] || ti + H > r.t[n - 1]) continue;
    double a1 = 0, a2 = 0, al = 0, b2 = 0, sn = 0, V = 0;
    if (uniform) {
      if (i < K || i + K >= n) continue;
      const std::size_t j0 = i - K;
      for (std::size_t jj = 0; jj <= 2 * K; ++jj) {
        const std::size_t j = j0 + jj;
        const double dth = r.theta[j] - r.theta[i];
        a1 += k1[jj] * dth;
        a2 += k2[jj] * dth;
        b2 += k2[jj] * (y[j] - y[i]);
        al += k0[jj] * r.alpha[j];
        sn += k0[jj] * sy[j];
        V += kv[jj] * r.voltage[j];
      }
    } else {
      while (r.t[lo] < ti - H) ++lo;
      while (hi + 1 < n && r.t[hi + 1] <= ti + H) ++hi;
      double upper = phi((ti - r.t[lo]) / sigma);
      for (std::size_t j = lo; j <= hi; ++j) {
        const double u = ti - r.t[j];
        const double w = 0.5 * (r.t[std::min(j + 1, hi)] - r.t[j > lo ? j - 1 : lo]);
        const double g0 = c0 * std::exp(-0.5 * u * u / s2);
        // d/dt (g * x)(t) = (g' * x)(t), g' the derivative in its argument u = t - s.
        const double g1 = -u / s2 * g0, g2 = (u * u / (s2 * s2) - 1 / s2) * g0;
        // Differences from the centre sample: the truncated kernels see no offset.
        a1 += w * g1 * (r.theta[j] - r.theta[i]);
        a2 += w * g2 * (r.theta[j] - r.theta[i]);
        b2 += w * g2 * (y[j] - y[i]);
        al += w * g0 * r.alpha[j];
        sn += w * g0 * sy[j];
        if (j < hi) {
          const double lower = phi((ti - r.t[j + 1]) / sigma);
          V += r.voltage[j] * (upper - lower);
          upper = lower;
        }
      }
    }
    f.idx.push_back(i);
    f.th1.push_back(a1);
    f.th2.push_back(a2);
    f.al.push_back(al);
    f.y2.push_back(b2);
    f.sn.push_back(sn);
    f.V.push_back(V);
  }
  return f;
}

/// A stretch of samples over which the motor slides one way.
struct Slide {
  double ta, tb;  // the modulating function's support
  int dir;
};

/// The motor equation integrated against a modulating function w over one slide: w is
/// (1 - x^2)^4 on [ta, tb] (x from -1 to 1), scaled to unit integral; it and its first three
/// derivatives vanish at both ends, so integration by parts leaves no boundary terms and
/// int w theta'' = int w'' theta, int w theta' = -int w' theta. The Coulomb torque is fc s
/// exactly, and a support as long as the slide averages far more quantization than the 4 ms
/// filter does. s22, s12, s11 and s00 give the row's quantization noise.
struct SlideRow {
  double th2, th1, al, V;
  double s22, s12, s11, s00;
};

SlideRow slide_row(const Recording& r, const Slide& sl) {
  const double c = 0.5 * (sl.ta + sl.tb), H = 0.5 * (sl.tb - sl.ta), norm = 1 / (H * 256.0 / 315.0);
  auto W = [&](double t) {  // antiderivative of w from ta
    const double x = std::clamp((t - c) / H, -1.0, 1.0), x2 = x * x;
    const double P = x * (1 + x2 * (-4.0 / 3 + x2 * (6.0 / 5 + x2 * (-4.0 / 7 + x2 / 9))));
    return (P + 128.0 / 315.0) * H * norm;
  };
  SlideRow o{};
  const auto first = static_cast<std::size_t>(std::upper_bound(r.t.begin(), r.t.end(), sl.ta) - r.t.begin());
  std::size_t j = first > 0 ? first - 1 : 0;
  for (; j < r.size() && r.t[j] < sl.tb; ++j) {
    const double t0 = std::max(r.t[j], sl.ta), t1 = j + 1 < r.size() ? std::min(r.t[j + 1], sl.tb) : sl.tb;
    if (t1 > t0) o.V += r.voltage[j] * (W(t1) - W(t0));
    if (r.t[j] <= sl.ta) continue;
    const double x = (r.t[j] - c) / H, u = 1 - x * x;
    const double w0 = u * u * u * u * norm, w1 = -8 * x * u * u * u * norm / H,
                 w2 = u * u * (56 * x * x - 8) * norm / (H * H);
    const double dt = 0.5 * ((j + 1 < r.size() ? r.t[j + 1] : r.t[j]) - (j > 0 ? r.t[j - 1] : r.t[j]));
    o.th2 += dt * w2 * r.theta[j];
    o.th1 -= dt * w1 * r.theta[j];
    o.al += dt * w0 * r.alpha[j];
    o.s22 += dt * dt * w2 * w2, o.s12 += dt * dt * w2 * w1, o.s11 += dt * dt * w1 * w1,
        o.s00 += dt * dt * w0 * w0;
  }
  return o;
}

/// Least squares A x = rhs with columns scaled to unit norm; the covariance from the residual
/// with the filtered rows' correlation (`corr` samples per independent one) accounted for.
struct Solution {
  Eigen::VectorXd x, se, res;
  double condition{};
};

Solution solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& rhs, double corr) {
  Solution s;
  const Eigen::VectorXd scale = A.colwise().norm().transpose().cwiseMax(1e-300).cwiseInverse();
  const Eigen::MatrixXd As = A * scale.asDiagonal();
  const Eigen::MatrixXd normal = As.transpose() * As;
  s.x = scale.asDiagonal() * normal.ldlt().solve(As.transpose() * rhs);
  s.res = A * s.x - rhs;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(As);
  const auto& sv = svd.singularValues();
  s.condition = sv(0) / sv(sv.size() - 1);
  const double dof = std::max(1.0, double(A.rows() - A.cols()));
  const Eigen::MatrixXd cov =
      scale.asDiagonal() * normal.inverse() * scale.asDiagonal() * (s.res.squaredNorm() / dof * corr);
  s.se = cov.diagonal().cwiseSqrt();
  return s;
}

/// Instrumental variables: Z^T A x = Z^T rhs, Z the same regressors computed from a noise-free
/// simulation. Quantization noise in A (mostly in g''*theta) would bias plain least squares
/// toward zero (errors in variables); it is uncorrelated with Z, so this is consistent.
Solution solve_iv(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Z, const Eigen::VectorXd& rhs,
                  double corr) {
  Solution s;
  const Eigen::VectorXd scale = A.colwise().norm().transpose().cwiseMax(1e-300).cwiseInverse();
  const Eigen::VectorXd zscale = Z.colwise().norm().transpose().cwiseMax(1e-300).cwiseInverse();
  const Eigen::MatrixXd As = A * scale.asDiagonal(), Zs = Z * zscale.asDiagonal();
  const Eigen::MatrixXd M = Zs.transpose() * As;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
  s.x = scale.asDiagonal() * lu.solve(Zs.transpose() * rhs);
  s.res = A * s.x - rhs;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(As);
  const auto& sv = svd.singularValues();
  s.condition = sv(0) / sv(sv.size() - 1);
  const double dof = std::max(1.0, double(A.rows() - A.cols()));
  const Eigen::MatrixXd Minv = lu.inverse();
  const Eigen::MatrixXd cov = scale.asDiagonal() * Minv * (Zs.transpose() * Zs) * Minv.transpose() *
                              scale.asDiagonal() * (s.res.squaredNorm() / dof * corr);
  s.se = cov.diagonal().cwiseSqrt();
  return s;
}

}  // namespace

bool estimate(const Recording& r, const Parameters<double>& nominal, Estimate& out, std::string& error) {
  const Parameters<double>& p = nominal;
  const auto start = std::chrono::steady_clock::now();
  out = {};
  out.params = p;
  const std::size_t n = r.size();
  FitSummary& fit = out.fit;
  fit.samples = n;
  if (n < kMinSamples) {
    error = std::to_string(n) + " samples; identification needs at least " + std::to_string(kMinSamples);
    return false;
  }
  if (!(p.g * p.h != 0)) {
    error = "m cannot be estimated: with g h = 0 in the nominal parameters gravity exerts no torque";
    return false;
  }
  std::vector<double> gaps(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) gaps[k] = r.t[k + 1] - r.t[k];
  std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2), gaps.end());
  const double dt = gaps[gaps.size() / 2];
  // The motor equation needs the fast motor transients (Jh); the link equation only the link
  // mode, so its filter is wider and averages more of the quantization away.
  const double sigma = std::max(kSigma, 4 * dt), sigma_link = std::max(kSigmaLink, 4 * dt);
  const double H = kHalfWidth * sigma;
  fit.filter_sigma = sigma;
  fit.filter_sigma_link = sigma_link;
  {
    const auto [amin, amax] = std::minmax_element(r.alpha.begin(), r.alpha.end());
    if (!(*amax - *amin > kMinAlphaRange)) {
      error = "the link never moved relative to the motor (alpha spans " + fmt(*amax - *amin) +
              " rad): Ks, JL and m cannot be estimated, since the spring, the link inertia and gravity "
              "act only through alpha";
      return false;
    }
  }
  const Filtered f = filter(r, sigma);
  const Filtered fl = filter(r, sigma_link);
  const std::size_t m = f.idx.size();
  fit.edge = n - fl.idx.size();
  if (fl.idx.size() < kMinSamples) {
    error = "the recording is too short for the " + fmt(2 * kHalfWidth * sigma_link) +
            " s filter window: " + std::to_string(fl.idx.size()) + " usable samples, at least " +
            std::to_string(kMinSamples) + " needed";
    return false;
  }

  // Sliding: |theta'| above kSlideRate with one sign over the whole window of the row.
  std::vector<int> dir(m);
  for (std::size_t k = 0; k < m; ++k) dir[k] = f.th1[k] > kSlideRate ? 1 : f.th1[k] < -kSlideRate ? -1 : 0;
  const double G = p.eta_g * p.eta_m * p.Kg * p.Km / p.Rm, kemf = p.Kg * p.Km;
  // The rows of the motor equation for a per-row sliding sign `sg`: filtered rows whose whole
  // window slides one way, and slides (maximal runs of one sign, less a margin).
  struct Selection {
    std::vector<std::size_t> rows;
    std::vector<int> rows_dir;
    std::vector<Slide> slides;
  };
  auto select = [&](const std::vector<int>& sg, double margin) {
    Selection sel;
    std::vector<std::size_t> pos(m + 1, 0), neg(m + 1, 0);
    for (std::size_t k = 0; k < m; ++k) pos[k + 1] = pos[k] + (sg[k] > 0), neg[k + 1] = neg[k] + (sg[k] < 0);
    std::size_t a = 0, b = 0;
    const double first = r.t[f.idx[0]], last = r.t[f.idx[m - 1]];
    for (std::size_t k = 0; k < m; ++k) {
      const double tk = r.t[f.idx[k]];
      while (r.t[f.idx[a]] < tk - H) ++a;
      while (b + 1 < m && r.t[f.idx[b + 1]] <= tk + H) ++b;
      if (tk - H < first || tk + H > last) continue;  // the rate is unknown near the edges
      const std::size_t len = b - a + 1;
      if (pos[b + 1] - pos[a] == len)
        sel.rows.push_back(k), sel.rows_dir.push_back(1);
      else if (neg[b + 1] - neg[a] == len)
        sel.rows.push_back(k), sel.rows_dir.push_back(-1);
    }
    for (std::size_t k = 0; k < m;) {
      if (sg[k] == 0) {
        ++k;
        continue;
      }
      std::size_t e = k;
      while (e + 1 < m && sg[e + 1] == sg[k]) ++e;
      const double ta = r.t[f.idx[k]] + margin, tb = r.t[f.idx[e]] - margin;
      if (k > 0 && e + 1 < m && tb - ta >= kSlideMin) sel.slides.push_back({ta, tb, sg[k]});
      k = e + 1;
    }
    return sel;
  };
  Selection sel = select(dir, kSlideMarginData * sigma);
  const std::vector<std::size_t>& motor = sel.rows;
  fit.motor_rows = motor.size();
  fit.motor_stuck = n - fit.edge - motor.size();
  fit.motor_positive = static_cast<std::size_t>(std::count(sel.rows_dir.begin(), sel.rows_dir.end(), 1));
  fit.motor_negative = fit.motor_rows - fit.motor_positive;
  fit.link_rows = fl.idx.size();
  if (motor.size() < kMinSamples / 4) {
    error = "the motor never slid (theta' above " + fmt(kSlideRate) + " rad/s for a whole " + fmt(2 * H) +
            " s window at only " + std::to_string(motor.size()) +
            " samples): Jh, b, fc and Ks cannot be estimated, since the motor equation is known (Coulomb "
            "friction +-fc) only while the motor slides";
    return false;
  }
  if (fit.motor_positive == 0 || fit.motor_negative == 0) {
    error = std::string("the motor slid only ") + (fit.motor_positive ? "forward" : "backward") +
            ": fc cannot be estimated, since sliding one way the Coulomb torque is a constant that b and an "
            "offset in the voltage absorb; the experiment must slide both ways";
    return false;
  }

  // Motor equation: Jh, b, fc, Ks. Row weights: the inverse of each row's quantization noise
  // (the same count size on theta and alpha), from the nominal Jh, b + G Kg Km and Ks.
  const double Bn = p.b + G * kemf;
  double gauss_noise = 0;
  {
    const double s2 = sigma * sigma, c0 = 1 / (sigma * std::sqrt(2 * kPi));
    double a = 0, z = 0;
    const auto K = static_cast<int>(std::floor(H / dt));
    for (int jj = -K; jj <= K; ++jj) {
      const double u = jj * dt, g0 = c0 * std::exp(-0.5 * u * u / s2);
      const double k1 = dt * -u / s2 * g0, k2 = dt * (u * u / (s2 * s2) - 1 / s2) * g0;
      a += (p.Jh * k2 + Bn * k1) * (p.Jh * k2 + Bn * k1);
      z += dt * g0 * dt * g0;
    }
    gauss_noise = std::sqrt(a + p.Ks * p.Ks * z);
  }
  auto slide_noise = [&](const SlideRow& o) {
    return std::sqrt(p.Jh * p.Jh * o.s22 - 2 * p.Jh * Bn * o.s12 + Bn * Bn * o.s11 + p.Ks * p.Ks * o.s00);
  };
  // Regressor (from `src`, filtered as `fs`) and right-hand side (from the recording).
  auto regressor = [&](const Selection& se, const Recording& src, const Filtered& fs) {
    const auto nm = static_cast<Eigen::Index>(se.rows.size());
    const auto ns = static_cast<Eigen::Index>(se.slides.size());
    Eigen::MatrixXd M(nm + ns, 4);
    const double wg = 1 / gauss_noise;
    for (Eigen::Index q = 0; q < nm; ++q) {
      const std::size_t k = se.rows[static_cast<std::size_t>(q)];
      M.row(q) << wg * fs.th2[k], wg * fs.th1[k], wg * se.rows_dir[static_cast<std::size_t>(q)],
          -wg * fs.al[k];
    }
    for (Eigen::Index q = 0; q < ns; ++q) {
      const Slide& sl = se.slides[static_cast<std::size_t>(q)];
      const SlideRow o = slide_row(src, sl);
      const double ws = 1 / slide_noise(slide_row(r, sl));
      M.row(nm + q) << ws * o.th2, ws * o.th1, ws * sl.dir, -ws * o.al;
    }
    return M;
  };
  auto right = [&](const Selection& se) {
    const auto nm = static_cast<Eigen::Index>(se.rows.size());
    const auto ns = static_cast<Eigen::Index>(se.slides.size());
    Eigen::VectorXd v(nm + ns);
    const double wg = 1 / gauss_noise;
    for (Eigen::Index q = 0; q < nm; ++q) {
      const std::size_t k = se.rows[static_cast<std::size_t>(q)];
      v(q) = wg * (G * f.V[k] - G * kemf * f.th1[k]);
    }
    for (Eigen::Index q = 0; q < ns; ++q) {
      const SlideRow o = slide_row(r, se.slides[static_cast<std::size_t>(q)]);
      v(nm + q) = (G * o.V - G * kemf * o.th1) / slide_noise(o);
    }
    return v;
  };
  Eigen::MatrixXd A = regressor(sel, r, f);
  Eigen::VectorXd rhs = right(sel);
  const double corr_motor = 1;
  const double corr_link = 1;
  Solution sm = solve(A, rhs, corr_motor);
  // Link equation divided by Ks: g*alpha = -(JL/Ks) g''*y + (m g h/Ks) g*sin(y).
  const auto nl = static_cast<Eigen::Index>(fl.idx.size());
  auto link_regressor = [&](const Filtered& src) {
    Eigen::MatrixXd L(nl, 2);
    for (Eigen::Index k = 0; k < nl; ++k) {
      L(k, 0) = -src.y2[static_cast<std::size_t>(k)];
      L(k, 1) = src.sn[static_cast<std::size_t>(k)];
    }
    return L;
  };
  const Eigen::MatrixXd L = link_regressor(fl);
  Eigen::VectorXd lr(nl);
  for (Eigen::Index k = 0; k < nl; ++k) lr(k) = fl.al[static_cast<std::size_t>(k)];
  Solution sl = solve(L, lr, corr_link);

  // Instrumental-variable passes: instruments from the plant simulated with the current
  // estimate and the recorded voltage (noise-free, and correlated with the true regressors
  // even when the estimate is off). The simulation also knows when its motor sticks, which
  // the filtered data blur over several milliseconds: a row or slide with a simulated stick
  // in it is dropped, since static friction there is not +-fc.
  auto current = [&](const Solution& a, const Solution& l) {
    Parameters<double> q = p;
    q.Jh = a.x(0), q.b = a.x(1), q.fc = a.x(2), q.Ks = a.x(3);
    q.JL = l.x(0) * a.x(3);
    q.m = l.x(1) * a.x(3) / (p.g * p.h);
    return q;
  };
  for (int pass = 0; pass < kIvPasses; ++pass) {
    const Parameters<double> q = current(sm, sl);
    if (!validate(q).ok()) break;
    const sim::Simulation s = resimulate(r, q);
    if (!s.ok() || s.samples.size() != n) break;
    Recording clean = r;
    for (std::size_t k = 0; k < n; ++k)
      clean.theta[k] = s.samples[k].x.theta, clean.alpha[k] = s.samples[k].x.alpha;
    {
      std::vector<int> sg(m);
      for (std::size_t k = 0; k < m; ++k) {
        const sim::SimSample& x = s.samples[f.idx[k]];
        const int sd = x.mode == sim::FrictionMode::Stuck ? 0
                       : x.x.theta_dot > 0                ? 1
                       : x.x.theta_dot < 0                ? -1
                                                          : 0;
        sg[k] = sd == dir[k] ? sd : 0;
      }
      const Selection next = select(sg, kSlideMarginSim * sigma);
      const auto forward = std::count(next.rows_dir.begin(), next.rows_dir.end(), 1);
      // Kept only if it still has rows both ways (it always does unless the estimate is far off).
      if (next.rows.size() >= kMinSamples / 4 && forward > 0 &&
          static_cast<std::size_t>(forward) < next.rows.size()) {
        sel = next;
        A = regressor(sel, r, f);
        rhs = right(sel);
      }
    }
    sm = solve_iv(A, regressor(sel, clean, filter(clean, sigma)), rhs, corr_motor);
    sl = solve_iv(L, link_regressor(filter(clean, sigma_link)), lr, corr_link);
    fit.iv_passes = pass + 1;
  }
  const auto nm = static_cast<Eigen::Index>(sel.rows.size());
  double motor_scale = 0;
  for (const std::size_t k : sel.rows) motor_scale += (G * f.V[k]) * (G * f.V[k]);
  fit.motor_rows = sel.rows.size();
  fit.motor_stuck = n - fit.edge - sel.rows.size();
  fit.motor_positive = static_cast<std::size_t>(std::count(sel.rows_dir.begin(), sel.rows_dir.end(), 1));
  fit.motor_negative = fit.motor_rows - fit.motor_positive;
  fit.motor_slides = sel.slides.size();

  const double Jh = sm.x(0), b = sm.x(1), fc = sm.x(2), Ks = sm.x(3);
  const double JL = sl.x(0) * Ks, mgh = sl.x(1) * Ks, gh = p.g * p.h, mass = mgh / gh;
  auto product_se = [](double a, double sa, double c, double sc) { return std::hypot(a * sc, c * sa); };
  fit.motor_rms = std::sqrt(sm.res.head(nm).squaredNorm() / double(nm)) * gauss_noise;
  fit.link_rms = std::fabs(Ks) * std::sqrt(sl.res.squaredNorm() / double(nl));
  fit.motor_scale = std::sqrt(motor_scale / double(nm));
  fit.link_scale = std::fabs(Ks) * lr.norm() / std::sqrt(double(nl));
  fit.condition = sm.condition;
  fit.condition_link = sl.condition;
  // kEstimated order: Ks, JL, m, Jh, b, fc.
  out.value = {Ks, JL, mass, Jh, b, fc};
  out.std_error = {sm.se(3),
                   product_se(sl.x(0), sl.se(0), Ks, sm.se(3)),
                   product_se(sl.x(1), sl.se(1), Ks, sm.se(3)) / std::fabs(gh),
                   sm.se(0),
                   sm.se(1),
                   sm.se(2)};
  static const char* why[6] = {
      "the spring torque Ks alpha is not separated from the motor's inertia and friction",
      "the link's acceleration is too small against the spring torque",
      // NOLINTNEXTLINE(bugprone-suspicious-missing-comma): one message over two lines
      "gravity's torque m g h sin(y) is not separated from the spring's (the link must swing over a "
      "range of angles)",
      "the motor's acceleration is too small (the voltage must jump while the motor slides)",
      "the motor's speed does not vary enough while it slides",
      "the motor does not slide long enough both ways"};
  for (std::size_t k = 0; k < kEstimated.size(); ++k) {
    const double v = out.value[k], e = out.std_error[k];
    const bool physical = kEstimated[k] == Field::b ? v >= 0 : v > 0;
    if (!std::isfinite(v) || !physical || !(e <= kMaxRelativeError * std::fabs(v))) {
      error = std::string(field_name(kEstimated[k])) + " cannot be estimated from this recording (estimate " +
              fmt(v) + " +- " + fmt(e) + "): " + why[k];
      return false;
    }
  }
  for (std::size_t k = 0; k < kEstimated.size(); ++k) field_ref(out.params, kEstimated[k]) = out.value[k];
  fit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

sim::Simulation resimulate(const Recording& r, const Parameters<double>& p) {
  sim::Options opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  opt.output_times = r.t;
  // Rates at the start: a line through the first 20 ms (zero for a recording that starts at rest).
  const std::size_t n = std::min<std::size_t>(r.size(), 21);
  double st = 0, sth = 0, sal = 0, stt = 0;
  for (std::size_t k = 0; k < n; ++k) st += r.t[k];
  st /= double(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double d = r.t[k] - st;
    stt += d * d;
    sth += d * (r.theta[k] - r.theta[0]);
    sal += d * (r.alpha[k] - r.alpha[0]);
  }
  sim::PlantState x0{r.theta[0], stt > 0 ? sth / stt : 0.0, r.alpha[0], stt > 0 ? sal / stt : 0.0};
  return sim::simulate(p, recorded_voltage(r), x0, r.t.front(), r.t.back(), opt);
}

}  // namespace flatarm::identify
