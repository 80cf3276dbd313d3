#pragma once
// The template definitions of every algorithm, for scalars other than double (the library
// instantiates double). Include this in the translation units that run the algorithms on
// ceres::Jet (after ceres/jet.h), and build the model with model.cast<Jet>():
//
//   using J = ceres::Jet<double, 6>;
//   const mato::model::ModelTpl<J> model_j = model.cast<J>();
//   mato::model::DataTpl<J> data_j(model_j);
//   mato::model::rnea(model_j, data_j, q_j, v_j, a_j);
#include "mato/model/algorithms.hpp"
#include "mato/model/impl/center_of_mass.hxx"
#include "mato/model/impl/centroidal.hxx"
#include "mato/model/impl/cholesky.hxx"
#include "mato/model/impl/configuration.hxx"
#include "mato/model/impl/contact_dynamics.hxx"
#include "mato/model/impl/crba.hxx"
#include "mato/model/impl/forward_dynamics.hxx"
#include "mato/model/impl/jacobian.hxx"
#include "mato/model/impl/kinematics.hxx"
#include "mato/model/impl/rnea.hxx"
