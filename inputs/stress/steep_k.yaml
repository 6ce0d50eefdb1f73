# What it shows: a steep pressure exponent k = 0.6 with a tiny pressure floor (1 Pa): mu = (p/p_ref)^-0.6 becomes large where p is small, capped by mu_max. How long: ~1 s.
scene:
  title: Stress - k = 0.6, p_floor 1 Pa
  mesh: {generator: box, size: [0.020, 0.020, 0.010], cells: [6, 6, 2]}
  material: {model: neo_hookean, density: 1100.0, C10: 0.5e6, bulk_modulus: 50.0e6}
  element: {formulation: fbar}
  damping: {mass_proportional: 6000.0}
  constraints:
    top_plate: {nodes: top, type: rigid_plate, force: [0, 0, -120.0], fixed: [x, y], amplitude: {type: smooth_step, start: 0.0, end: 0.002}}
  rigid_surfaces:
    road: {type: plane, velocity: [1.0, 0, 0], amplitude: {type: smooth_step, start: 0.002, end: 0.0025}}
  contact:
    slave: [bottom, sides]
    master: road
    friction: {mu0: 0.6, p_ref: 0.3e6, k: 0.6, p_floor: 1.0, mu_max: 3.0}
  time: {end: 0.008}
  watchdog: {energy_error: 0.1}
  output: {directory: out/stress/steep_k}
