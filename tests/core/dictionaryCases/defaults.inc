// shared defaults
rho0 1000;
nu 1e-6;
