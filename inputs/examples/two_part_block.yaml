# What it shows: a scene of two parts with their own materials and element formulations. The
# 20 x 20 x 10 mm block of two_part_block.msh (Gmsh; two_part_block.geo makes it) has a soft
# tread (the lower 6 mm, neo-Hookean C10 = 0.5 MPa, F-bar) on a stiffer backing (the upper
# 4 mm, C10 = 2 MPa, 1-point with hourglass control). It is pressed by a rigid plate with
# 120 N and slides at 1 m/s on a flat road with mu = 0.6 (p/0.3 MPa)^-0.1, PCAM area. The
# history has each part's internal energy (internal_energy_tread, internal_energy_backing),
# fields.h5 a per-element `part` field.
# How long it runs: about 2 s on one core.
scene:
  title: Two-part tread block sliding on a road
  mesh: {generator: gmsh, file: two_part_block.msh}
  materials:
    tread_rubber: {model: neo_hookean, density: 1150.0, C10: 0.5e6, bulk_modulus: 50.0e6}
    backing_rubber: {model: neo_hookean, density: 1100.0, C10: 2.0e6, bulk_modulus: 200.0e6}
  parts:
    tread: {elements: tread, material: tread_rubber, formulation: fbar}
    backing: {elements: backing, material: backing_rubber, formulation: reduced, hourglass_stiffness: 0.1}
  damping: {mass_proportional: 12000.0}
  constraints:
    top_plate: {nodes: top, type: rigid_plate, force: [0, 0, -120.0], fixed: [x, y], amplitude: {type: smooth_step, start: 0.0, end: 0.002}}
  rigid_surfaces:
    road: {type: plane, velocity: [1.0, 0, 0], amplitude: {type: smooth_step, start: 0.002, end: 0.0025}}
  contact:
    slave: [bottom, sides]
    master: road
    area: pcam
    friction: {mu0: 0.6, p_ref: 0.3e6, k: 0.1}
  time: {end: 0.02}
  output: {directory: out/two_part_block, history_interval: 1.0e-4, field_interval: 0.005}
