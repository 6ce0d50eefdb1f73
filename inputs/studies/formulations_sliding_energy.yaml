# What it shows: error against run time of the five hex8 formulations on the sliding block at
# a friction coefficient where every mesh slides steadily (inputs/examples/block_slide.yaml with
# Coulomb friction k = 0, mu0 = 0.3 and mass-proportional damping 24000 1/s: no contact node
# sticks in 45-60 ms on 4 x 4 x 2 to 32 x 32 x 16 cells; with the scene's 6000 1/s about 160
# nodes of 32 x 32 x 16 stick in every frame, at 12000 1/s 60-80; at mu0 = 0.6,
# formulations_sliding.yaml, the 12 x 12 x 6 and finer meshes stick and slip in turn).
# Quantity: the internal energy, the mean over 45-60 ms, the energy of the block compressed by
# 120 N and sheared by the friction force mu N while it slides: a discretisation measure of the
# sliding block, where mu_eff is mu on every mesh.
# Reference: 0.0626683 J, the first-order Richardson extrapolation of one_point_fbar on
# 16 x 16 x 8 and 32 x 32 x 16 (0.0615670, 0.0621177 J; 8 x 8 x 4: 0.0604649 J, observed order
# 1.00 from 8-16-32). assumed_strain's extrapolation from the same meshes is 0.0626659 J
# (0.0611527, 0.0619093 J, order 1.10), 4e-5 below; reduced's 0.0628927 J (order 0.73, not yet
# in its asymptotic range), 0.36 % above. The damping leaves the steady state alone: 8 x 8 x 4
# and 16 x 16 x 8 give the energies of 6000 1/s to 1.3e-5.
# Run: build/grip study inputs/studies/formulations_sliding_energy.yaml   (about 4 minutes on one
# core, most of it the 16 x 16 x 8 runs of full and fbar)
study:
  title: Sliding block at mu = 0.3, internal energy, hex8 formulations
  scene: ../examples/block_slide.yaml
  sweep:
    scene.mesh.cells: [[4,4,2], [8,8,4], [16,16,8],
                       [4,4,2], [8,8,4], [16,16,8],
                       [4,4,2], [8,8,4], [16,16,8],
                       [4,4,2], [8,8,4], [16,16,8],
                       [4,4,2], [8,8,4], [16,16,8]]
    scene.element.formulation: [reduced, reduced, reduced,
                                assumed_strain, assumed_strain, assumed_strain,
                                one_point_fbar, one_point_fbar, one_point_fbar,
                                full, full, full,
                                fbar, fbar, fbar]
    scene.contact.friction.k: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    scene.contact.friction.mu0: [0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3,
                                 0.3, 0.3, 0.3]
    # mass-proportional damping 24000 1/s (the scene's 6000 lets 32 x 32 x 16 stick and slip):
    # the block's nodes are at rest while it slides, so the damping leaves the steady state alone
    scene.damping.mass_proportional: [&d 24000.0, *d, *d, *d, *d, *d, *d, *d, *d, *d, *d, *d, *d,
                                      *d, *d]
    # frames every 0.5 ms with the contact status only: scripts/docs/formulations counts the
    # sticking nodes of 45-60 ms
    scene.output.field_interval: [5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4,
                                  5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4]
    scene.output.fields: [&f [contact_status], *f, *f, *f, *f, *f, *f, *f, *f, *f, *f, *f, *f,
                          *f, *f]
  series: scene.element.formulation   # one refinement series (and one curve) per formulation
  quantity: {column: internal_energy, at: mean, from: 0.045, to: 0.06, name: internal energy (J)}
  reference: {type: analytic, value: 0.0626683, order: 1, ratio: 2}
  output: out/studies/formulations_sliding_energy
