# the mato command line
