# One folder per process; each is a thin shell around a library.
add_subdirectory(cli)
add_subdirectory(sim)
add_subdirectory(gateway)
add_subdirectory(mpc)
add_subdirectory(cen)
add_subdirectory(wbd)
