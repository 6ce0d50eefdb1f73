# What it shows: the step of the free-rolling tire (inputs/tire/free_rolling.yaml, default mesh,
# 11,520 elements, to 140 ms): mass scaling of the cords (time.mass_scaling_dt 4 and 3 us, with
# dt_safety 0.9) and the plain stable step with dt_safety 0.9 (the scene's default), 0.6 and
# 0.45, the spin rate at steady rolling (mean over 80-140 ms; R_e = 16.667 m/s / spin) against
# the run with dt_safety 0.45. The series of the study are the runs of one mass_scaling_dt: the
# three dt_safety runs (mass_scaling_dt 0) are the refinement series judged for convergence.
# The same runs give the rim's deflection, the rolling resistance and the hub force
# oscillation (scripts/tire_rolling_report <output>/run_<i> --from 0.08): docs/tire.md, "Step
# study of free rolling".
# Run: build/grip study inputs/studies/tire_step_study.yaml   (about 47 min on one core, shared machine)
study:
  title: Free-rolling tire, time step and mass scaling of the cords
  scene: ../tire/free_rolling.yaml
  sweep:
    scene.time.end: [0.14, 0.14, 0.14, 0.14, 0.14]
    scene.time.mass_scaling_dt: [4.0e-6, 3.0e-6, 0.0, 0.0, 0.0]
    scene.time.dt_safety: [0.9, 0.9, 0.9, 0.6, 0.45]
  series: scene.time.mass_scaling_dt
  quantity: {column: spin_rate_rim, at: mean, from: 0.08, to: 0.14}
  reference: {type: finest}
  output: out/studies/tire_step_study
