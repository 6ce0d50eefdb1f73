# What it shows: error against run time of the free-rolling tire (inputs/tire/free_rolling.yaml)
# under refinement of the cells around (80, 120, 160: 5.6, 8.4 and 11.2 thousand elements): the
# spin rate at steady rolling (mean over 80-200 ms; R_e = 16.667 m/s / spin) against the finest
# run. The same runs give the rim's deflection (displacement_rim_z, from their history.csv) and
# the footprint (scripts/tire_footprint <output>/run_<i>): docs/tire.md, "Mesh study".
# Run: build/grip study inputs/studies/tire_free_rolling.yaml   (about 20 min on one core)
study:
  title: Free-rolling tire, cells around
  scene: ../tire/free_rolling.yaml
  sweep:
    scene.mesh.tire.cells_around: [80, 120, 160]
  quantity: {column: spin_rate_rim, at: mean, from: 0.08, to: 0.2}
  reference: {type: finest}
  output: out/studies/tire_free_rolling
