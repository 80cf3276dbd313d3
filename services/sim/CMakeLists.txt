# mato-sim
