# What it shows: the 225/45R17 tire of inputs/tire/free_rolling.yaml with the `ribs` pattern
# cornering at 60 km/h under 3871 N (Flat-Trac style: the hub stays in place, the road moves at
# 16.667 m/s and its direction is turned about the vertical by the slip angle alpha, which steps
# through 0, 1, 2, 4, 6, 8, 10, 15 deg in one run: a `table` amplitude). The rim spins freely.
# Each angle is held 60 ms (1 m rolled, about 6 lateral relaxation lengths of this tire); the
# lateral force Fy (friction_force_y; ISO 8855 wheel axes: x forward, y left, z up, so that a
# positive slip angle gives a negative Fy) and the aligning moment Mz (-moment_rim_z) are
# averaged over the last 30 ms of each hold: scripts/tire_study does that (and runs the
# patterns, the areas and the braking curve: docs/tire.md, "Cornering and braking").
# How long it runs: about 30 min on one core (0.58 s: 265,000 steps of about 6.8 ms, the cost
# per step of inputs/tire/free_rolling.yaml; 11,520 elements).
scene:
  title: Tire cornering at 60 km/h, slip angle 0-15 deg in steps
  mesh:
    generator: tire
    # a 7.5 mm carcass; its cells next to each bead (element set bead_apex) are the apex
    tire: {carcass_thickness: 0.0075, cells_apex: 1}
    pattern: {type: ribs, grooves: 4, groove_width: 1}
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
      mass: 12.0
      damping: 3000.0
      amplitude: {type: smooth_step, start: 0.01, end: 0.04}
      spin: {type: free, inertia: 0.6}
  initial_velocity: {type: rotation, axis: [0, 1, 0], point: [0, 0, 0.317], angular_velocity: 53.5}
  loads:
    inflation: {surface: inner, value: 2.5e5, amplitude: {type: smooth_step, start: 0.0, end: 0.01}}
  rigid_surfaces:
    road:
      type: plane
      point: [0, 0, 0]
      normal: [0, 0, 1]
      velocity: [-16.667, 0, 0]
      # the slip angle in degrees: 0 until 0.1 s (free rolling to a steady state), then
      # 0, 1, 2, 4, 6, 8, 10, 15 deg, each reached in 2 ms and held 60 ms
      slip_angle:
        value: 1.0
        amplitude:
          type: table
          times: [0.1, 0.102, 0.16, 0.162, 0.22, 0.222, 0.28, 0.282, 0.34, 0.342, 0.4, 0.402, 0.46, 0.462, 0.52, 0.522]
          values: [0, 0, 0, 1, 1, 2, 2, 4, 4, 6, 6, 8, 8, 10, 10, 15]
  contact:
    slave: [tread_surface]
    master: road
    area: pcam
    friction: {mu0: 1.0, p_ref: 0.3e6, k: 0.1}
  time: {end: 0.58}
  output: {directory: out/tire/cornering, history_interval: 1.0e-4, field_interval: 0.06}
