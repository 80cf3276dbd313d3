#pragma once
// Every mato::model algorithm (declarations; explicit instantiations for double live in the
// library). For another scalar such as ceres::Jet, also include mato/model/autodiff.hpp.
#include "mato/model/center_of_mass.hpp"
#include "mato/model/centroidal.hpp"
#include "mato/model/cholesky.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/contact_dynamics.hpp"
#include "mato/model/crba.hpp"
#include "mato/model/forward_dynamics.hpp"
#include "mato/model/jacobian.hpp"
#include "mato/model/kinematics.hpp"
#include "mato/model/rnea.hpp"
