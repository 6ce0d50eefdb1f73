#!/usr/bin/python3
"""scripts/tire_footprint and scripts/tire_rolling_report as a user runs them, from another
directory, on coarse versions of inputs/tire/static_smooth.yaml and free_rolling.yaml (24
sectors, 4 cells across, shortened ramps: a few seconds each):
  - tire_footprint: exit 0, footprint.png written (and with --vmax and -o), the printed
    footprint width at most the tread width (0.18 m plus a node spacing), contact area PCAM <=
    nodal (the PCAM area leaves out the side faces), the normal force within 30 % of 3871 N
    (the coarse tire is still settling); --vmax 0: exit 2;
    --json writes the same figures; a directory without fields.h5: exit 2, one line on stderr;
  - tire_rolling_report: exit 0, R_e = V / Omega between 0.29 and 0.33 m (the loaded radius
    is about 0.30 m, the free radius 0.317 m), a finite rolling resistance coefficient; a run
    without a rigid body: exit 2, one line;
  - scripts/docs/tire_step_study on a tiny `grip study` of the coarse rolling tire (20 ms;
    runs: mass_scaling_dt 5 us (the coarse tire runs at 3.6 us without it), dt_safety 0.9 and
    0.6): exit 0, the PNG written, a table row per run, the reference the dt_safety 0.6 run, an
    added mass only in the mass-scaled row and as a share of the mesh's mass; a directory that
    is not a study: exit 2, one line.
  - tire_study and tire_maps (below);
  - tire_thermal on the coarse cornering tire with the thermal model, tire_brush_check on the
    coarse rigid-carcass tire (below).
Usage: test_tire_scripts.py GRIP_EXECUTABLE WORK_DIR
Prints one line per check and 'N passed, M failed'; exits 1 on a failure."""
import json, math, os, re, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_harness import REPO, Harness  # noqa: E402

grip, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
repo = REPO
h = Harness(work, timeout=300)
check, sh, elsewhere = h.check, h.sh, h.elsewhere


coarse = ["--set", "scene.mesh.tire.cells_around=24", "--set", "scene.mesh.tire.cells_across=4",
          "--set", "scene.mesh.tire.cells_depth=1", "--set", "scene.mesh.tire.cells_sidewall=2"]
# the ribs scenes (4 grooves of 1 cell) need 9 cells across
coarse_ribs = [k.replace("cells_across=4", "cells_across=9") for k in coarse]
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
    # the printed figures have 6 significant digits (%g): within half a unit of the 6th
    check(abs(j["width"] - width) <= 1e-5 * width, "--json writes the printed figures")
except (KeyError, ValueError, FileNotFoundError) as e:
    check(False, f"tire_footprint output parsed: {e}")
r = sh([fp, static, "--vmax", "50", "-o", "clipped.png"])
check(r.returncode == 0 and os.path.getsize(os.path.join(elsewhere, "clipped.png")) > 1000,
      f"tire_footprint --vmax 50 -o clipped.png: exit {r.returncode}")
r = sh([fp, static, "--frame", "99"])
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1,
      f"tire_footprint --frame 99 (out of range): exit {r.returncode}, {r.stderr.strip()}")
r = sh([fp, static, "--vmax", "0"])
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1,
      f"tire_footprint --vmax 0: exit {r.returncode}, {r.stderr.strip()}")
r = sh([fp, elsewhere])
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1,
      f"tire_footprint on a directory without fields.h5: exit {r.returncode}, {r.stderr.strip()}")

# the load ramps of the short coarse runs: the rim's load over 2-12 ms (after inflation)
rim_ramp = ["--set", "scene.rigid_bodies.rim.amplitude.start=0.002",
            "--set", "scene.rigid_bodies.rim.amplitude.end=0.012"]
coarse_ramps = ["--set", "scene.loads.inflation.amplitude.end=0.002", *rim_ramp]
roll = os.path.join(work, "roll")
r = sh([grip, "run", os.path.join(repo, "inputs/tire/free_rolling.yaml"), *coarse, *coarse_ramps,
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
# scripts/tire_study on the coarse smooth tire, short holds (20 ms free rolling, 12 ms holds at
# 0 and 2 deg, 0 and 5 % slip) and the maps over one revolution: exit 0; the ISO 8855 signs
# (a positive slip angle pulls the tire to -y: Fy < 0 at 2 deg; braking lowers Fx: at 5 % it
# is more than 100 N below its value at 0 %, measured 652 N: the coarse tire is not yet steady
# after 20 ms, so its Fx at 0 % is not 0, and with 6 ms holds the drop was 87-127 N, moved by
# round-off; the spin 5 % below Omega0); report.md and the PNGs written; the energy maps' integral equals the
# history's dissipation in the window within 1 % (measured 2e-5); --reuse; a bad pattern: exit 2.
st = os.path.join(work, "study")
study = os.path.join(repo, "scripts", "tire_study")
coarse_study = coarse + coarse_ramps
r = sh([study, "--patterns", "smooth", "--areas", "pcam", "--angles", "0,2", "--slips", "0,5",
        "--warmup", "0.02", "--hold", "0.012", "--window", "0.006", "--ramp", "0.001",
        "--settle", "0.003", "--maps", "--grip", grip, "--out", st, *coarse_study])
check(r.returncode == 0, f"tire_study: exit {r.returncode} {r.stderr[-300:]}")
try:
    res = json.load(open(os.path.join(st, "results.json")))["smooth/pcam"]
    c, b = res["cornering"], res["braking"]
    check([h["angle"] for h in c] == [0, 2] and [h["slip"] for h in b] == [0, 5],
          "a hold per angle and per slip ratio")
    check(c[1]["Fy"] < -100, f"Fy at 2 deg {c[1]['Fy']:.0f} N < 0 (ISO 8855)")
    check(b[1]["Fx"] < b[0]["Fx"] - 100,
          f"Fx at 5 % slip {b[1]['Fx']:.0f} N below Fx at 0 % {b[0]['Fx']:.0f} N (braking)")
    check(abs(b[1]["spin"] / res["omega0"] - 0.95) < 0.002,
          f"spin at 5 % slip {b[1]['spin']:.4f} = 0.95 Omega0 ({res['omega0']:.4f})")
    for kind in ("cornering", "braking"):
        m = res["maps"][kind]
        check(abs(m["energy_map_integral_J"] / m["history_dissipation_J"] - 1) < 0.01,
              f"{kind} map integral {m['energy_map_integral_J']:.5g} J = history "
              f"{m['history_dissipation_J']:.5g} J")
        check(os.path.getsize(os.path.join(st, f"tire_map_smooth_{kind}.png")) > 1000,
              f"tire_map_smooth_{kind}.png written")
    for f in ("report.md", "tire_study_fy.png", "tire_study_mz.png", "tire_study_fx.png"):
        check(os.path.getsize(os.path.join(st, f)) > 500, f"{f} written")
except (KeyError, IndexError, ValueError, FileNotFoundError) as e:
    check(False, f"tire_study results parsed: {e}")
# results.json is strict JSON (no NaN: a hold's error over one pitch is null)
txt = open(os.path.join(st, "results.json")).read() if os.path.isfile(
    os.path.join(st, "results.json")) else ""
check("NaN" not in txt and "Infinity" not in txt, "results.json without NaN or Infinity")
# scripts/plot_tire draws the study's curves again, from another directory; refuses a run
# directory without results.json
pt = os.path.join(repo, "scripts", "plot_tire")
r = sh([pt, st, "-o", os.path.join(work, "curves")])
check(r.returncode == 0 and all(
    os.path.isfile(os.path.join(work, "curves", f"tire_curves_{k}.png")) and
    os.path.getsize(os.path.join(work, "curves", f"tire_curves_{k}.png")) > 500
    for k in ("fy", "mz", "fx")), f"plot_tire: exit {r.returncode}, three PNGs {r.stderr[-200:]}")
r = sh([pt, work])
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1,
      f"plot_tire on a directory without results.json: exit {r.returncode}, {r.stderr.strip()}")
# --reuse goes on from the free-rolling checkpoint: not run again, its recorded wall time kept
wt_path = os.path.join(st, "wall_times.json")
wt0 = json.load(open(wt_path))["smooth/pcam"] if os.path.isfile(wt_path) else {}
r = sh([study, "--patterns", "smooth", "--areas", "pcam", "--angles", "2", "--slips", "",
        "--warmup", "0.02", "--hold", "0.006", "--window", "0.003", "--ramp", "0.001",
        "--reuse", "--grip", grip, "--out", st, *coarse_study])
wt1 = json.load(open(wt_path))["smooth/pcam"] if os.path.isfile(wt_path) else {}
check(r.returncode == 0 and "free rolling reused" in r.stdout and wt0.get("free", 0) > 0 and
      wt1.get("free") == wt0.get("free") and wt1.get("cornering", 0) > 0,
      f"tire_study --reuse: exit {r.returncode}, the free run reused, its wall time kept "
      f"({wt0.get('free')} -> {wt1.get('free')} s)")
r = sh([study, "--patterns", "slick", "--out", st])
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1,
      f"tire_study --patterns slick: exit {r.returncode}, {r.stderr.strip()}")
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
# scripts/tire_thermal on the coarse tire (30 ms: the slip angle 6 deg from 12 ms): exit 0; the
# thermal run heats the contact (mean contact temperature above T0; measured 3.0 K), the
# isothermal one has no thermal model; both pull the tire to -y (Fy < 0); the thermal model's time and CVODE's
# statistics (the columns solver of the scene) reported; the PNGs and report.md written; a
# window of 0 and an output directory without runs: exit 2, one line each.
tt = os.path.join(work, "thermal")
thermal_keys = coarse_ribs + coarse_ramps + [
    "--set", "scene.rigid_surfaces.road.slip_angle.amplitude.times=[0.010, 0.012]",
    "--set", "scene.time.end=0.03", "--set", "scene.output.field_interval=0.03"]
r = sh([os.path.join(repo, "scripts", "tire_thermal"), "--grip", grip, "--out", tt,
        "--window", "0.01", *thermal_keys])
check(r.returncode == 0, f"tire_thermal: exit {r.returncode} {r.stderr[-300:]}")
try:
    res = json.load(open(os.path.join(tt, "results.json")))["runs"]
    th, iso = res["thermal"], res["isothermal"]
    check(th["mean_contact_T_K"] > th["T0_K"] + 1e-3,
          f"thermal run: mean contact T - T0 = {th['mean_contact_T_K'] - th['T0_K']:.4f} K > 0")
    check("mean_contact_T_K" not in iso and "cvode" not in iso,
          "isothermal run: no thermal model, no temperature reported")
    check(th["Fy_N"] < 0 and iso["Fy_N"] < 0,
          f"Fy < 0 at 6 deg: {th['Fy_N']:.0f} N (thermal), {iso['Fy_N']:.0f} N (isothermal)")
    check(th["thermal_s"] > 0 and iso["thermal_s"] == 0,
          f"thermal time {th['thermal_s']:.2f} s, none in the isothermal run")
    check(th["cvode"]["linear_solver"] == "columns" and th["cvode"]["cvode_steps"] > 0,
          f"CVODE statistics: {th['cvode']['linear_solver']}, {th['cvode']['cvode_steps']} steps")
    for f in ("report.md", "tire_thermal_history.png", "tire_thermal_map.png"):
        check(os.path.getsize(os.path.join(tt, f)) > 500, f"tire_thermal: {f} written")
except (KeyError, ValueError, FileNotFoundError) as e:
    check(False, f"tire_thermal results parsed: {e}")
r = sh([os.path.join(repo, "scripts", "tire_thermal"), "--window", "0", "--out", tt])
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1,
      f"tire_thermal --window 0: exit {r.returncode}, {r.stderr.strip()}")
r = sh([os.path.join(repo, "scripts", "tire_thermal"), "--report-only", "--out",
        os.path.join(work, "no_runs")])
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1,
      f"tire_thermal --report-only without runs: exit {r.returncode}, {r.stderr.strip()}")
# scripts/tire_brush_check on the coarse rigid-carcass tire (72 cells around, so that 2-3 node
# rows are in contact; 20 ms of rolling, then 0 and 1 deg held 10 ms each): exit 0; a positive
# FE and brush cornering stiffness, the spread-only brush stiffness below the full one (a is one node spacing shorter); a 1-deg hold with FE/brush
# finite; --json written; a run that is not a tire: exit 2, one line.
rc = os.path.join(work, "rigid")
r = sh([grip, "run", os.path.join(repo, "inputs/tire/cornering_rigid_carcass.yaml"),
        *[k.replace("cells_around=24", "cells_around=72") for k in coarse_ribs], *rim_ramp,
        "--set", "scene.rigid_surfaces.road.slip_angle.amplitude.times=[0.02, 0.022, 0.03, 0.032]",
        "--set", "scene.rigid_surfaces.road.slip_angle.amplitude.values=[0, 0, 0, 1]",
        "--set", "scene.time.end=0.04", "--set", "scene.output.field_interval=0.005", "-o", rc])
check(r.returncode == 0, f"coarse rigid-carcass tire: exit {r.returncode} {r.stderr[-200:]}")
bc = os.path.join(repo, "scripts", "tire_brush_check")
r = sh([bc, rc, "--angles", "0,1", "--hold", "0.01", "--window", "0.005", "--warmup", "0.02",
        "--json", "brush.json"])
check(r.returncode == 0, f"tire_brush_check: exit {r.returncode} {r.stderr[-200:]}")
try:
    j = json.load(open(os.path.join(elsewhere, "brush.json")))
    cb, cs, cf = (j["cornering_stiffness_brush_N_per_deg"],
                  j["cornering_stiffness_brush_spread_only_N_per_deg"],
                  j["cornering_stiffness_fe_N_per_deg"])
    check(cb > 0 and cf > 0, f"cornering stiffness brush {cb:.0f}, FE {cf:.0f} N/deg > 0")
    check(0 < cs < cb, f"spread-only brush stiffness {cs:.0f} < {cb:.0f} N/deg")
    h1 = [h for h in j["holds"] if h["angle"] == 1]
    check(len(h1) == 1 and h1[0]["ratio"] == h1[0]["ratio"] and h1[0]["ratio"] > 0,
          f"FE/brush at 1 deg {h1[0]['ratio'] if h1 else 'missing'}")
except (KeyError, ValueError, FileNotFoundError) as e:
    check(False, f"tire_brush_check json parsed: {e}")
# with a lateral stiffness: a_K = K (G'/G0) / (2 c_p) and C = 2 c_p a_K^2 from the json's own
# G', c_p (G0 = 2 C10 of the scene's tread rubber, 0.8 MPa); a bad stiffness: exit 2, one line
r = sh([bc, rc, "--angles", "0,1", "--hold", "0.01", "--window", "0.005", "--warmup", "0.02",
        "--lateral-stiffness", "5e5", "--json", "brush_k.json"])
check(r.returncode == 0, f"tire_brush_check --lateral-stiffness: exit {r.returncode} {r.stderr[-200:]}")
try:
    j = json.load(open(os.path.join(elsewhere, "brush_k.json")))
    aK = 5e5 * j["storage_modulus"] / 1.6e6 / (2 * j["c_p"])
    CK = 2 * j["c_p"] * aK ** 2 * math.pi / 180
    check(abs(j["footprint_half_length_from_lateral_stiffness"] / aK - 1) < 1e-9 and
          abs(j["cornering_stiffness_brush_from_lateral_stiffness_N_per_deg"] / CK - 1) < 1e-9,
          f"a from K {aK * 1e3:.2f} mm, brush {CK:.0f} N/deg")
    h1 = [h for h in j["holds"] if h["angle"] == 1]
    check(len(h1) == 1 and abs(h1[0]["ratio_K"] * h1[0]["Fy_brush_K"] / h1[0]["Fy_fe"] - 1) < 1e-9,
          "FE/brush with a from K at 1 deg")
except (KeyError, ValueError, FileNotFoundError) as e:
    check(False, f"tire_brush_check --lateral-stiffness json parsed: {e}")
r = sh([bc, rc, "--angles", "0,1", "--lateral-stiffness", "-1"])
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1,
      f"tire_brush_check --lateral-stiffness -1: exit {r.returncode}, {r.stderr.strip()}")
r = sh([bc, plain])
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1,
      f"tire_brush_check on a run that is not a tire: exit {r.returncode}, {r.stderr.strip()}")
h.finish()
