#!/usr/bin/python3
"""scripts/tire_footprint and scripts/tire_rolling_report as a user runs them, from another
directory, on coarse versions of inputs/tire/static_smooth.yaml and free_rolling.yaml (24
sectors, 4 cells across, shortened ramps: a few seconds each):
  - tire_footprint: exit 0, footprint.png written, the printed footprint width at most the tread
    width (0.18 m plus a node spacing), contact area PCAM <= nodal (the PCAM area leaves out the
    side faces), the normal force within 30 % of 3871 N (the coarse tire is still settling);
    --json writes the same figures; a directory without fields.h5: exit 2, one line on stderr;
  - tire_rolling_report: exit 0, R_e = V / Omega between 0.29 and 0.33 m (the loaded radius
    is about 0.30 m, the free radius 0.317 m), a finite rolling resistance coefficient; a run
    without a rigid body: exit 2, one line;
  - scripts/docs/tire_step_study on a tiny `grip study` of the coarse rolling tire (20 ms;
    runs: mass_scaling_dt 5 us (the coarse tire runs at 3.6 us without it), dt_safety 0.9 and
    0.6): exit 0, the PNG written, a table row per run, the reference the dt_safety 0.6 run, an
    added mass only in the mass-scaled row and as a share of the mesh's mass; a directory that
    is not a study: exit 2, one line.
Usage: test_tire_scripts.py GRIP_EXECUTABLE WORK_DIR
Prints one line per check and 'N passed, M failed'; exits 1 on a failure."""
import json, os, re, shutil, subprocess, sys

grip, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
shutil.rmtree(work, ignore_errors=True)
elsewhere = os.path.join(work, "elsewhere")
os.makedirs(elsewhere)
passed = failed = 0


def check(ok, what):
    global passed, failed
    print(("ok:   " if ok else "FAIL: ") + what)
    passed, failed = passed + bool(ok), failed + (not ok)


def sh(cmd):
    return subprocess.run(cmd, cwd=elsewhere, capture_output=True, text=True, timeout=300)


coarse = ["--set", "scene.mesh.tire.cells_around=24", "--set", "scene.mesh.tire.cells_across=4",
          "--set", "scene.mesh.tire.cells_depth=1", "--set", "scene.mesh.tire.cells_sidewall=2"]
static = os.path.join(work, "static")
r = sh([grip, "run", os.path.join(repo, "inputs/tire/static_smooth.yaml"), *coarse,
        "--set", "scene.loads.inflation.amplitude.end=0.005",
        "--set", "scene.rigid_bodies.rim.amplitude.start=0.005",
        "--set", "scene.rigid_bodies.rim.amplitude.end=0.015",
        "--set", "scene.time.end=0.03", "--set", "scene.output.field_interval=0.03",
        "--set", "scene.output.checkpoint_interval=0", "-o", static])
check(r.returncode == 0, f"coarse static tire: exit {r.returncode} {r.stderr[-200:]}")
fp = os.path.join(repo, "scripts", "tire_footprint")
r = sh([fp, static, "--json", "fp.json"])
check(r.returncode == 0, f"tire_footprint: exit {r.returncode} {r.stderr[-200:]}")
check(os.path.isfile(os.path.join(static, "footprint.png")) and
      os.path.getsize(os.path.join(static, "footprint.png")) > 1000, "footprint.png written")
vals = dict(re.findall(r"^(\w+): (\S+)$", r.stdout, re.M))
try:
    width, area, area_n, fn = (float(vals[k]) for k in
                               ("width", "contact_area", "contact_area_nodal", "normal_force"))
    check(0 < width <= 0.18 + 0.05, f"footprint width {width} m within the tread width")
    check(0 < area <= area_n, f"PCAM area {area} <= nodal area {area_n}")
    check(abs(fn / 3871 - 1) < 0.3, f"normal force {fn} N within 30 % of 3871 N")
    j = json.load(open(os.path.join(elsewhere, "fp.json")))
    check(abs(j["width"] - width) <= 1e-6 * width, "--json writes the printed figures")
except (KeyError, ValueError, FileNotFoundError) as e:
    check(False, f"tire_footprint output parsed: {e}")
r = sh([fp, elsewhere])
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1,
      f"tire_footprint on a directory without fields.h5: exit {r.returncode}, {r.stderr.strip()}")

roll = os.path.join(work, "roll")
r = sh([grip, "run", os.path.join(repo, "inputs/tire/free_rolling.yaml"), *coarse,
        "--set", "scene.loads.inflation.amplitude.end=0.002",
        "--set", "scene.rigid_bodies.rim.amplitude.start=0.002",
        "--set", "scene.rigid_bodies.rim.amplitude.end=0.012",
        "--set", "scene.time.end=0.04", "--set", "scene.output.field_interval=1.0", "-o", roll])
check(r.returncode == 0, f"coarse rolling tire: exit {r.returncode} {r.stderr[-200:]}")
rep = os.path.join(repo, "scripts", "tire_rolling_report")
r = sh([rep, roll, "--from", "0.025"])
check(r.returncode == 0, f"tire_rolling_report: exit {r.returncode} {r.stderr[-200:]}")
vals = dict(re.findall(r"^(\w+): (\S+)$", r.stdout, re.M))
try:
    Re, rrc = float(vals["effective_rolling_radius"]), float(vals["rolling_resistance_coefficient"])
    check(0.29 < Re < 0.33, f"R_e = {Re} m")
    check(rrc == rrc and rrc < 1.0, f"rolling resistance coefficient {rrc} finite")
except (KeyError, ValueError) as e:
    check(False, f"tire_rolling_report output parsed: {e}")
plain = os.path.join(work, "plain")
r = sh([grip, "run", os.path.join(repo, "inputs/examples/block_compress.yaml"),
        "--set", "scene.time.end=2e-4", "-o", plain])
r = sh([rep, plain])
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1,
      f"tire_rolling_report on a run without a rigid body: exit {r.returncode}, {r.stderr.strip()}")
study_dir = os.path.join(work, "step_study")
study_file = os.path.join(work, "step_study.yaml")
keys = {"scene.mesh.tire.cells_around": 24, "scene.mesh.tire.cells_across": 4,
        "scene.mesh.tire.cells_depth": 1, "scene.mesh.tire.cells_sidewall": 2,
        "scene.loads.inflation.amplitude.end": 0.002,
        "scene.rigid_bodies.rim.amplitude.start": 0.002,
        "scene.rigid_bodies.rim.amplitude.end": 0.012, "scene.time.end": 0.02,
        "scene.output.field_interval": 1.0}
with open(study_file, "w") as f:
    f.write("study:\n  scene: " + os.path.join(repo, "inputs/tire/free_rolling.yaml") +
            "\n  sweep:\n")
    for k, v in keys.items():
        f.write(f"    {k}: [{v}, {v}, {v}]\n")
    f.write("    scene.time.mass_scaling_dt: [5.0e-6, 0.0, 0.0]\n"
            "    scene.time.dt_safety: [0.9, 0.9, 0.6]\n"
            "  quantity: {column: spin_rate_rim, at: mean, from: 0.012}\n"
            f"  output: {study_dir}\n")
r = sh([grip, "study", study_file])
check(r.returncode == 0, f"tiny step study: exit {r.returncode} {r.stderr[-200:]}")
png = os.path.join(work, "step.png")
r = sh([os.path.join(repo, "scripts", "docs", "tire_step_study"), study_dir, "--from", "0.012",
        "-o", png])
check(r.returncode == 0, f"tire_step_study: exit {r.returncode} {r.stderr[-200:]}")
check(os.path.isfile(png) and os.path.getsize(png) > 1000, "tire_step_study: PNG written")
table = [l for l in r.stdout.splitlines() if l.startswith("| dt_safety")]
check(len(table) == 3, f"tire_step_study: a row per run ({len(table)})")
check("reference: dt_safety 0.6" in r.stdout, "tire_step_study: the reference is dt_safety 0.6")
added = [re.search(r"\| ([0-9.e+-]+)( \(([0-9.]+) %\))? \| 0\.3", l) for l in table]
check(len(table) == 3 and all(added) and float(added[0].group(1)) > 0 and added[0].group(3)
      and all(float(m.group(1)) == 0 for m in added[1:]),
      "tire_step_study: added mass (with its share) only in the mass-scaled row")
r = sh([os.path.join(repo, "scripts", "docs", "tire_step_study"), plain])
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1,
      f"tire_step_study on a run that is not a study: exit {r.returncode}, {r.stderr.strip()}")
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
