# One folder per library, one target each (mato::<name>). See docs/ARCHITECTURE.md.
add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(motion)
add_subdirectory(dds)
add_subdirectory(sim)
add_subdirectory(qp)
add_subdirectory(centroidal)
add_subdirectory(wholebody)
