# What it shows: the 225/45R17 tire (generator defaults, tread pattern `lugs`) inflated to 2.5 bar and
# pressed onto a flat rigid road by 3871 N at the rim (force control), at rest: the static
# deflection, footprint and contact area, and the vertical stiffness.
# How long it runs: 3-4 min on one core (36,000-50,000 steps of 11,520 elements; blocks and lugs have smaller steps).
scene:
  title: Tire, lugs tread, inflated and loaded on a flat road
  mesh:
    generator: tire
    # a 7.5 mm carcass; its cells next to each bead (element set bead_apex) are the apex
    tire: {carcass_thickness: 0.0075, cells_apex: 1}
    pattern: {type: lugs, pitches: 32, lateral_groove_width: 2, lug_angle: 30}
  materials:
    tread_rubber:
      model: neo_hookean
      density: 1150.0
      C10: 0.8e6
      bulk_modulus: 80.0e6
      viscoelastic: {g: [0.10, 0.12, 0.13, 0.13, 0.10], tau: [1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 1.0e-1]}
    carcass_rubber: {model: neo_hookean, density: 1100.0, C10: 1.45e6, bulk_modulus: 145.0e6}
    apex_rubber: {model: neo_hookean, density: 1200.0, C10: 5.0e6, bulk_modulus: 500.0e6}
  parts:
    tread: {elements: tread, material: tread_rubber, formulation: assumed_strain}
    carcass: {elements: carcass_body, material: carcass_rubber, formulation: reduced}
    apex: {elements: bead_apex, material: apex_rubber, formulation: reduced}
  membranes:
    belts:
      surface: belt
      mass_per_area: 3.0
      axis: [0, 1, 0]
      axis_point: [0, 0, 0.317]
      layers:
        b1: {stiffness: 5.0e7, angle: 20.0, compression_factor: 0.1}
        b2: {stiffness: 5.0e7, angle: -20.0, compression_factor: 0.1}
    body_ply:
      surface: ply
      mass_per_area: 1.0
      axis: [0, 1, 0]
      axis_point: [0, 0, 0.317]
      layers:
        radial: {stiffness: 5.0e6, angle: 90.0, compression_factor: 0.1}
  rigid_bodies:
    rim:
      nodes: bead
      axis: [0, 1, 0]
      center: [0, 0, 0.317]
      force: [0, 0, -3871.0]
      fixed: [x, y]
      amplitude: {type: smooth_step, start: 0.02, end: 0.05}
      spin: {type: prescribed, angular_velocity: 0.0}
  loads:
    inflation: {surface: inner, value: 2.5e5, amplitude: {type: smooth_step, start: 0.0, end: 0.02}}
  rigid_surfaces:
    road: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
  contact:
    slave: [tread_surface]
    master: road
    area: pcam
    friction: {mu0: 1.0, p_ref: 0.3e6, k: 0.1}
  damping: {mass_proportional: 300.0}
  time: {end: 0.08}
  output: {directory: out/tire/static_lugs, history_interval: 5.0e-4, field_interval: 0.01, checkpoint_interval: 0.0799}
