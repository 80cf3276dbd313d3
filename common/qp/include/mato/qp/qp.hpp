#pragma once
// mato::qp: dense convex quadratic programming for the MPC (umbrella header).
#include "mato/qp/problem.hpp"
#include "mato/qp/result.hpp"
#include "mato/qp/settings.hpp"
#include "mato/qp/solve.hpp"
#include "mato/qp/workspace.hpp"
