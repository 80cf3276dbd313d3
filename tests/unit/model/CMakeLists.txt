# tests of mato::model
