# What it shows: the example sliding scene, run by `make run`. A neo-Hookean tread block
# (20 x 20 x 10 mm, 8 x 8 x 4 hex8) is pressed by a rigid plate (120 N = 0.3 MPa mean pressure,
# smooth step over 2 ms, plate held in x and y) onto a flat road, which then slides in x at
# 0.1 m/s. Friction: mu = mu0 (p/p_ref)^-k with PCAM areas. The block sticks until its shear
# reaches mu N (about 20 ms), then slides; mu_eff settles at 0.583 (below mu0 = 0.6 because the
# edges carry more than p_ref). Its choices, and why:
#  - F-bar elements: with `reduced` and hourglass stiffness 0.03 the leading edge deforms in a
#    spurious mode and mu_eff drops by ~18 % (docs/sliding_stability.md);
#  - damping 6000 1/s: steady sliding of a held block is unstable (a 19 kHz friction-induced
#    mode grows at ~2600 1/s); mass-proportional damping above 5000-6000 1/s suppresses it
#    without changing the steady state (the block's nodes are at rest);
#  - mu0 = 0.6: at mu0 = 1 the block does not reach a steady state within 80 ms;
#  - 60 ms (not 10 ms, which ends while the block still sticks), so that the block slides.
# How long it runs: about 7 s on one core.
scene:
  title: Rubber block sliding on a flat road
  mesh:
    generator: box
    size: [0.020, 0.020, 0.010]
    cells: [8, 8, 4]
  material:
    model: neo_hookean
    density: 1100.0
    C10: 0.5e6
    bulk_modulus: 50.0e6
  element: {formulation: fbar}
  damping: {mass_proportional: 6000.0}
  constraints:
    top_plate: {nodes: top, type: rigid_plate, force: [0, 0, -120.0], fixed: [x, y], amplitude: {type: smooth_step, start: 0.0, end: 0.002}}
  rigid_surfaces:
    road: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], velocity: [0.1, 0, 0], amplitude: {type: smooth_step, start: 0.003, end: 0.004}}
  contact:
    slave: [bottom, sides]
    master: road
    penalty_scale: 10.0
    area: pcam
    pcam_alpha: 20.0
    friction:
      mu0: 0.6
      p_ref: 0.3e6
      k: 0.1
      p_floor: 1.0e3
      mu_max: 3.0
  time: {end: 0.06, dt_safety: 0.9}
  output: {directory: out/block_slide, history_interval: 5.0e-5, field_interval: 5.0e-3}
