#pragma once
/// @file flatarm.hpp
/// Everything of the header-only core, top-down: parameters -> polynomial -> inverse -> generator.

#include "flatarm/field.hpp"
#include "flatarm/status.hpp"
#include "flatarm/parameters.hpp"
#include "flatarm/jet.hpp"
#include "flatarm/trajectory.hpp"
#include "flatarm/polynomial.hpp"
#include "flatarm/model.hpp"
#include "flatarm/inverse.hpp"
#include "flatarm/feedforward.hpp"
#include "flatarm/generator.hpp"
// Beyond the paper: limit-aware minimum-time planning, replanning, via-point sequences, the
// Coulomb sign changes of any feed-forward, and batch evaluation into caller-owned Eigen arrays.
#include "flatarm/limits.hpp"
#include "flatarm/min_time.hpp"
#include "flatarm/replan.hpp"
#include "flatarm/sequence.hpp"
#include "flatarm/sign_changes.hpp"
#include "flatarm/batch.hpp"
#include "flatarm/hold.hpp"
#include "flatarm/tracker.hpp"
