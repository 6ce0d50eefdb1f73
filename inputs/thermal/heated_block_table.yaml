# What it shows: the heated tread block of heated_block.yaml with the `table` friction model:
# f(v, T) bilinear in (log10 v, T) on friction_table.csv (the same WLF-Savkoor curve sampled
# every 10 K and half decade), so the two runs should agree to the interpolation error.
# How long it runs: about 10 s on one core.
scene:
  title: Heated tread block - tabulated friction f(v, T)
  mesh: {generator: box, size: [0.020, 0.020, 0.010], cells: [8, 8, 3]}
  material: {model: neo_hookean, density: 1100.0, C10: 0.5e6, bulk_modulus: 50.0e6}
  element: {formulation: fbar}
  damping: {mass_proportional: 6000.0}
  constraints:
    top_plate: {nodes: top, type: rigid_plate, force: [0, 0, -120.0], fixed: [x, y], amplitude: {type: smooth_step, start: 0.0, end: 0.002}}
  rigid_surfaces:
    road: {type: plane, velocity: [2.0, 0, 0], amplitude: {type: smooth_step, start: 0.002, end: 0.003}}
  contact:
    slave: [bottom, sides]
    master: road
    area: pcam
    friction:
      mu0: 1.0
      p_ref: 0.3e6
      k: 0.1
      rate_temperature: {model: table, file: friction_table.csv}
  thermal:
    enabled: true
    model: columns
    columns: {cells: 30, depth: 0.002, grading: 1.15}
    partition: {type: effusivity, road_effusivity: 1500.0}
    convection: 50.0
    coupling_interval: 1.0e-4
  time: {end: 0.05}
  output: {directory: out/heated_block_table, history_interval: 1.0e-4, field_interval: 0.005}
