#pragma once
/// @file sim.hpp
/// The reference simulator flatarm::sim (compiled library, links SUNDIALS CVODE).

#include "flatarm/sim/energy.hpp"
#include "flatarm/sim/input.hpp"
#include "flatarm/sim/options.hpp"
#include "flatarm/sim/sampled.hpp"
#include "flatarm/sim/simulate.hpp"
#include "flatarm/sim/state.hpp"
