# What it shows: PCAM with alpha = 1000: a face counts only when all its nodes are in contact (w(3/4) = exp(-250)). How long: ~1 s.
scene:
  title: Stress - pcam_alpha 1000
  mesh: {generator: box, size: [0.020, 0.020, 0.010], cells: [6, 6, 2]}
  material: {model: neo_hookean, density: 1100.0, C10: 0.5e6, bulk_modulus: 50.0e6}
  element: {formulation: fbar}
  damping: {mass_proportional: 6000.0}
  constraints:
    top_plate: {nodes: top, type: rigid_plate, force: [0, 0, -320.0], fixed: [x, y], amplitude: {type: smooth_step, start: 0.0, end: 0.002}}
  rigid_surfaces:
    road: {type: plane, velocity: [1.0, 0, 0], amplitude: {type: smooth_step, start: 0.002, end: 0.0025}}
  contact:
    slave: [bottom, sides]
    master: road
    area: pcam
    pcam_alpha: 1000.0
    friction: {mu0: 0.6, p_ref: 0.3e6, k: 0.3}
  time: {end: 0.008}
  watchdog: {energy_error: 0.1}
  output: {directory: out/stress/pcam_alpha_1000}
