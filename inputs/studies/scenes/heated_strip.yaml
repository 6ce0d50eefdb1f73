# What it shows: frictional heating at uniform pressure for studies. The thin block of
# tests/verification/test_thermal_coupling.cpp (20 x 20 x 1 mm, E = 30 MPa, nu = 0) slides at
# 0.5 m/s under 0.3 MPa with constant mu = 0.5 (or the WLF-Savkoor law of the Volterra test);
# every bottom node gets the same flux, so the surface heats like a semi-infinite body.
# How long it runs: about a second.
scene:
  title: Heated strip at uniform pressure
  mesh: {size: [0.02, 0.02, 0.001], cells: [4, 4, 1]}
  material: {model: linear_elastic, E: 3.0e7, nu: 0.0, density: 1100.0}
  damping: {mass_proportional: 5000.0}
  constraints:
    top_plate: {nodes: top, type: rigid_plate, force: [0, 0, -120.0], fixed: [x, y], amplitude: {type: smooth_step, start: 0.0, end: 0.001}}
  rigid_surfaces:
    road: {type: plane, velocity: [0.5, 0, 0], amplitude: {type: smooth_step, start: 0.001, end: 0.0015}}
  contact:
    slave: [bottom]
    master: road
    friction: {mu0: 0.5, k: 0.0, p_ref: 0.3e6}
  thermal:
    enabled: true
    columns: {cells: 40, depth: 0.001, grading: 1.1}
    coupling_interval: 1.0e-4
  time: {end: 0.02}
  output: {directory: out/heated_strip, history_interval: 1.0e-4, field_interval: 0.02}
