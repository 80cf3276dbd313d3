#pragma once
// Everything of mato::wholebody (docs/wholebody.md).
#include "mato/wholebody/centroidal_derivatives.hpp"
#include "mato/wholebody/centroidal_reference.hpp"
#include "mato/wholebody/knot_cost.hpp"
#include "mato/wholebody/multibody_state.hpp"
#include "mato/wholebody/solution.hpp"
#include "mato/wholebody/warm_start.hpp"
#include "mato/wholebody/wholebody_actions.hpp"
#include "mato/wholebody/wholebody_problem.hpp"
#include "mato/wholebody/wholebody_solver.hpp"
