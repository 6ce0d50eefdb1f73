# What it shows: error against run time of the five hex8 formulations on the compressed bonded
# block (inputs/verification/bonded_block.yaml: 10 mm neo-Hookean cube, 0.05 MPa follower
# pressure, damped to rest by 4 ms) on 2^3, 4^3, 8^3 and 16^3 cells, one refinement series per
# formulation. Quantity: the compliance displacement u_c = 2 W / (p A) at the end, W the
# internal energy (strain + hourglass), p = 0.05 MPa, A = 1e-4 m^2, so scale = 2 / (p A) = 0.4
# m/J. Reference: its converged value 1.5495e-4 m, first-order Richardson extrapolation of fbar
# on 16^3 and 32^3 (observed order 0.99 from 8^3-16^3-32^3). docs/formulations.md has the table.
# Run: build/grip study inputs/studies/formulations_block.yaml   (about 20 s on one core, most of
# it the 16^3 runs of full and fbar)
study:
  title: Bonded block in compression, hex8 formulations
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
  series: scene.element.formulation   # one refinement series (and one curve) per formulation
  quantity: {column: internal_energy, at: final, scale: 0.4, name: u_c (m)}
  reference: {type: analytic, value: 1.5495e-4, order: 1, ratio: 2}
  output: out/studies/formulations_block
