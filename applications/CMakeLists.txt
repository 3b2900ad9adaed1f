# Solvers: gcsphSolve (the fluid part of the coupled solver, issue 4).
add_subdirectory(solvers)
