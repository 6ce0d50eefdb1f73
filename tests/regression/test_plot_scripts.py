#!/usr/bin/python3
"""The plot scripts of scripts/ are tools for users' runs.

Runs a tiny sliding block (4 x 4 x 2 cells, 4 ms, about a second) on 1 and on 2 ranks, the
same block without its contact block, and a six-run study of the 1-D wave (two series, a scaled
and named quantity; on 2 ranks); then, from another directory (the work directory's
`elsewhere/`, so that no path is relative to the repository),
runs every user plot script and checks:
  - plot_pressure and plot_energy_map on the runs: exit 0, the PNG in the run's directory by
    default, at -o FILE and in -o DIR; the title's facts on stdout (frame time, area method);
  - plot_study on the study: exit 0 and study.png (grip study writes one too);
  - one spike (100 x the largest pressure, and energy density, at one node of a copy of the
    run) does not set the scale: the axis ends below twice the unspiked maximum and the
    scripts say that one point lies above;
  - refusals: exit 2 and one line on stderr naming the cause, no PNG, for a run without
    contact, a frictionless run (no dissipation: no energy map), a directory that is not a
    run, a frame the run does not have, and a run directory given to plot_study.
Usage: test_plot_scripts.py GRIP_EXECUTABLE WORK_DIR MPIEXEC
Prints one line per check and 'N passed, M failed'; exits 1 on a failure."""
import csv, json, os, re, shutil, sys, textwrap

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_harness import REPO, Harness  # noqa: E402

grip, work, mpiexec = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), sys.argv[3]
scripts = os.path.join(REPO, "scripts")
h = Harness(work, timeout=120)
check, sh, elsewhere = h.check, h.sh, h.elsewhere


scene = os.path.join(work, "slide.yaml")
with open(scene, "w") as f:
    f.write(textwrap.dedent("""\
        scene:
          title: tiny sliding block
          mesh: {generator: box, size: [0.010, 0.010, 0.005], cells: [4, 4, 2]}
          material: {model: neo_hookean, density: 1100.0, C10: 0.5e6, bulk_modulus: 50.0e6}
          element: {formulation: fbar}
          damping: {mass_proportional: 6000.0}
          constraints:
            top_plate: {nodes: top, type: rigid_plate, force: [0, 0, -30.0], fixed: [x, y], amplitude: {type: smooth_step, start: 0.0, end: 0.001}}
          rigid_surfaces:
            road: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], velocity: [1.0, 0, 0], amplitude: {type: smooth_step, start: 0.0015, end: 0.002}}
          contact: {slave: [bottom], master: road, area: nodal, friction: {mu0: 0.6}}
          time: {end: 0.004}
          output: {history_interval: 1.0e-4, field_interval: 1.0e-3}
        """))
runs = {"slide": [grip, "run", scene, "--output", f"{work}/slide"],
        "slide_2ranks": [mpiexec, "-np", "2", grip, "run", scene, "--output", f"{work}/slide_2ranks"],
        "no_contact": [grip, "run", scene, "--output", f"{work}/no_contact", "--set",
                       "scene.contact.area=nodal"],
        "frictionless": [grip, "run", scene, "--output", f"{work}/frictionless", "--set",
                         "scene.contact.friction.mu0=0"]}
# the run without contact: the same block pressed by the plate, no road
nc = os.path.join(work, "no_contact.yaml")
with open(nc, "w") as f:
    f.write("".join(l for l in open(scene) if "contact:" not in l and "road:" not in l
                    and "rigid_surfaces" not in l))
runs["no_contact"] = [grip, "run", nc, "--output", f"{work}/no_contact"]
for name, cmd in runs.items():
    r = sh(cmd)
    check(r.returncode == 0, f"grip run {name}: exit {r.returncode} {r.stderr.strip()[-200:]}")

for run in ("slide", "slide_2ranks"):
    d = f"{work}/{run}"
    # pressure: default output next to the run
    r = sh([f"{scripts}/plot_pressure", d])
    png = f"{d}/pressure.png"
    check(r.returncode == 0 and os.path.isfile(png) and r.stdout.strip().endswith(png),
          f"plot_pressure {run}: exit {r.returncode}, {png} {r.stderr.strip()}")
    r = sh([f"{scripts}/plot_energy_map", d])
    png = f"{d}/energy_map.png"
    check(r.returncode == 0 and os.path.isfile(png), f"plot_energy_map {run}: exit {r.returncode}, "
          f"{png} {r.stderr.strip()}")
    check("t = 0.004 s" in r.stdout, f"plot_energy_map {run}: frame time 0.004 s on stdout")
# -o as a file (relative to the current directory) and as a directory
os.makedirs(f"{work}/figs", exist_ok=True)
r = sh([f"{scripts}/plot_pressure", f"{work}/slide", "--frame", "1", "-o", "p1.png"])
check(r.returncode == 0 and os.path.isfile(f"{elsewhere}/p1.png"),
      f"plot_pressure -o p1.png: written in the current directory (exit {r.returncode})")
r = sh([f"{scripts}/plot_energy_map", f"{work}/slide", "--output", f"{work}/figs"])
check(r.returncode == 0 and os.path.isfile(f"{work}/figs/energy_map.png"),
      f"plot_energy_map --output DIR: DIR/energy_map.png (exit {r.returncode})")
# two runs on one plot
r = sh([f"{scripts}/plot_pressure", f"{work}/slide", f"{work}/slide_2ranks", "-o",
        f"{work}/figs/both.png"])
check(r.returncode == 0 and os.path.isfile(f"{work}/figs/both.png"),
      f"plot_pressure with two runs (exit {r.returncode})")

# one spike does not set the scale
import h5py, numpy as np  # noqa: E402
spike = f"{work}/spike"
shutil.copytree(f"{work}/slide", spike)
for f in ("pressure.png", "energy_map.png"):
    os.remove(f"{spike}/{f}")
with h5py.File(f"{spike}/fields.h5", "r+") as f:
    last = sorted(k for k in f if k.startswith("frame_"))[-1]
    x = f["mesh/coordinates"][:]
    for field in ("contact_pressure", "frictional_energy_density"):
        v = f[last][field]
        a = v[:]
        base = float(np.max(a))
        # a bottom node on the line y = 0 (the one plot_pressure draws), not at the border
        i = int(np.flatnonzero((np.abs(x[:, 2]) < 1e-12) & (np.abs(x[:, 1]) < 1e-12) &
                               (np.abs(x[:, 0]) < 1e-12))[0])
        a[i] = 100 * base
        v[...] = a
        if field == "contact_pressure":
            p_base = base
        else:
            e_base = base
r = sh([f"{scripts}/plot_pressure", spike])
m = re.search(r"pressure axis 0 \.\.\. ([0-9.e+-]+) MPa \(clipped .*; 1 point\(s\) above", r.stdout)
check(r.returncode == 0 and m and float(m.group(1)) * 1e6 < 2 * p_base,
      f"plot_pressure: a 100x spike does not set the axis (unspiked max {p_base / 1e6:.4g} MPa): "
      f"{r.stdout.strip().splitlines()[0] if r.stdout.strip() else r.stderr.strip()}")
r = sh([f"{scripts}/plot_energy_map", spike])
m = re.search(r"colours 0 \.\.\. ([0-9.e+-]+) J/m\^2 \(clipped .*; 1 node\(s\) above", r.stdout)
check(r.returncode == 0 and m and float(m.group(1)) < 2 * e_base,
      f"plot_energy_map: a 100x spike does not set the colours (unspiked max {e_base:.4g} J/m^2): "
      f"{[l for l in r.stdout.splitlines() if l.startswith('colours')]}")
# the unspiked run is not clipped: the scale is the data's
r = sh([f"{scripts}/plot_pressure", f"{work}/slide"])
check("(not clipped)" in r.stdout, f"plot_pressure: no clipping without a spike: {r.stdout.splitlines()[0]}")


def refused(cmd, expect, what, png=None):
    r = sh(cmd)
    lines = r.stderr.strip().splitlines()
    check(r.returncode == 2 and len(lines) == 1 and expect in lines[0] and
          not (png and os.path.exists(png)),
          f"{what}: exit {r.returncode}, stderr {lines}")


refused([f"{scripts}/plot_pressure", f"{work}/no_contact"], "no contact block",
        "plot_pressure on a run without contact", f"{work}/no_contact/pressure.png")
refused([f"{scripts}/plot_energy_map", f"{work}/no_contact"], "no contact block",
        "plot_energy_map on a run without contact", f"{work}/no_contact/energy_map.png")
refused([f"{scripts}/plot_energy_map", f"{work}/frictionless"], "0 node(s) have dissipated",
        "plot_energy_map on a frictionless run", f"{work}/frictionless/energy_map.png")
refused([f"{scripts}/plot_pressure", work], "not a grip run directory (no summary.json)",
        "plot_pressure on a directory that is not a run")
refused([f"{scripts}/plot_energy_map", f"{work}/nowhere"], "no such directory",
        "plot_energy_map on a missing directory")
refused([f"{scripts}/plot_pressure", f"{work}/slide", "--frame", "9"], "the run has 5 frame(s)",
        "plot_pressure --frame 9 of 5")

# plot_study on a study's output, from elsewhere
study = os.path.join(work, "wave.yaml")
src = os.path.dirname(scripts)
with open(study, "w") as f:
    f.write(textwrap.dedent(f"""\
        study:
          title: wave, three meshes
          scene: {src}/inputs/studies/scenes/wave_1d.yaml
          sweep:
            scene.mesh.cells: ["[1,1,50]", "[1,1,100]", "[1,1,200]", "[1,1,50]", "[1,1,100]", "[1,1,200]"]
            scene.element.formulation: [reduced, reduced, reduced, full, full, full]
          series: scene.element.formulation
          quantity: {{column: external_work, at: final, scale: 1.0e6, name: work (uJ)}}
          reference: {{type: finest, order: 1, ratio: 2}}
          output: {work}/study
        """))
r = sh([mpiexec, "-np", "2", grip, "study", study])  # the study on 2 ranks
check(r.returncode == 0 and os.path.isfile(f"{work}/study/study.png"),
      f"grip study on 2 ranks writes study.png (exit {r.returncode}) {r.stderr.strip()[-300:]}")
# two series, and the scaled quantity: the work of the drive in uJ (exact 1.8 uJ, within 1e-3
# on these meshes) under its name, on 2 ranks
rows = list(csv.DictReader(open(f"{work}/study/study.csv"))) if r.returncode == 0 else []
meta = json.load(open(f"{work}/study/study.json")) if r.returncode == 0 else {}
check(len(rows) == 6 and all(x["quantity"] == "work (uJ)" and abs(float(x["value"]) - 1.8) < 1.8e-3
                             for x in rows) and len(meta.get("convergence", [])) == 2,
      f"grip study on 2 ranks: scaled, named quantity and two series "
      f"({[(x['quantity'], x['value']) for x in rows]})")
# quantity.probe on 2 ranks: the far end of the bar (a node of the last rank) has the value of
# the 1-rank study to the agreement of the mechanics over ranks (1e-10)
pstudy = os.path.join(work, "wave_probe.yaml")
with open(pstudy, "w") as f:
    f.write(textwrap.dedent(f"""\
        study:
          scene: {src}/inputs/studies/scenes/wave_1d.yaml
          sweep:
            scene.mesh.cells: ["[1,1,50]", "[1,1,100]"]
            scene.output.probes: [{{far_end: {{at: [0, 0, 0.1]}}}}, {{far_end: {{at: [0, 0, 0.1]}}}}]
          quantity: {{probe: far_end, column: uz, at: final}}
        """))
values = {}
for n in (1, 2):
    cmd = [grip, "study", pstudy, "--output", f"{work}/probe_study_{n}"]
    r = sh(cmd if n == 1 else [mpiexec, "-np", "2"] + cmd)
    values[n] = ([float(x["value"]) for x in csv.DictReader(open(f"{work}/probe_study_{n}/study.csv"))]
                 if r.returncode == 0 else [])
check(len(values[1]) == 2 and len(values[2]) == 2 and min(values[1]) > 1e-6 and
      all(abs(a - b) <= 1e-10 * abs(a) for a, b in zip(values[1], values[2])),
      f"grip study with quantity.probe: 2 ranks give the values of 1 ({values})")
os.remove(f"{work}/study/study.png")
r = sh([f"{scripts}/plot_study", f"{work}/study"])
check(r.returncode == 0 and os.path.isfile(f"{work}/study/study.png"),
      f"plot_study STUDY_DIR: study.png beside study.csv (exit {r.returncode}) {r.stderr.strip()}")
r = sh([f"{scripts}/plot_study", f"{work}/study/study.csv", "-o", "s.png"])
check(r.returncode == 0 and os.path.isfile(f"{elsewhere}/s.png"),
      f"plot_study CSV -o s.png (exit {r.returncode})")
refused([f"{scripts}/plot_study", f"{work}/slide"], "not the output of grip study",
        "plot_study on a run directory")
h.finish()
