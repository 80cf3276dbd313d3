# One folder per process; each is a thin shell around a library. common/: what their mains share.
add_subdirectory(common)
add_subdirectory(cli)
add_subdirectory(sim)
add_subdirectory(gateway)
add_subdirectory(mpc)
add_subdirectory(cen)
add_subdirectory(wbd)
