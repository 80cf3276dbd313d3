# mato-mpc
