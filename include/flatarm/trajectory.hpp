#pragma once
/// @file trajectory.hpp
/// The flat-output trajectory concept: what a generator evaluates every control cycle.
///
/// A type T models Trajectory when it provides
///   using Scalar = ...;                               // float or double
///   using Flat = ...;                                 // the flat output's jet: Jet<Scalar> for
///                                                     // one joint, JointJets<Scalar, N> for N
///   Phase evaluate(Scalar t, Flat& out) const noexcept;  // y, y', ..., y'''' at t
///   Scalar t_start() const noexcept;                  // the move starts here (jet held before)
///   Scalar t_end() const noexcept;                    // and ends here (jet held after)
///   int breakpoints(Scalar* out, int capacity) const noexcept;
///       // the interior times in (t_start, t_end) where a derivative beyond y'''' may jump
///       // (segment joins), ascending; writes at most `capacity`, returns how many there are
/// The boundary polynomial, the via-point sequence and a replanned trajectory model it; the
/// Coulomb sign changes come from the arm model (feedforward.hpp), not from the trajectory.
/// C++17 has no concepts: is_trajectory_v checks the signatures at compile time.

#include <array>
#include <type_traits>
#include <utility>

#include "flatarm/jet.hpp"
#include "flatarm/status.hpp"

namespace flatarm {

/// The flat output of an N-joint arm: one jet per joint, in chain order.
template <class Scalar, int N>
using JointJets = std::array<Jet<Scalar>, N>;

namespace detail {
template <class T, class = void>
struct is_trajectory : std::false_type {};
template <class T>
struct is_trajectory<
    T, std::void_t<typename T::Scalar, typename T::Flat,
                   decltype(std::declval<const T&>().evaluate(std::declval<typename T::Scalar>(),
                                                              std::declval<typename T::Flat&>())),
                   decltype(std::declval<const T&>().t_start()), decltype(std::declval<const T&>().t_end()),
                   decltype(std::declval<const T&>().breakpoints(std::declval<typename T::Scalar*>(), 0))>>
    : std::bool_constant<std::is_same_v<
          decltype(std::declval<const T&>().evaluate(std::declval<typename T::Scalar>(),
                                                     std::declval<typename T::Flat&>())),
          Phase>&& noexcept(std::declval<const T&>().evaluate(std::declval<typename T::Scalar>(),
                                                              std::declval<typename T::Flat&>()))> {};
}  // namespace detail

template <class T>
inline constexpr bool is_trajectory_v = detail::is_trajectory<T>::value;

}  // namespace flatarm
