# What it shows: thermal columns graded to a first cell of 7e-12 m (40 cells, grading 1.6, 2 mm): stiffness ratio ~1e17, integrated by BDF. How long: ~2 s.
scene:
  title: Stress - sub-nanometre first cells
  mesh: {generator: box, size: [0.020, 0.020, 0.010], cells: [6, 6, 2]}
  material: {model: neo_hookean, density: 1100.0, C10: 0.5e6, bulk_modulus: 50.0e6}
  element: {formulation: fbar}
  damping: {mass_proportional: 6000.0}
  constraints:
    top_plate: {nodes: top, type: rigid_plate, force: [0, 0, -120.0], fixed: [x, y], amplitude: {type: smooth_step, start: 0.0, end: 0.002}}
  rigid_surfaces:
    road: {type: plane, velocity: [2.0, 0, 0], amplitude: {type: smooth_step, start: 0.002, end: 0.0025}}
  contact:
    slave: [bottom, sides]
    master: road
    friction: {mu0: 0.6, p_ref: 0.3e6, k: 0.1}
  thermal: {enabled: true, columns: {cells: 40, depth: 0.002, grading: 1.6}}
  time: {end: 0.008}
  watchdog: {energy_error: 0.1}
  output: {directory: out/stress/thin_cells}
