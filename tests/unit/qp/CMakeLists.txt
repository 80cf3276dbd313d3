# tests of mato::qp
