# Solvers (gcsphSolve comes with the fluid-solver issue)
