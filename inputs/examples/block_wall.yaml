# What it shows: two contact pairs in one scene. A 20 x 20 x 10 mm rubber block (8 x 8 x 4
# F-bar cells) is pressed onto a road by a rigid plate with 120 N down and pushed against a rigid
# wall at its +x side with 30 N; both contacts frictionless, damped to rest. The history has the
# totals and each pair's columns (normal_force_road, normal_force_wall, ...): at rest the road
# carries 120 N and the wall 30 N, as statics says.
# How long it runs: about 2 s on one core.
scene:
  title: Block pressed onto a road and against a wall
  mesh: {generator: box, size: [0.020, 0.020, 0.010], cells: [8, 8, 4]}
  material: {model: neo_hookean, density: 1100.0, C10: 0.5e6, bulk_modulus: 50.0e6}
  element: {formulation: fbar}
  damping: {mass_proportional: 3000.0}
  constraints:
    top_plate: {nodes: top, type: rigid_plate, force: [30.0, 0, -120.0], fixed: [y], amplitude: {type: smooth_step, start: 0.0, end: 0.004}}
  rigid_surfaces:
    road: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    wall: {type: plane, point: [0.01, 0, 0], normal: [-1, 0, 0]}
  contact:
    road: {slave: [bottom], master: road, area: nodal, friction: {mu0: 0.0}}
    wall: {slave: [xmax], master: wall, area: nodal, friction: {mu0: 0.0}}
  time: {end: 0.012}
  output: {directory: out/block_wall, history_interval: 1.0e-4, field_interval: 0.006}
