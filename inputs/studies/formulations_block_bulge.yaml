# What it shows: error against run time of the five hex8 formulations on the compressed bonded
# block of formulations_block.yaml, for a local quantity instead of the energy: the bulge, the
# outward displacement ux of the centre of a side face (the node at x = 5 mm, y = 0, z = 5 mm,
# on every mesh of the series). The compliance of formulations_block.yaml is a global energy, in
# which errors of opposite sign may cancel; the bulge is where the side faces bend.
# Reference: 4.27233e-5 m, the Richardson extrapolation of fbar on 16^3 and 32^3 with the
# observed order 1.45 of 8^3-16^3-32^3 (4.28241e-5, 4.27602e-5, 4.27368e-5 m; first order would
# give 4.27134e-5, 2.3e-4 lower); assumed_strain on 8^3-16^3-32^3 (4.26599e-5, 4.27069e-5,
# 4.27187e-5 m) has order 2.0 and extrapolates to 4.27226e-5, 1.6e-4 below: the reference's
# uncertainty. docs/formulations.md has the table.
# Run: build/grip study inputs/studies/formulations_block_bulge.yaml   (about 20 s on one core)
study:
  title: Bonded block in compression, side-face bulge, hex8 formulations
  scene: ../verification/bonded_block.yaml
  sweep:
    scene.mesh.cells: [[2,2,2], [4,4,4], [8,8,8], [16,16,16],
                       [2,2,2], [4,4,4], [8,8,8], [16,16,16],
                       [2,2,2], [4,4,4], [8,8,8], [16,16,16],
                       [2,2,2], [4,4,4], [8,8,8], [16,16,16],
                       [2,2,2], [4,4,4], [8,8,8], [16,16,16]]
    scene.element.formulation: [reduced, reduced, reduced, reduced,
                                assumed_strain, assumed_strain, assumed_strain, assumed_strain,
                                one_point_fbar, one_point_fbar, one_point_fbar, one_point_fbar,
                                full, full, full, full,
                                fbar, fbar, fbar, fbar]
    scene.output.probes: [&p {bulge: {at: [0.005, 0, 0.005]}}, *p, *p, *p, *p, *p, *p, *p, *p, *p,
                          *p, *p, *p, *p, *p, *p, *p, *p, *p, *p]
  series: scene.element.formulation   # one refinement series (and one curve) per formulation
  quantity: {probe: bulge, column: ux, at: final, name: bulge ux (m)}
  # order 2: a displacement of trilinear elements converges as h^2 where the solution is smooth
  # (the bonded edges lower it; the series show 1.45-2.2)
  reference: {type: analytic, value: 4.27233e-5, order: 2, ratio: 2}
  output: out/studies/formulations_block_bulge
