# What it shows: PCAM slides a block steadily, with physical pressures. The tread block of the
# PCAM paper (20 x 20 x 10 mm, 8 x 8 x 4 F-bar cells, slave bottom and sides) is pressed with
# 120 N and slides at 2 m/s with mu = 0.8 (p/0.3 MPa)^-0.1 f(a_T v) (default WLF-Savkoor
# parameters) and frictional heating. Normal force 120.0 N, mu_eff 0.696-0.707, largest
# pressure 2.2 MPa (the loaded edge). With the paper's binary count of nodes in contact
# (contact.pcam_gap -> 0), a node whose neighbours lifted by nanometres lost 99 % of its area:
# pressures of 1e10-1e12 Pa. Damping: with the edge area right (pcam, or nodal on the bottom
# alone) the friction-induced mode of this block grows up to 9000 1/s and is damped at 12000
# 1/s; the nodal area of bottom + sides counts the side faces into the edge nodes, lowers their
# pressure and is steady from 6000 1/s (docs/sliding_stability.md, docs/theory.md).
# tests/regression/test_pcam_steady.cpp runs it with both areas.
# How long it runs: about 4 s on one core.
scene:
  title: PCAM steady slide of a heated tread block
  mesh: {generator: box, size: [0.020, 0.020, 0.010], cells: [8, 8, 4]}
  material: {model: neo_hookean, density: 1100.0, C10: 0.5e6, bulk_modulus: 50.0e6}
  element: {formulation: fbar}
  damping: {mass_proportional: 12000.0}
  constraints:
    top_plate: {nodes: top, type: rigid_plate, force: [0, 0, -120.0], fixed: [x, y], amplitude: {type: smooth_step, start: 0.0, end: 0.002}}
  rigid_surfaces:
    road: {type: plane, velocity: [2.0, 0, 0], amplitude: {type: smooth_step, start: 0.002, end: 0.003}}
  contact:
    slave: [bottom, sides]
    master: road
    area: pcam
    friction:
      mu0: 0.8
      p_ref: 0.3e6
      k: 0.1
      rate_temperature: {model: wlf_savkoor}   # the default Savkoor and WLF parameters
  thermal:
    enabled: true
    partition: {type: effusivity, road_effusivity: 1500.0}
    coupling_interval: 1.0e-4
  time: {end: 0.03}
  output: {directory: out/pcam_steady_slide, history_interval: 1.0e-4, field_interval: 0.005}
