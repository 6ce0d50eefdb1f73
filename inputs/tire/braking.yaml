# What it shows: the 225/45R17 tire of inputs/tire/free_rolling.yaml with the `ribs` pattern
# braking at 60 km/h under 3871 N: the road moves at 16.667 m/s, the rim's spin is prescribed
# at (1 - s) Omega0 with the slip ratio s stepping through 0, 2, 5, 10, 15 % in one run (a
# `table` amplitude), Omega0 the free-rolling spin (R_e = V / Omega0). Here the spin is
# prescribed from the start (the load comes on while the tire rolls at Omega0);
# scripts/tire_study instead restarts from a free-rolling run and takes Omega0 from it. The
# braking force Fx (friction_force_x, negative: against the travel, ISO 8855) is averaged over
# the last 30 ms of each 60 ms hold.
# How long it runs: about 21 min on one core (0.4 s: 183,000 steps of about 6.8 ms, the cost
# per step of inputs/tire/free_rolling.yaml; 11,520 elements).
scene:
  title: Tire braking at 60 km/h, slip ratio 0-15 % in steps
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
      # the spin prescribed at (1 - s) Omega0: Omega0 the free-rolling spin of this scene
      # (53.31 rad/s measured with the smooth tread; scripts/tire_study measures it per
      # pattern and area), s = 0, 2, 5, 10, 15 %, each reached in 2 ms and held 60 ms
      spin:
        type: prescribed
        angular_velocity: 53.31
        inertia: 0.6
        amplitude:
          type: table
          times: [0.1, 0.102, 0.16, 0.162, 0.22, 0.222, 0.28, 0.282, 0.34, 0.342]
          values: [1, 1, 1, 0.98, 0.98, 0.95, 0.95, 0.9, 0.9, 0.85]
  initial_velocity: {type: rotation, axis: [0, 1, 0], point: [0, 0, 0.317], angular_velocity: 53.5}
  loads:
    inflation: {surface: inner, value: 2.5e5, amplitude: {type: smooth_step, start: 0.0, end: 0.01}}
  rigid_surfaces:
    road: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], velocity: [-16.667, 0, 0]}
  contact:
    slave: [tread_surface]
    master: road
    area: pcam
    friction: {mu0: 1.0, p_ref: 0.3e6, k: 0.1}
  time: {end: 0.4}
  output: {directory: out/tire/braking, history_interval: 1.0e-4, field_interval: 0.06}
