# What it shows: the cornering tire of inputs/tire/cornering.yaml (ribs, 60 km/h, 3871 N) at a
# slip angle of 6 deg with the tread's surface heated by its own friction: the surface heat
# equation (1-D columns under every tread surface node, CVODE) gives the contact temperature,
# and the friction is mu = mu0 (p/p_ref)^-k f(a_T v) with the WLF-shifted Savkoor curve of
# inputs/thermal/heated_block.yaml. Free rolling to 0.1 s, the slip angle reached at 0.102 s
# and held to 0.25 s (2.2 revolutions). Run it with `--set scene.thermal.enabled=false` for
# the isothermal run (f at 293.15 K); scripts/tire_thermal runs both and reports the
# temperature maps, the mean contact temperature against time, Fy, and the thermal model's cost
# against the mechanics' (docs/tire.md, "Tread temperature").
# How long it runs: 791 s on one core (0.25 s: 117,723 steps), of which the thermal model 80 s
# against the mechanics' 678 s (measured beside the isothermal run on the other core).
scene:
  title: Tire cornering at 60 km/h and 6 deg with frictional heating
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
      # the slip angle in degrees: 0 until 0.1 s (free rolling), 6 deg from 0.102 s
      slip_angle:
        value: 6.0
        amplitude: {type: table, times: [0.1, 0.102], values: [0, 1]}
  contact:
    slave: [tread_surface]
    master: road
    area: pcam
    friction:
      mu0: 1.0
      p_ref: 0.3e6
      k: 0.1
      rate_temperature: {model: wlf_savkoor, f_min: 0.3, h: 1.0, v_m: 20.0, C1: 8.86, C2: 101.6, T_ref: 293.15}
  thermal:
    enabled: true
    model: columns
    columns: {cells: 20, depth: 0.002, grading: 1.2}
    partition: {type: effusivity, road_effusivity: 1500.0}
    convection: 50.0
    coupling_interval: 1.0e-4
    # the column blocks solved directly: the cheapest Newton solve on a tread-sized surface
    # (docs/thermal.md, "Cost")
    cvode: {linear_solver: columns}
  time: {end: 0.25}
  output: {directory: out/tire/cornering_thermal, history_interval: 1.0e-4, field_interval: 0.025}
