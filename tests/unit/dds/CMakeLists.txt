# tests of mato::dds
