#pragma once
/// @file jet.hpp
/// A value-plus-derivatives stack: jet[r] is the r-th time derivative.

#include <array>

namespace flatarm {

/// The flatness inverse needs the flat output and its derivatives up to order 4 (eq 9-10).
inline constexpr int kJetOrder = 4;

/// y, y', y'', y''', y'''' of the flat output y = theta + alpha (SI units, rad/s^r).
template <class Scalar>
using Jet = std::array<Scalar, kJetOrder + 1>;

/// Boundary conditions of order N: y, y', ..., y^(N) at one end of a move.
template <class Scalar, int N>
using BoundaryJet = std::array<Scalar, N + 1>;

}  // namespace flatarm
