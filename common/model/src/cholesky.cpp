#include "mato/model/impl/cholesky.hxx"

namespace mato::model {

template void cholesky_decompose<double>(const Model&, Data&);
template void cholesky_solve<double>(const Model&, const Data&, VecRef<double>);
template void cholesky_solve_lt<double>(const Model&, const Data&, VecRef<double>);
template void cholesky_solve_l<double>(const Model&, const Data&, VecRef<double>);

}  // namespace mato::model
