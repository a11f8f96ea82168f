#pragma once
/// @file flatarm.hpp
/// Everything of the header-only core, top-down: parameters -> polynomial -> inverse -> generator.

#include "flatarm/status.hpp"
#include "flatarm/parameters.hpp"
#include "flatarm/jet.hpp"
#include "flatarm/polynomial.hpp"
#include "flatarm/model.hpp"
#include "flatarm/inverse.hpp"
#include "flatarm/generator.hpp"
