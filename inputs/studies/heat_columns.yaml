# What it shows: error against run time of the surface temperature under column refinement:
# uniform cells (grading 1) over 1 mm, mean contact temperature at 20 ms, against the
# Richardson extrapolation of the two finest runs (second order: the surface value is
# reconstructed to second order, docs/thermal.md).
# Run: build/grip study inputs/studies/heat_columns.yaml   (about 10 s)
study:
  title: Heated strip, column refinement
  scene: scenes/heated_strip.yaml
  sweep:
    scene.thermal.columns.cells: [10, 20, 40, 80, 160]
    scene.thermal.columns.grading: [1.0, 1.0, 1.0, 1.0, 1.0]
  quantity: {column: mean_contact_temperature, at: final, offset: 293.15}   # the rise T - T0
  reference: {type: richardson, order: 2, ratio: 2}
  output: out/studies/heat_columns
