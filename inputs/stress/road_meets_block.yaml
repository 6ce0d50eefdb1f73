# A frictionless road moving up at 0.2 m/s meets a block at rest, held at its top, at step 193
# (0.302 mm below it at t = 0). At the first contact step every energy is about the penalty's
# one-step work (1e-6 J) and the balance error is 0.61 at that row, 0.075 three steps later,
# 0.012 at the end (the undamped block bounces, each contact adding about 1e-5 J while the
# road's work grows): a transient, not a blow-up, which the energy watchdog lets pass (it stops
# a run over its limit at 3 history rows in a row). tests/regression/test_stress.cpp.
# How long it runs: 0.05 s.
scene:
  title: A moving road meets a block at rest
  mesh: {generator: box, size: [0.02, 0.02, 0.01], cells: [4, 4, 2]}
  material: {model: neo_hookean, density: 1100.0, C10: 0.5e6, bulk_modulus: 50.0e6}
  element: {formulation: fbar}
  constraints:
    hold: {nodes: top, type: displacement, component: all, value: 0.0}
  rigid_surfaces:
    road: {type: plane, point: [0, 0, -0.000302], velocity: [0, 0, 0.2]}
  contact:
    slave: [bottom]
    master: road
    friction: {mu0: 0.0}
  time: {end: 0.002}
  output: {directory: out/road_meets_block, history_interval: 0.0, field_interval: 1.0e-3}
