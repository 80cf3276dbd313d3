# One folder per library; each registers its tests with the library's label (ctest -L <lib>).
add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(motion)
add_subdirectory(dds)
add_subdirectory(sim)
add_subdirectory(qp)
add_subdirectory(centroidal)
