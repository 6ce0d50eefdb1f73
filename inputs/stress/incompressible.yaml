# What it shows: near-incompressible rubber, K/G = 5000 (K = 5 GPa, G = 1 MPa), F-bar, pressed and sliding: the dilatational wave sets a step 70 times below the shear one. How long: ~10 s.
scene:
  title: Stress - K/G = 5000
  mesh: {generator: box, size: [0.020, 0.020, 0.010], cells: [6, 6, 2]}
  material: {model: neo_hookean, density: 1100.0, C10: 0.5e6, bulk_modulus: 5.0e9}
  element: {formulation: fbar}
  damping: {mass_proportional: 6000.0}
  constraints:
    top_plate: {nodes: top, type: rigid_plate, force: [0, 0, -120.0], fixed: [x, y], amplitude: {type: smooth_step, start: 0.0, end: 0.002}}
  rigid_surfaces:
    road: {type: plane, velocity: [1.0, 0, 0], amplitude: {type: smooth_step, start: 0.002, end: 0.0025}}
  contact:
    slave: [bottom, sides]
    master: road
    friction: {mu0: 0.6, p_ref: 0.3e6, k: 0.1}
  time: {end: 0.004}
  watchdog: {energy_error: 0.1}
  output: {directory: out/stress/incompressible}
