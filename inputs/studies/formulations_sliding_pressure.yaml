# What it shows: error against run time of the five hex8 formulations on the sliding block at
# mu = 0.3 of formulations_sliding_energy.yaml (damping 24000 1/s, steady sliding on every mesh),
# for the quantity the friction law reads: the contact pressure of the node at the centre of the
# bottom face (x = y = z = 0, a node of every mesh), the mean over 45-60 ms. The nominal
# pressure is 120 N / 400 mm^2 = 0.3 MPa; friction and the held plate shift the load towards the
# edge x = -10 mm, and the centre carries about 0.343 MPa.
# Reference: 343157.7 Pa, one_point_fbar on 32 x 32 x 16 (build/grip run
# inputs/examples/block_slide.yaml --set scene.mesh.cells=[32,32,16] --set
# scene.element.formulation=one_point_fbar --set scene.contact.friction.k=0 --set
# scene.contact.friction.mu0=0.3 --set scene.damping.mass_proportional=24000 --set
# "scene.output.probes={centre: {at: [0, 0, 0]}}", about 7 minutes): the series 4-8-16-32 gives
# 361592, 347165, 343190, 343158 Pa, so the 16 -> 32 change is 1e-4 of the value (a first-order
# extrapolation would be 343126 Pa); fbar on 16 x 16 x 8 is 343050 Pa, 3e-4 below it;
# assumed_strain on 32 x 32 x 16 (the same command) is 342750 Pa, 1.2e-3 below it, and its
# series 348214, 342600, 341971, 342750 Pa is not monotone. The reference's uncertainty is taken
# as that 1.2e-3 between the two 32 x 32 x 16 runs (reference.uncertainty); the steps of the
# one_point_fbar series do not yet fall at one rate (observed order 1.9 from 4-8-16, about 7
# from 8-16-32).
# Run: build/grip study inputs/studies/formulations_sliding_pressure.yaml   (about 4 minutes on one
# core, most of it the 16 x 16 x 8 runs of full and fbar)
study:
  title: Sliding block at mu = 0.3, contact pressure at the centre of the bottom, hex8 formulations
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
    scene.output.probes: [&p {centre: {at: [0, 0, 0]}}, *p, *p, *p, *p, *p, *p, *p, *p, *p, *p,
                          *p, *p, *p, *p]
  series: scene.element.formulation   # one refinement series (and one curve) per formulation
  quantity: {probe: centre, column: contact_pressure, at: mean, from: 0.045, to: 0.06,
             name: centre pressure (Pa)}
  reference: {type: analytic, value: 343157.7, uncertainty: 1.2e-3, order: 2, ratio: 2}
  output: out/studies/formulations_sliding_pressure
