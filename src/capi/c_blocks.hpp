// The C interface's types and opaque blocks, shared by flatarm_c.cpp (which constructs a
// Generator in a flatarm_generator_* block) and tracker_c.cpp (which reads that block and keeps
// a Tracker in its own). Private to src/capi: not installed.
#ifndef FLATARM_SRC_CAPI_C_BLOCKS_HPP
#define FLATARM_SRC_CAPI_C_BLOCKS_HPP

#include <new>
#include <type_traits>

#include "flatarm/c/flatarm.h"
#include "flatarm/c/tracker.h"
#include "flatarm/generator.hpp"

namespace flatarm::capi {

// The C structs of one precision (flatarm/c/flatarm.h, flatarm/c/tracker.h).
template <class S>
struct CTypes {
  static_assert(std::is_same_v<S, float> || std::is_same_v<S, double>, "the C interface is float or double");
  template <class F, class D>
  using pick = std::conditional_t<std::is_same_v<S, float>, F, D>;
  using Gen = pick<flatarm_generator_f, flatarm_generator_d>;
  using Params = pick<flatarm_params_f, flatarm_params_d>;
  using Values = pick<flatarm_values_f, flatarm_values_d>;
  using Trk = pick<flatarm_tracker_f, flatarm_tracker_d>;
  using Design = pick<flatarm_tracker_design_f, flatarm_tracker_design_d>;
  using Out = pick<flatarm_tracker_output_f, flatarm_tracker_output_d>;
};

// Whether a T constructed in place fits the block type C. Trivially destructible: the C side
// never has to destroy what a block holds.
template <class T, class C>
constexpr bool fits_block() {
  return sizeof(T) <= sizeof(C) && alignof(T) <= alignof(C) && std::is_trivially_destructible_v<T>;
}

// The generator is trivially copyable too, so the C side may copy a planned block.
template <class S>
constexpr bool generator_fits() {
  using G = Generator<S>;
  return fits_block<G, typename CTypes<S>::Gen>() && std::is_trivially_copyable_v<G>;
}
static_assert(generator_fits<float>(),
              "flatarm_generator_f is too small or under-aligned: raise FLATARM_GENERATOR_WORDS");
static_assert(generator_fits<double>(),
              "flatarm_generator_d is too small or under-aligned: raise FLATARM_GENERATOR_WORDS");

// The T that placement new constructed in the block's storage.
template <class T, class C>
T& in_block(C* c) noexcept {
  return *std::launder(reinterpret_cast<T*>(c->storage_));
}
template <class T, class C>
const T& in_block(const C* c) noexcept {
  return *std::launder(reinterpret_cast<const T*>(c->storage_));
}

template <class S>
Generator<S>& generator(typename CTypes<S>::Gen* g) noexcept {
  return in_block<Generator<S>>(g);
}
template <class S>
const Generator<S>& generator(const typename CTypes<S>::Gen* g) noexcept {
  return in_block<Generator<S>>(g);
}

}  // namespace flatarm::capi

#endif  // FLATARM_SRC_CAPI_C_BLOCKS_HPP
