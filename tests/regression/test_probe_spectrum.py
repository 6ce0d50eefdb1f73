#!/usr/bin/python3
"""scripts/probe_spectrum as a user runs it, from another directory:
  - on a synthetic probes.csv with grip's columns: a node in contact for 6 ms whose vy is a
    2 m/s tone at 880 Hz on a quadratic trend, sampled every 20 us with rows up to 2.5 us late
    (history rows at the first step past each multiple), lifting off for one row in the
    middle of its passage; a second node never in contact. The printed peak is within one
    padded FFT bin (50 kHz / 4096 = 12.2 Hz: the peak is read at a bin) of 880 Hz, the RMS of
    the detrended column within 5 % of 2 / sqrt(2) (the trend fit takes a little of a tone of
    5 periods), the duration 6 ms to a row, the node never in contact left out, and with
    --whole both nodes reported; --json writes the same figures, -o a PNG;
  - on real runs (inputs/examples/block_slide.yaml shortened, a probe at a bottom corner, on 1
    and 2 ranks): exit 0, the rows in contact those of probes.csv, the same peak on 1 and 2
    ranks;
  - refusals with exit 2 and one line on stderr: a directory without probes.csv, an unknown
    --column, no node with --min-rows rows, a gap in the rows.
Usage: test_probe_spectrum.py GRIP_EXECUTABLE WORK_DIR MPIEXEC
Prints one line per check and 'N passed, M failed'; exits 1 on a failure."""
import csv, json, math, os, random, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_harness import REPO, Harness  # noqa: E402

grip, work, mpiexec = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), sys.argv[3]
repo = REPO
script = os.path.join(repo, "scripts", "probe_spectrum")
h = Harness(work)
check, sh, elsewhere = h.check, h.sh, h.elsewhere


def table(stdout):
    """Rows of the printed table: probe -> dict of its columns."""
    out = {}
    for line in stdout.splitlines()[1:]:
        f = line.split()
        if len(f) == 7:
            out[f[0]] = {"node": int(f[1]), "rows": int(f[2]), "T_ms": float(f[3]),
                         "res": float(f[4]), "peak": float(f[5]), "rms": float(f[6])}
    return out


# --- synthetic probes.csv
cols = ["time", "probe", "node", "ux", "uy", "uz", "vx", "vy", "vz", "contact_pressure",
        "slip_rate", "surface_temperature"]
syn = os.path.join(work, "synthetic")
os.makedirs(syn)
rng = random.Random(7)
f0, amp, row_step = 880.0, 2.0, 20e-6
with open(os.path.join(syn, "probes.csv"), "w", newline="") as fh:
    w = csv.writer(fh)
    w.writerow(cols)
    for k in range(1000):  # 20 ms of rows
        t = k * row_step + rng.uniform(0.0, 2.5e-6)
        on = 0.005 <= t < 0.011 and k != 400
        vy = (amp * math.sin(2 * math.pi * f0 * t) + 3.0 + 200.0 * (t - 0.008)
              - 4e4 * (t - 0.008) ** 2) if 0.005 <= t < 0.011 else 0.0
        for probe, node, c in (("crown", 12, on), ("side", 40, False)):
            row = {"time": f"{t:.17g}", "probe": probe, "node": node, "ux": 0, "uy": 0, "uz": 0,
                   "vx": 0, "vy": vy if probe == "crown" else 0.5 * math.sin(2e3 * t), "vz": 0,
                   "contact_pressure": 1e6 if c else 0.0, "slip_rate": 0, "surface_temperature": 293.15}
            w.writerow([row[c2] for c2 in cols])
r = sh([script, syn, "--json", "s.json", "-o", "s.png"])
check(r.returncode == 0, f"synthetic: exit {r.returncode} {r.stderr.strip()[-200:]}")
t = table(r.stdout)
c = t.get("crown", {})
check("side" not in t, "the node never in contact is left out")
check(abs(c.get("peak", 0) - f0) <= 50e3 / 4096,
      f"synthetic peak {c.get('peak')} Hz within one padded bin (12.2 Hz) of 880 Hz")
check(abs(c.get("rms", 0) - amp / math.sqrt(2)) <= 0.05 * amp / math.sqrt(2),
      f"synthetic RMS {c.get('rms')} within 5 % of {amp / math.sqrt(2):.4f}")
check(abs(c.get("T_ms", 0) - 6.0) <= 0.021, f"the passage lasts {c.get('T_ms')} ms (6 ms to a row), "
      "bridged over the one row out of contact")
js = os.path.join(elsewhere, "s.json")
ok = os.path.isfile(js) and abs(json.load(open(js))[0]["peak_hz"] - c.get("peak", -1)) < 0.05
check(ok, "--json holds the printed peak")
png = os.path.join(elsewhere, "s.png")
check(os.path.isfile(png) and os.path.getsize(png) > 1000, "-o writes the PNG")
r = sh([script, syn, "--whole"])
check(r.returncode == 0 and set(table(r.stdout)) == {"crown", "side"},
      f"--whole reports both nodes (exit {r.returncode})")
r = sh([script, syn, "--bridge", "0"])
check(r.returncode == 0 and abs(table(r.stdout).get("crown", {}).get("T_ms", 0) - 6.0) > 2.0,
      "--bridge 0 splits the passage at the row out of contact")

# --- refusals
for what, cmd in (("no probes.csv", [script, work]),
                  ("unknown column", [script, syn, "--column", "vq"]),
                  ("too few rows", [script, syn, "--min-rows", "100000"])):
    r = sh(cmd)
    check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and
          "probe_spectrum:" in r.stderr, f"{what}: exit {r.returncode}, one line: {r.stderr.strip()}")
gap = os.path.join(work, "gap")
os.makedirs(gap)
lines = open(os.path.join(syn, "probes.csv")).read().splitlines()
with open(os.path.join(gap, "probes.csv"), "w") as fh:  # rows 300-310 of each probe removed
    fh.write("\n".join([lines[0]] + [l for i, l in enumerate(lines[1:]) if not 600 <= i < 622]) + "\n")
r = sh([script, gap])
check(r.returncode == 2 and "apart" in r.stderr, f"a gap in the rows: exit {r.returncode} {r.stderr.strip()}")

# --- real runs, 1 and 2 ranks
scene = os.path.join(repo, "inputs", "examples", "block_slide.yaml")
sets = ["--set", "scene.time.end=0.004", "--set", "scene.output.history_interval=2e-5",
        "--set", "scene.output.field_interval=0", "--set", "scene.output.checkpoint_interval=0",
        "--set", "scene.output.probes.corner.at=[0,0,0]"]
peaks = []
for n in (1, 2):
    d = os.path.join(work, f"block{n}")
    cmd = [grip, "run", scene, "-o", d] + sets
    if n == 2:
        cmd = [mpiexec, "-n", "2"] + cmd
    r = sh(cmd)
    check(r.returncode == 0, f"block_slide with a probe on {n} rank(s): exit {r.returncode}")
    r = sh([script, d, "--column", "vz", "--min-rows", "16"])
    check(r.returncode == 0, f"probe_spectrum on the {n}-rank run: exit {r.returncode} {r.stderr.strip()}")
    tb = table(r.stdout).get("corner", {})
    rows = [x for x in csv.DictReader(open(os.path.join(d, "probes.csv")))]
    on = [float(x["time"]) for x in rows if float(x["contact_pressure"]) > 0]
    check(tb.get("rows", -1) == len(on) and len(on) > 16,
          f"{n} rank(s): {tb.get('rows')} rows in contact, probes.csv has {len(on)}")
    peaks.append(tb.get("peak"))
check(peaks[0] is not None and peaks[0] == peaks[1], f"the same peak on 1 and 2 ranks: {peaks}")

h.finish()
