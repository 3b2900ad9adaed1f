# Libraries, one direction of dependency: core -> parallel -> geometry -> particles -> sph -> solids -> io
add_subdirectory(core)
add_subdirectory(parallel)
add_subdirectory(geometry)
add_subdirectory(particles)
add_subdirectory(sph)
add_subdirectory(solids)
add_subdirectory(io)
