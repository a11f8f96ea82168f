#pragma once
/// @file chain/taylor.hpp
/// Truncated Taylor arithmetic in time: a quantity x(t) near t0 is carried as its Taylor
/// coefficients x_k = x^(k)(t0)/k!, k = 0..D. Products are truncated Cauchy products, so one
/// pass of an algorithm written with these operations gives its result and the result's first
/// D time derivatives (Griewank and Walther, "Evaluating Derivatives", ch. 13). Coefficients,
/// not derivatives, are stored: the product then needs no binomial factors.
///
/// Only what the Newton-Euler recursion uses: scalars, 3-vectors, products, cross products,
/// constant matrices, sin/cos and the rotation about z. D = 0 is plain arithmetic.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross
#include <array>
#include <cmath>

namespace flatarm::chain::taylor {

template <class Scalar>
using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
template <class Scalar>
using Mat3 = Eigen::Matrix<Scalar, 3, 3>;

/// A scalar series: c[k] = x^(k)/k!.
template <class Scalar, int D>
using Series = std::array<Scalar, D + 1>;

/// A vector series: c[k] = x^(k)/k!.
template <class Scalar, int D>
using VecSeries = std::array<Vec3<Scalar>, D + 1>;

/// sum_{i+j=k} a_i b_j for each k <= D: the truncated product (scalar * scalar, scalar *
/// vector or vector x vector through `op`).
template <int D, class A, class B, class Out, class Op>
inline void cauchy(const A& a, const B& b, Out& out, Op op) noexcept {
  for (int k = 0; k <= D; ++k) {
    out[k] = op(a[0], b[k]);
    for (int i = 1; i <= k; ++i) out[k] += op(a[i], b[k - i]);
  }
}

template <class Scalar, int D>
inline Series<Scalar, D> mul(const Series<Scalar, D>& a, const Series<Scalar, D>& b) noexcept {
  Series<Scalar, D> out;
  cauchy<D>(a, b, out, [](Scalar x, Scalar y) { return x * y; });
  return out;
}

template <class Scalar, int D>
inline VecSeries<Scalar, D> cross(const VecSeries<Scalar, D>& a, const VecSeries<Scalar, D>& b) noexcept {
  VecSeries<Scalar, D> out;
  cauchy<D>(a, b, out,
            [](const Vec3<Scalar>& x, const Vec3<Scalar>& y) -> Vec3<Scalar> { return x.cross(y); });
  return out;
}

/// a x b with b constant.
template <class Scalar, int D>
inline VecSeries<Scalar, D> cross(const VecSeries<Scalar, D>& a, const Vec3<Scalar>& b) noexcept {
  VecSeries<Scalar, D> out;
  for (int k = 0; k <= D; ++k) out[k] = a[k].cross(b);
  return out;
}

/// a x b with a constant.
template <class Scalar, int D>
inline VecSeries<Scalar, D> cross(const Vec3<Scalar>& a, const VecSeries<Scalar, D>& b) noexcept {
  VecSeries<Scalar, D> out;
  for (int k = 0; k <= D; ++k) out[k] = a.cross(b[k]);
  return out;
}

/// M v with M constant.
template <class Scalar, int D>
inline VecSeries<Scalar, D> apply(const Mat3<Scalar>& M, const VecSeries<Scalar, D>& v) noexcept {
  VecSeries<Scalar, D> out;
  for (int k = 0; k <= D; ++k) out[k] = M * v[k];
  return out;
}

/// M^T v with M constant.
template <class Scalar, int D>
inline VecSeries<Scalar, D> apply_transpose(const Mat3<Scalar>& M, const VecSeries<Scalar, D>& v) noexcept {
  VecSeries<Scalar, D> out;
  for (int k = 0; k <= D; ++k) out[k] = M.transpose() * v[k];
  return out;
}

template <class Scalar, int D>
inline void add_to(VecSeries<Scalar, D>& a, const VecSeries<Scalar, D>& b) noexcept {
  for (int k = 0; k <= D; ++k) a[k] += b[k];
}

/// sin and cos of the series q: from s' = c q', c' = -s q' coefficient by coefficient,
/// k s_k = sum_{j=1..k} j q_j c_{k-j} (and the same for c with -s).
template <class Scalar, int D>
inline void sincos(const Series<Scalar, D>& q, Series<Scalar, D>& s, Series<Scalar, D>& c) noexcept {
  using std::cos;
  using std::sin;
  s[0] = sin(q[0]);
  c[0] = cos(q[0]);
  for (int k = 1; k <= D; ++k) {
    Scalar sk = Scalar(0), ck = Scalar(0);
    for (int j = 1; j <= k; ++j) {
      sk += Scalar(j) * q[j] * c[k - j];
      ck -= Scalar(j) * q[j] * s[k - j];
    }
    s[k] = sk / Scalar(k);
    c[k] = ck / Scalar(k);
  }
}

/// Rz(q) v, the rotation by q about z (s, c: sin q and cos q as series).
template <class Scalar, int D>
inline VecSeries<Scalar, D> rotate_z(const Series<Scalar, D>& s, const Series<Scalar, D>& c,
                                     const VecSeries<Scalar, D>& v) noexcept {
  VecSeries<Scalar, D> out;
  for (int k = 0; k <= D; ++k) {
    Scalar x = c[0] * v[k].x() - s[0] * v[k].y();
    Scalar y = s[0] * v[k].x() + c[0] * v[k].y();
    for (int i = 1; i <= k; ++i) {
      x += c[i] * v[k - i].x() - s[i] * v[k - i].y();
      y += s[i] * v[k - i].x() + c[i] * v[k - i].y();
    }
    out[k] = Vec3<Scalar>(x, y, v[k].z());
  }
  return out;
}

/// Rz(q)^T v.
template <class Scalar, int D>
inline VecSeries<Scalar, D> rotate_z_transpose(const Series<Scalar, D>& s, const Series<Scalar, D>& c,
                                               const VecSeries<Scalar, D>& v) noexcept {
  VecSeries<Scalar, D> out;
  for (int k = 0; k <= D; ++k) {
    Scalar x = c[0] * v[k].x() + s[0] * v[k].y();
    Scalar y = c[0] * v[k].y() - s[0] * v[k].x();
    for (int i = 1; i <= k; ++i) {
      x += c[i] * v[k - i].x() + s[i] * v[k - i].y();
      y += c[i] * v[k - i].y() - s[i] * v[k - i].x();
    }
    out[k] = Vec3<Scalar>(x, y, v[k].z());
  }
  return out;
}

}  // namespace flatarm::chain::taylor
