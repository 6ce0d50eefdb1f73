# What it shows: error against run time of the coupled mu-T case against the coupling interval:
# the heated strip with the WLF-Savkoor law of the Volterra test, mean contact temperature at
# 20 ms, against the Richardson extrapolation (first order: the temperature in mu lags by one
# interval, tests/verification/test_thermal_coupling.cpp); CVODE at rtol 1e-9 so that its
# error (rtol T) stays below the coupling error.
# Run: build/grip study inputs/studies/coupling_interval.yaml   (a few seconds)
study:
  title: Coupled mu-T, coupling interval
  scene: scenes/heated_strip.yaml
  sweep:
    scene.thermal.coupling_interval: [4.0e-4, 2.0e-4, 1.0e-4, 5.0e-5, 2.5e-5]
    scene.output.history_interval: [4.0e-4, 2.0e-4, 1.0e-4, 5.0e-5, 2.5e-5]
    scene.contact.friction.mu0: [1.0, 1.0, 1.0, 1.0, 1.0]
    scene.contact.friction.rate_temperature.model: [wlf_savkoor, wlf_savkoor, wlf_savkoor, wlf_savkoor, wlf_savkoor]
    scene.contact.friction.rate_temperature.v_m: [5.0, 5.0, 5.0, 5.0, 5.0]
    scene.thermal.cvode.rtol: [1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9]
    scene.thermal.cvode.atol: [1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9]
  quantity: {column: mean_contact_temperature, at: final, offset: 293.15}   # the rise T - T0
  reference: {type: richardson, order: 1, ratio: 2}
  output: out/studies/coupling_interval
