# What it shows: the lateral stiffness of the tread alone. The rigid-carcass tire of
# inputs/tire/cornering_rigid_carcass.yaml (the rim's rigid body holds every carcass node), not
# rolling (spin prescribed 0) and with an elastic tread (no Prony series: G = 2 C10 = 1.6 MPa),
# loaded to 3871 N; then the road is shifted sideways by 0.5 mm in 20 ms (0.025 m/s from 50 to
# 70 ms) and held to 120 ms. The rim's lateral reaction (reaction_rim_y) over the shift gives the
# footprint's lateral stiffness K_y, which the brush model puts at 2 a c_p (docs/tire.md,
# "The tread's static lateral stiffness"). Mass-proportional damping 300 1/s settles the load.
# The tread is `assumed_strain` (with `reduced` the footprint is 31 % softer: docs/tire.md).
# How long it runs: 112 s on one core at 120 cells around (--set scene.mesh.tire.cells_around=120).
scene:
  title: Tread on a rigid carcass shifted sideways by 0.5 mm (lateral stiffness)
  mesh:
    generator: tire
    pattern: {type: ribs, grooves: 4, groove_width: 1}
  materials:
    tread_rubber:
      model: neo_hookean
      density: 1150.0
      C10: 0.8e6
      bulk_modulus: 80.0e6
    carcass_rubber: {model: neo_hookean, density: 1100.0, C10: 1.6e6, bulk_modulus: 160.0e6}
  parts:
    tread: {elements: tread, material: tread_rubber, formulation: assumed_strain}
    carcass: {elements: carcass, material: carcass_rubber, formulation: reduced}
  rigid_bodies:
    rim:
      nodes: carcass   # every carcass node: a rigid carcass, the tread glued to it
      axis: [0, 1, 0]
      center: [0, 0, 0.317]
      force: [0, 0, -3871.0]
      fixed: [x, y]
      mass: 12.0
      damping: 3000.0
      amplitude: {type: smooth_step, start: 0.01, end: 0.04}
      spin: {type: prescribed, angular_velocity: 0.0}
  rigid_surfaces:
    road:
      type: plane
      point: [0, 0, 0]
      normal: [0, 0, 1]
      velocity: [0, 0.025, 0]
      amplitude: {type: table, times: [0.05, 0.0501, 0.0699, 0.07], values: [0, 1, 1, 0]}
  contact:
    slave: [tread_surface]
    master: road
    area: pcam
    friction: {mu0: 1.0, p_ref: 0.3e6, k: 0.1}
  time: {end: 0.12}
  damping: {mass_proportional: 300.0}
  output: {directory: out/tire/lateral_shift_rigid_carcass, history_interval: 1.0e-4, field_interval: 0.01}
