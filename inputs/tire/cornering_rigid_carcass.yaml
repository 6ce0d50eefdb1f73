# What it shows: the check of the tread alone. The tire of inputs/tire/cornering.yaml (ribs
# pattern, the same tread rubber and friction) with a rigid carcass: the rim's rigid body holds
# every node of the carcass (node set `carcass`), so the tread is a layer of rubber glued to a
# rigid ring, as in the brush model; no cord layers and no inflation (they would act on rigid
# nodes only). The slip angle steps through 0, 1, 2, 4, 6, 8, 10, 15 deg (60 ms holds), the spin
# is free. scripts/tire_brush_check compares Fy(alpha) with the brush model of the same
# footprint half-length, tread shear stiffness and friction (docs/tire.md, "The tread alone").
# The tread is `assumed_strain`: with `reduced` (Flanagan-Belytschko at 0.03) the footprint's
# lateral stiffness is 31 % softer (docs/tire.md, "The tread's static lateral stiffness").
# How long it runs: 1037 s on one core at 120 cells around (--set scene.mesh.tire.cells_around=120),
# with other runs on the machine; about 1.5 times that at the default 160.
scene:
  title: Tread on a rigid carcass cornering at 60 km/h (the brush model's tire)
  mesh:
    generator: tire
    pattern: {type: ribs, grooves: 4, groove_width: 1}
  materials:
    tread_rubber:
      model: neo_hookean
      density: 1150.0
      C10: 0.8e6
      bulk_modulus: 80.0e6
      viscoelastic: {g: [0.10, 0.12, 0.13, 0.13, 0.10], tau: [1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 1.0e-1]}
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
      spin: {type: free, inertia: 0.6}
  initial_velocity: {type: rotation, axis: [0, 1, 0], point: [0, 0, 0.317], angular_velocity: 53.5}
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
  output: {directory: out/tire/cornering_rigid_carcass, history_interval: 1.0e-4, field_interval: 0.06}
