# What it shows: PCAM keeps a steady slide steady. The seed's tread block (20 x 20 x 10 mm,
# 8 x 8 x 4 F-bar cells, slave bottom and sides) is pressed with 120 N and slides at 2 m/s
# with mu = 0.8 (p/0.3 MPa)^-0.1 f(a_T v) (default WLF-Savkoor) and frictional heating. With a binary count of the
# nodes in contact, a corner node whose neighbour lifted by nanometres lost 99 % of its PCAM
# area and the slide turned into chatter (normal force 97-153 N, pressures of 1e12 Pa); with
# the continuous contact share (contact.pcam_gap) it slides as steadily as with the nodal area.
# tests/regression/test_pcam_steady.cpp runs it with both areas.
# How long it runs: about 6 s on one core.
scene:
  title: PCAM steady slide of a heated tread block
  mesh: {generator: box, size: [0.020, 0.020, 0.010], cells: [8, 8, 4]}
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
