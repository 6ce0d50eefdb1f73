# What it shows: the 1-D wave of tests/verification/test_wave_1d.cpp as a scene for studies. A
# linear-elastic bar (E = 10 MPa, rho = 1000 kg/m^3, nu = 0: c = 100 m/s), 0.1 m long, driven
# at its base at v0 = 0.01 m/s from t = 0. Until the reflected front returns (2 L/c = 2 ms) the
# drive does the work W = rho c A v0^2 t (1.8e-6 J at 1.8 ms).
# How long it runs: well under a second at 100 cells.
scene:
  title: 1-D wave in a bar
  mesh: {generator: box, size: [0.01, 0.01, 0.1], cells: [1, 1, 100]}
  material: {model: linear_elastic, density: 1000.0, E: 1.0e7, nu: 0.0}
  element: {formulation: reduced}
  constraints:
    drive: {nodes: bottom, type: velocity, component: z, value: 0.01}
  time: {end: 1.8e-3}
  output: {directory: out/wave_1d, history_interval: 1.0e-5, field_interval: 1.8e-3}
