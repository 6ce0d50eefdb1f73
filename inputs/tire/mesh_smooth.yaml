# What it shows: the tire generator's 225/45R17 tire (defaults of scene.mesh.tire, docs/tire.md)
# with the tread pattern `smooth`: no pattern (a slick).
# The bead is held, 2.5 bar inflate the carcass from `inner` (smooth step over the run), the
# tread and carcass are two parts. A few explicit steps only: it shows that the mesh builds and
# runs; one frame at the end (scripts/plot_tire_pattern draws the tread from it).
# How long it runs: a few seconds on one core (11,520 elements, 15,360 nodes, 14 steps).
scene:
  title: Tire mesh, smooth tread, inflated for a few steps
  mesh:
    generator: tire
    pattern: {type: smooth}
  materials:
    tread_rubber: {model: neo_hookean, density: 1150.0, C10: 0.8e6, bulk_modulus: 80.0e6}
    carcass_rubber: {model: neo_hookean, density: 1200.0, C10: 2.0e6, bulk_modulus: 200.0e6}
  parts:
    tread: {elements: tread, material: tread_rubber, formulation: reduced}
    carcass: {elements: carcass, material: carcass_rubber, formulation: reduced}
  constraints:
    rim: {nodes: bead, type: displacement, component: all, value: 0.0}
  loads:
    inflation: {surface: inner, value: 2.5e5, amplitude: {type: smooth_step, start: 0.0, end: 5.0e-5}}
  time: {end: 5.0e-5}
  output: {directory: out/tire/mesh_smooth, history_interval: 5.0e-6, field_interval: 5.0e-5}
