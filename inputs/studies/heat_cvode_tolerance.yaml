# What it shows: error against run time of the surface temperature against CVODE's tolerance,
# mean contact temperature at 20 ms against the tightest run.
# Run: build/grip study inputs/studies/heat_cvode_tolerance.yaml   (a few seconds)
study:
  title: Heated strip, CVODE tolerance
  scene: scenes/heated_strip.yaml
  sweep:
    scene.thermal.cvode.rtol: [1.0e-3, 1.0e-4, 1.0e-5, 1.0e-6, 1.0e-7, 1.0e-9]
    scene.thermal.cvode.atol: [1.0e-3, 1.0e-4, 1.0e-5, 1.0e-6, 1.0e-7, 1.0e-9]
  quantity: {column: mean_contact_temperature, at: final, offset: 293.15}   # the rise T - T0
  reference: {type: finest}
  output: out/studies/heat_cvode_tolerance
