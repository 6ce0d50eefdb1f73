#!/usr/bin/python3
"""scripts/plot_tire_pattern and the tire scenes as a user runs them, from another directory.

Runs inputs/tire/mesh_blocks.yaml made small with --set (16 sectors, 4 pitches: 960 elements,
3 steps) on 1 rank and on 2 ranks, then, from the work directory's `elsewhere/`:
  - plot_tire_pattern on each run: exit 0, tread_pattern.png in the run's directory, at -o FILE
    and in -o DIR, and the void ratio it prints from the mesh of fields.h5 equal to the pattern's
    (1 - (8/12)(3/4) = 0.5000 for 4 grooves of 1 cell in 12 and 1 lateral groove in 4 cells);
  - the same for lugs (16 sectors, 4 pitches of 4 cells, grooves of 2 cells at 10 deg):
    (10/12)(2/4) = 0.4167;
  - refusals: exit 2 with one line on stderr and no PNG for a run whose mesh is not a tire and
    for a directory that is not a run.
Usage: test_tire_plot.py GRIP_EXECUTABLE WORK_DIR MPIEXEC
Prints one line per check and 'N passed, M failed'; exits 1 on a failure."""
import os, re, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_harness import REPO, Harness  # noqa: E402

grip, work, mpiexec = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), sys.argv[3]
repo = REPO
script = os.path.join(repo, "scripts", "plot_tire_pattern")
h = Harness(work, timeout=120)
check, sh, elsewhere = h.check, h.sh, h.elsewhere


small = ["--set", "scene.mesh.tire.cells_around=16", "--set", "scene.mesh.pattern.pitches=4",
         "--set", "scene.time.end=1e-5"]
runs = {}
for ranks in (1, 2):
    d = os.path.join(work, f"blocks_{ranks}")
    cmd = [grip, "run", os.path.join(repo, "inputs/tire/mesh_blocks.yaml"), *small, "-o", d]
    r = sh(cmd if ranks == 1 else [mpiexec, "-np", "2", *cmd])
    check(r.returncode == 0, f"blocks scene on {ranks} rank(s): exit {r.returncode} {r.stderr[-200:]}")
    runs[f"blocks, {ranks} rank(s)"] = (d, 0.5)
d = os.path.join(work, "lugs")
r = sh([grip, "run", os.path.join(repo, "inputs/tire/mesh_lugs.yaml"), *small, "--set",
        "scene.mesh.pattern.lateral_groove_width=2", "--set", "scene.mesh.pattern.lug_angle=10",
        "-o", d])
check(r.returncode == 0, f"lugs scene: exit {r.returncode} {r.stderr[-200:]}")
runs["lugs"] = (d, 10 / 12 * 2 / 4)

for name, (d, void) in runs.items():
    r = sh([script, d])
    png = os.path.join(d, "tread_pattern.png")
    check(r.returncode == 0 and os.path.getsize(png) > 1000 if os.path.isfile(png) else False,
          f"{name}: tread_pattern.png in the run directory")
    m = re.search(r"void ratio ([0-9.]+)", r.stdout)
    check(m is not None and abs(float(m.group(1)) - void) < 5e-5,
          f"{name}: void ratio printed {m.group(1) if m else None}, expected {void:.4f}")
d = runs["blocks, 1 rank(s)"][0]
r = sh([script, d, "-o", "mine.png"])
check(r.returncode == 0 and os.path.isfile(os.path.join(elsewhere, "mine.png")), "-o FILE")
os.makedirs(os.path.join(elsewhere, "figs"))
r = sh([script, d, "-o", "figs"])
check(r.returncode == 0 and os.path.isfile(os.path.join(elsewhere, "figs", "tread_pattern.png")),
      "-o DIR")

# refusals
box = os.path.join(work, "box")
r = sh([grip, "run", os.path.join(repo, "inputs/examples/block_compress.yaml"), "--set",
        "scene.time.end=1e-4", "-o", box])
check(r.returncode == 0, "a box run")
r = sh([script, box])
check(r.returncode == 2 and "not a tire" in r.stderr and len(r.stderr.strip().splitlines()) == 1
      and not os.path.isfile(os.path.join(box, "tread_pattern.png")),
      f"a box run refused: exit {r.returncode}, {r.stderr.strip()}")
r = sh([script, elsewhere])
check(r.returncode == 2 and "not a grip run directory" in r.stderr,
      f"a directory that is not a run refused: exit {r.returncode}, {r.stderr.strip()}")
h.finish()
