# tests of mato::control
