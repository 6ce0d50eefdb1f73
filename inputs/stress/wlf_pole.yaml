# What it shows: the WLF shift near its pole: T_ref = T0 + 100 K, so T - T_ref = -100 K against the pole -C2 = -101.6 K (log10 a_T = +553 at the start); heating moves away from the pole. How long: ~2 s.
scene:
  title: Stress - WLF near its pole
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
    friction: {mu0: 1.0, p_ref: 0.3e6, k: 0.1, rate_temperature: {model: wlf_savkoor, f_min: 0.3, h: 1.0, v_m: 20.0, C1: 8.86, C2: 101.6, T_ref: 393.15}}
  thermal: {enabled: true}
  time: {end: 0.008}
  watchdog: {energy_error: 0.1}
  output: {directory: out/stress/wlf_pole}
