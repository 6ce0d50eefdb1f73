# What it shows: error against run time of the five hex8 formulations on the sliding block at
# mu = 0.3 of formulations_sliding_energy.yaml (damping 24000 1/s, steady sliding on every mesh),
# for a local quantity: the displacement ux (in the sliding direction) of the centre of a side
# face parallel to it (the node at x = 0, y = 10 mm, z = 5 mm, on every mesh), the mean over
# 45-60 ms: how far the friction force shears the block at mid-height while it slides.
# Reference: 5.43049e-4 m, the first-order Richardson extrapolation of one_point_fbar on
# 16 x 16 x 8 and 32 x 32 x 16 (5.31061e-4, 5.37055e-4 m; 8 x 8 x 4: 5.16210e-4 m). Its
# uncertainty is about 0.4 %: the observed order from 8-16-32 is 1.31, which would give
# 5.41112e-4 m; assumed_strain's first-order extrapolation is 5.42626e-4 m (order 1.22:
# 5.40864e-4), reduced's 5.44302e-4 m (order 1.23: 5.43432e-4).
# Run: build/grip study inputs/studies/formulations_sliding_shear.yaml   (about 4 minutes on one
# core, most of it the 16 x 16 x 8 runs of full and fbar)
study:
  title: Sliding block at mu = 0.3, shear displacement of a side face, hex8 formulations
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
    scene.output.probes: [&p {shear: {at: [0, 0.01, 0.005]}}, *p, *p, *p, *p, *p, *p, *p, *p, *p,
                          *p, *p, *p, *p, *p]
  series: scene.element.formulation   # one refinement series (and one curve) per formulation
  quantity: {probe: shear, column: ux, at: mean, from: 0.045, to: 0.06, name: shear ux (m)}
  reference: {type: analytic, value: 5.43049e-4, order: 1, ratio: 2}
  output: out/studies/formulations_sliding_shear
