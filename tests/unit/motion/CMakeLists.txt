# tests of mato::motion
