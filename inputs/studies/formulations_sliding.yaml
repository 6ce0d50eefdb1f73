# What it shows: error against run time of the five hex8 formulations on the sliding block
# (inputs/examples/block_slide.yaml with Coulomb friction k = 0, mu0 = 0.6; damping 6000 1/s,
# above the threshold of the friction-induced mode, docs/sliding_stability.md) on 4 x 4 x 2,
# 8 x 8 x 4 and 16 x 16 x 8 cells, one refinement series per formulation. Quantity: mu_eff, the
# mean over 45-60 ms (every contact node slides from about 31 ms on), against mu = 0.6, its
# value when every contact node slides with mu N. docs/formulations.md has the table.
# Run: build/grip study inputs/studies/formulations_sliding.yaml   (about 4 minutes on one core,
# most of it the 16 x 16 x 8 runs)
study:
  title: Sliding block, hex8 formulations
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
    # frames every 0.5 ms with the nodal contact fields only: scripts/docs/formulations averages
    # the nodal contact pressures over 45-60 ms and compares them with the finest fbar run
    scene.output.field_interval: [5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4,
                                  5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4]
    scene.output.fields: [&f [contact_pressure_nodal, contact_area_nodal, contact_status],
                          *f, *f, *f, *f, *f, *f, *f, *f, *f, *f, *f, *f, *f, *f]
  series: scene.element.formulation   # one refinement series (and one curve) per formulation
  quantity: {column: mu_eff, at: mean, from: 0.045, to: 0.06}
  reference: {type: analytic, value: 0.6}   # no order assumed: the errors must shrink
  output: out/studies/formulations_sliding
