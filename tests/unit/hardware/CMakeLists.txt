# tests of mato::hardware
