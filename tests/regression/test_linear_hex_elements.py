#!/usr/bin/python3
"""scripts/linear_hex_elements as a user runs it, from another directory:
  - the bonded block on 4^3 cells: eas9, eas12 (Puso's enhanced modes) and asqbi give the same
    compliance to 1e-4 (the equivalence of docs/theory.md on boxes), and the element errors
    stated in docs/theory.md (asqbi -3.45 %, bbar -1.66 %, full -23.3 %, asmd -0.99 %, to
    0.05 %), and opf (one_point_fbar linearised) equals bbar to the printed digits;
  - the same block in grip (inputs/verification/bonded_block.yaml with a linear_elastic rubber of
    the same G and K and a pressure of 500 Pa, small enough that the geometric nonlinearity is
    below 1e-4): grip's assumed_strain, fbar and one_point_fbar give the script's asqbi, bbar
    and opf to 1e-3 (the
    dynamic run settles to KE/IE below 1e-6, which bounds the difference of a static answer);
  - the cantilever with the beam's clamp, 2 elements through the thickness: asqbi within 1 %
    of Timoshenko for nu = 0.3 and K/G = 1000, L/h = 4 and 10 (test_coarse_mesh_bending's
    figures: -0.44, -0.12, -0.46, -0.16 %), asmd 6-10 % too flexible (docs/theory.md: 7-9 %);
  - refusals with exit 2 and one line on stderr: an unknown element, odd cells, a bad case.
Usage: test_linear_hex_elements.py GRIP_EXECUTABLE WORK_DIR
Prints one line per check and 'N passed, M failed'; exits 1 on a failure."""
import json, os, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_harness import REPO, Harness  # noqa: E402

grip, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
script = os.path.join(REPO, "scripts", "linear_hex_elements")
hn = Harness(work, timeout=120)
check = hn.check

# --- the block, 4^3
r = hn.sh([script, "block", "--cells", "4"])
check(r.returncode == 0, f"block: exit 0 (got {r.returncode}: {r.stderr.strip()[:200]})")
uc, err = {}, {}
for line in r.stdout.splitlines()[1:]:
    f = line.split()
    if len(f) == 4:
        uc[f[0]], err[f[0]] = float(f[2]), float(f[3])
check(set(uc) == {"full", "bbar", "eas9", "eas12", "asqbi", "asmd", "opf"},
      f"block: all seven elements ({sorted(uc)})")
if len(uc) == 7:
    d = abs(uc["opf"] / uc["bbar"] - 1)
    check(d < 1e-6, f"block: opf (one_point_fbar linearised) = bbar to 1e-6 (printed digits: {d:.1e})")
    for k in ("eas9", "eas12"):
        d = abs(uc[k] / uc["asqbi"] - 1)
        check(d < 1e-4, f"block: {k} = asqbi to 1e-4 (difference {d:.2e})")
    for k, e in (("asqbi", -0.0345), ("bbar", -0.0166), ("full", -0.2327), ("asmd", -0.0099)):
        check(abs(err[k] - e) < 5e-4, f"block: {k} error {err[k]:+.4f} (docs: {e:+.4f})")

# --- the same block in grip, linear_elastic, small pressure
G, K, p = 1e6, 50e6, 500.0
E, nu = 9 * K * G / (3 * K + G), (3 * K - 2 * G) / (2 * (3 * K + G))
scene = os.path.join(hn.elsewhere, "block_linear.yaml")
with open(os.path.join(REPO, "inputs", "verification", "bonded_block.yaml")) as fh:
    text = fh.read()
text = text.replace("model: neo_hookean", "model: linear_elastic").replace(
    "C10: 0.5e6", f"E: {E!r}").replace("bulk_modulus: 50.0e6", f"nu: {nu!r}").replace(
    "value: 0.05e6", f"value: {p!r}")
with open(scene, "w") as fh:
    fh.write(text)
for form, kind in (("assumed_strain", "asqbi"), ("fbar", "bbar"), ("one_point_fbar", "opf")):
    out = os.path.join(hn.elsewhere, "out_" + form)
    r = hn.sh([grip, "run", scene, "-o", out, "--set", f"scene.element.formulation={form}"])
    check(r.returncode == 0, f"grip {form}: exit 0 (got {r.returncode}: {r.stderr.strip()[-200:]})")
    if r.returncode == 0 and kind in uc:
        fin = json.load(open(os.path.join(out, "summary.json")))["final"]
        ie, ke = fin["internal_energy"], fin["kinetic_energy"]
        u_grip = 2 * ie / (p * 1e-4) * (0.05e6 / p)  # the script's load is 0.05 MPa
        d = abs(u_grip / uc[kind] - 1)
        check(ke < 1e-6 * ie, f"grip {form}: at rest (KE/IE {ke / ie:.1e})")
        check(d < 1e-3, f"grip {form}: u_c {u_grip:.6e} = script's {kind} {uc[kind]:.6e} to 1e-3 "
              f"({d:.1e})")

# --- the cantilever, the beam's clamp
r = hn.sh([script, "cantilever", "--elements", "asqbi,asmd", "--through", "2"])
check(r.returncode == 0, f"cantilever: exit 0 (got {r.returncode})")
rows = [l.split() for l in r.stdout.splitlines()[2:] if l.strip()]
check(len(rows) == 8, f"cantilever: 8 rows ({len(rows)})")
for f in rows:
    v = float(f[-1])
    if f[-2] == "asqbi":
        check(abs(v - 1) < 0.01, f"cantilever {' '.join(f[:-2])}: asqbi {v:.4f} within 1 % of "
              "Timoshenko")
    else:  # docs/theory.md: ASMD is 7-9 % too flexible here
        check(1.06 < v < 1.10, f"cantilever {' '.join(f[:-2])}: asmd {v:.4f} 6-10 % flexible")

# --- refusals
for args, what in ((["block", "--elements", "q4"], "unknown element"),
                   (["block", "--cells", "3"], "odd cells"),
                   (["plate"], "unknown case")):
    r = hn.sh([script] + args)
    lines = r.stderr.strip().splitlines()
    check(r.returncode == 2 and len(lines) == 1 and lines[0].startswith("linear_hex_elements:"),
          f"refuses {what}: exit 2, one line ({r.returncode}, {lines})")

hn.finish()
