# What it shows: a normal load of 12 bar (480 N on 20 x 20 mm): the side walls bulge onto the road while the block slides at 1 m/s. Finishes; how long: ~1 s.
scene:
  title: Stress - 12 bar normal load, sliding
  mesh: {generator: box, size: [0.020, 0.020, 0.010], cells: [6, 6, 2]}
  material: {model: neo_hookean, density: 1100.0, C10: 0.5e6, bulk_modulus: 50.0e6}
  element: {formulation: fbar}
  damping: {mass_proportional: 6000.0}
  constraints:
    top_plate: {nodes: top, type: rigid_plate, force: [0, 0, -480.0], fixed: [x, y], amplitude: {type: smooth_step, start: 0.0, end: 0.002}}
  rigid_surfaces:
    road: {type: plane, velocity: [1.0, 0, 0], amplitude: {type: smooth_step, start: 0.002, end: 0.0025}}
  contact:
    slave: [bottom, sides]
    master: road
    friction: {mu0: 0.6, p_ref: 0.3e6, k: 0.1}
  time: {end: 0.008}
  watchdog: {energy_error: 0.1}
  output: {directory: out/stress/high_load}
