# tests of mato::wholebody
