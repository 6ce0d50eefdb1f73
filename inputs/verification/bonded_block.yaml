# What it shows: a 10 mm neo-Hookean rubber cube (C10 0.5 MPa, K 50 MPa) bonded at its base and
# pressed by a follower pressure of 0.05 MPa on its top (smooth step over 1 ms, then held; mass-
# proportional damping settles it): the static compression of a bonded block, the coarse-mesh
# accuracy case of tests/verification/test_coarse_mesh_block.cpp (its converged value comes from
# this scene on 8^3 and 16^3 cells, fbar and full). Compare formulations and meshes with
#   --set scene.element.formulation=assumed_strain --set scene.mesh.cells=[8,8,8]
# How long it runs: about 0.2 s (4^3, reduced) to 1 min (16^3, full) on one core.
scene:
  title: Bonded rubber block under a follower pressure
  mesh:
    generator: box
    size: [0.010, 0.010, 0.010]
    cells: [4, 4, 4]
  material:
    model: neo_hookean
    density: 1100.0
    C10: 0.5e6
    bulk_modulus: 50.0e6
  element: {formulation: assumed_strain}
  damping: {mass_proportional: 1.0e4}
  constraints:
    base: {nodes: bottom, type: displacement, component: all, value: 0.0}
  loads:
    push: {surface: top, type: pressure, value: 0.05e6, amplitude: {type: smooth_step, start: 0.0, end: 0.001}}
  time: {end: 0.004}
  output: {directory: out/bonded_block, history_interval: 4.0e-5, field_interval: 1.0e-3}
