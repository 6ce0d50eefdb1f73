#!/usr/bin/python3
"""ParaView shows every component of grip's fields under its own name.

Runs a uniaxial case (a linear-elastic bar, nu = 0, its top pushed down by a prescribed
displacement: sigma_zz < 0 and every other stress component ~0), opens fields.xdmf with
ParaView's readers (OpenDataFile's Xdmf3ReaderS, Xdmf3ReaderT and the legacy XDMFReader)
through pvpython, and checks for each:
  - stress: the 9-component tensor (row-major), whose component 8 is sigma_zz, and the named
    scalars stress_xx ... stress_xz: stress_zz carries the load within 1 % of E u / L, every
    other component is below 1e-6 of it;
  - displacement and velocity: 3 components X Y Z, with the compression under Z.
Needs pvpython (Debian paraview / python3-paraview, installed by scripts/install-deps); reading
needs no display. Usage: test_paraview_labels.py GRIP_EXECUTABLE WORK_DIR
Prints one line per check and 'N passed, M failed'; exits 1 on a failure."""
import json, os, shutil, subprocess, sys, textwrap

grip, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
E, L, du = 3.0e6, 0.01, -1.0e-4  # Pa, m, m
scene = os.path.join(work, "uniaxial.yaml")
with open(scene, "w") as f:
    f.write(textwrap.dedent(f"""\
        scene:
          mesh: {{generator: box, size: [0.004, 0.004, {L}], cells: [2, 2, 4]}}
          material: {{model: linear_elastic, E: {E}, nu: 0.0, density: 1000.0}}
          element: {{formulation: full}}
          damping: {{mass_proportional: 20000.0}}
          constraints:
            base: {{nodes: bottom, type: displacement, component: z, value: 0.0}}
            fix_x: {{nodes: xmin, type: displacement, component: x, value: 0.0}}
            fix_y: {{nodes: ymin, type: displacement, component: y, value: 0.0}}
            push: {{nodes: top, type: displacement, component: z, value: {du}, amplitude: {{type: smooth_step, start: 0.0, end: 0.002}}}}
          time: {{end: 0.004}}
          output: {{directory: {work}/out, history_interval: 1.0e-4, field_interval: 0.004}}
        """))
subprocess.run([grip, "run", scene], check=True, stdout=subprocess.DEVNULL)

probe = os.path.join(work, "probe.py")
xdmf = os.path.join(work, "out", "fields.xdmf")
with open(probe, "w") as f:
    f.write(textwrap.dedent(f"""\
        import json
        from paraview.simple import OpenDataFile, Xdmf3ReaderT, XDMFReader
        def arrays(r):
            r.UpdatePipeline(max(r.TimestepValues))
            out = {{"reader": r.GetXMLName()}}
            for data in (r.CellData, r.PointData):
                for name in data.keys():
                    a = data[name]
                    n = a.GetNumberOfComponents()
                    out[name] = {{"names": [a.GetComponentName(i) for i in range(n)],
                                  "ranges": [list(a.GetRange(i)) for i in range(n)]}}
            return out
        legacy = XDMFReader(FileNames=[{xdmf!r}])
        legacy.CellArrayStatus = legacy.GetProperty("CellArrayInfo")[::2]
        legacy.PointArrayStatus = legacy.GetProperty("PointArrayInfo")[::2]
        print("JSON" + json.dumps([arrays(OpenDataFile({xdmf!r})),
                                   arrays(Xdmf3ReaderT(FileName=[{xdmf!r}])), arrays(legacy)]))
        """))
res = subprocess.run(["pvpython", "--force-offscreen-rendering", probe], capture_output=True,
                     text=True, timeout=300)
line = [l for l in res.stdout.splitlines() if l.startswith("JSON")]
if not line:
    print(res.stdout, res.stderr)
    print("0 passed, 1 failed")
    sys.exit(1)
readers = json.loads(line[0][4:])

passed = failed = 0
def check(ok, what):
    global passed, failed
    print(("ok:   " if ok else "FAIL: ") + what)
    passed, failed = passed + ok, failed + (not ok)

for info in readers:
    r = info["reader"]
    # stress: the full tensor (row-major; ParaView labels a 9-component array 0..8) and its six
    # distinct components as named scalars
    st = info["stress"]
    check(len(st["names"]) == 9, f"{r}: stress has 9 components")
    expect = E * du / L  # -30 kPa
    zz = st["ranges"][8]
    check(abs(zz[0] / expect - 1) < 0.01 and abs(zz[1] / expect - 1) < 0.01,
          f"{r}: stress component 8 (zz, row-major) {zz} against E u / L = {expect:.6g} Pa")
    named = info.get("stress_zz", {"ranges": [[0, 0]]})["ranges"][0]
    check(abs(named[0] / expect - 1) < 0.01 and abs(named[1] / expect - 1) < 0.01,
          f"{r}: sigma_zz under 'stress_zz': {named}")
    others = max(max(abs(v) for v in info[f"stress_{c}"]["ranges"][0])
                 for c in ("xx", "yy", "xy", "yz", "xz"))
    check(others < 1e-6 * abs(expect), f"{r}: largest other named component {others:.3g} Pa")
    for field in ("displacement", "velocity"):
        check(info[field]["names"] == ["X", "Y", "Z"], f"{r}: {field} labels: {info[field]['names']}")
    uz = info["displacement"]["ranges"][2]
    check(abs(uz[0] / du - 1) < 1e-6, f"{r}: displacement Z reaches {uz[0]:.6g} m (prescribed {du})")
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
