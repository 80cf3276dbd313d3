# tests of mato::centroidal
