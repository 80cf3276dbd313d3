#pragma once
// Everything of mato::centroidal: the centroidal trajectory optimisation (Formulation 1).
#include "mato/centroidal/ellipsoid.hpp"
#include "mato/centroidal/initial_guess.hpp"
#include "mato/centroidal/nlp.hpp"
#include "mato/centroidal/options.hpp"
#include "mato/centroidal/ordering.hpp"
#include "mato/centroidal/problem.hpp"
#include "mato/centroidal/reference.hpp"
#include "mato/centroidal/rotation.hpp"
#include "mato/centroidal/solution.hpp"
#include "mato/centroidal/solve.hpp"
#include "mato/centroidal/to_trajectory.hpp"
