# What it shows: a tread-rubber block (10 x 10 x 10 mm, 4 x 4 x 4 reduced hex8, neo-Hookean
# with the five-term Prony series of the tread compound, docs/theory.md section 2b: loss factor
# tan delta 0.15 / 0.13 / 0.10 at 10 / 100 / 1000 Hz) bonded at its base and sheared at its top
# by a prescribed x velocity 0.0628 m/s sin(2 pi 100 t): the top moves as
# 0.1 mm (1 - cos(2 pi 100 t)) (1 % shear about a mean of 1 %, from rest), no damping and no
# bulk viscosity. reaction_shear_x against that displacement is the stress-strain loop;
# viscoelastic_dissipation grows by its area every period and the energy balance closes
# (energy_error below 1e-3).
# How long it runs: about 2 s on one core (5 periods, 50 ms).
scene:
  title: Tread-rubber block sheared at 100 Hz (Prony viscoelasticity)
  mesh:
    generator: box
    size: [0.010, 0.010, 0.010]
    cells: [4, 4, 4]
  material:
    model: neo_hookean
    density: 1100.0
    C10: 0.5e6
    bulk_modulus: 50.0e6
    viscoelastic:
      g: [0.10, 0.12, 0.13, 0.13, 0.10]
      tau: [1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 1.0e-1]
  element: {formulation: reduced, hourglass_stiffness: 0.03, bulk_viscosity_linear: 0.0, bulk_viscosity_quadratic: 0.0}
  damping: {mass_proportional: 0.0}
  constraints:
    base: {nodes: bottom, type: displacement, component: all, value: 0.0}
    shear: {nodes: top, type: velocity, component: x, value: 0.06283185307179587, amplitude: {type: sine, frequency: 100.0}}
  time: {end: 0.05, dt_safety: 0.9}
  output: {directory: out/viscoelastic_block, history_interval: 5.0e-5, field_interval: 5.0e-3}
