# tests of mato::estimation
