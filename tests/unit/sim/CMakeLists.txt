# tests of mato::sim
