# What it shows: error against run time of the five hex8 formulations on the sliding block at
# a friction coefficient where every mesh slides steadily (inputs/examples/block_slide.yaml with
# Coulomb friction k = 0, mu0 = 0.3: no contact node sticks from about 20 ms on, on 4 x 4 x 2 to
# 16 x 16 x 8 cells; at mu0 = 0.6, formulations_sliding.yaml, the 12 x 12 x 6 and finer meshes
# stick and slip in turn, at mu0 = 0.3 the 32 x 32 x 16 mesh). Quantity: the internal energy, the mean over 45-60 ms, the energy of
# the block compressed by 120 N and sheared by the friction force mu N while it slides: a
# discretisation measure of the sliding block, where mu_eff is mu on every mesh.
# Reference: 0.0621634 J, the first-order Richardson extrapolation of one_point_fbar on 16 x 16 x 8
# and 32 x 32 x 16 (0.0615678, 0.0618656 J; 4 x 4 x 2 and 8 x 8 x 4: 0.0583449, 0.0604656 J,
# observed order 0.95 from 4-8-16). Its uncertainty is about 0.3 %: the order from 8-16-32 is
# 1.89, which would give 0.0619755 J, and on 32 x 32 x 16 about 160 of the contact nodes stick
# in every frame (mu_eff 0.2983: the friction-induced stick-slip of the finer meshes), which
# lowers the shear energy; assumed_strain on 32 x 32 x 16 gives 0.0616553 J.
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
    # frames every 0.5 ms with the contact status only: scripts/docs/formulations counts the
    # sticking nodes of 45-60 ms
    scene.output.field_interval: [5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4,
                                  5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4]
    scene.output.fields: [&f [contact_status], *f, *f, *f, *f, *f, *f, *f, *f, *f, *f, *f, *f,
                          *f, *f]
  series: scene.element.formulation   # one refinement series (and one curve) per formulation
  quantity: {column: internal_energy, at: mean, from: 0.045, to: 0.06, name: internal energy (J)}
  reference: {type: analytic, value: 0.0621634, order: 1, ratio: 2}
  output: out/studies/formulations_sliding_energy
