# What it shows: the 225/45R17 tire (smooth tread, viscoelastic tread rubber, steel belts and a
# radial body ply as cord layers) rolling freely at 60 km/h on a flat road (Flat-Trac style: the
# hub stays in place, the road moves at -16.667 m/s in x): every node starts with the rigid
# rotation of the rim, the inflation (2.5 bar) comes on over 10 ms, then the 3871 N load by force
# control over 30 ms, the rim's spin is free (0.6 kg m^2 of wheel inertia), its 12 kg wheel on a
# 3000 N s/m damper (a suspension's, near critical for the 25 Hz bounce, no force at rest). At steady state the
# spin gives the effective rolling radius R_e = V / Omega, the rim's x reaction the rolling
# resistance (the tread's hysteresis), and the history the hub force oscillation.
# How long it runs: about 10 min on one core (91,000 steps of 2.19e-6 s, 11,520 elements), 5 min on 2 ranks.
scene:
  title: Tire rolling freely at 60 km/h
  mesh:
    generator: tire
    # a 7.5 mm carcass; its cells next to each bead (element set bead_apex) are the apex
    tire: {carcass_thickness: 0.0075, cells_apex: 1}
    pattern: {type: smooth}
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
    road: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], velocity: [-16.667, 0, 0]}
  contact:
    slave: [tread_surface]
    master: road
    area: pcam
    friction: {mu0: 1.0, p_ref: 0.3e6, k: 0.1}
  time: {end: 0.2}
  output: {directory: out/tire/free_rolling, history_interval: 2.5e-4, field_interval: 0.02}
