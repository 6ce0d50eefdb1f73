#!/usr/bin/env bash
# Speed and memory of two grip executables in the same session: bench/scene_timing.sh on
# bench/block_40x40x20.yaml for each, repetition by repetition in turn (so that a slow spell of
# the machine hits both), and the ratio new/reference of the whole-step microseconds per
# element-cycle and of the bytes per element.
#
#   bench/side_by_side.sh REFERENCE_GRIP NEW_GRIP          # reduced, fbar, full; 1 and 2 ranks
#   FORMS=reduced RANKS=1 REPEAT=5 bench/side_by_side.sh /path/to/old/grip build/grip
#
# REFERENCE_GRIP: built from the commit to compare with, e.g.
#   git worktree add /tmp/ref <commit> && cmake -S /tmp/ref -B /tmp/ref/build \
#     -DCMAKE_BUILD_TYPE=Release -DGRIP_BUILD_TESTS=OFF && cmake --build /tmp/ref/build --target grip
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[ $# -eq 2 ] || { sed -n '2,12p' "$0" >&2; exit 2; }
ref=$1 new=$2
FORMS="${FORMS:-reduced fbar full}"
RANKS="${RANKS:-1 2}"
REPEAT="${REPEAT:-3}"
out=$(mktemp -d /tmp/grip_side_by_side.XXXXXX)
for r in $(seq "$REPEAT"); do
  for tag in ref new; do
    exe=$ref
    [ "$tag" = new ] && exe=$new
    GRIP=$exe REPEAT=1 FORMS="$FORMS" RANKS="$RANKS" QUIET_WAIT="${QUIET_WAIT:-30}" \
      "$here/scene_timing.sh" >"$out/$tag.$r.md" 2>"$out/$tag.$r.log"
  done
done
# rows of scene_timing.sh: | form | ranks | steps | wall s | us wall | us step | us timer | us kernel | MB | B/elem |
/usr/bin/python3 - "$out" "$REPEAT" <<'PY'
import glob, sys
out, rep = sys.argv[1], int(sys.argv[2])
best = {}
for tag in ("ref", "new"):
    for r in range(1, rep + 1):
        for line in open(f"{out}/{tag}.{r}.md"):
            c = [x.strip() for x in line.strip().strip("|").split("|")]
            if len(c) < 10 or not c[1].isdigit():
                continue
            key = (tag, c[0], c[1])
            step, bpe = float(c[5]), float(c[9])
            old = best.get(key)
            best[key] = (min(step, old[0]) if old else step, min(bpe, old[1]) if old else bpe)
print("| formulation | ranks | reference us/elem-cycle | new us/elem-cycle | ratio | reference B/elem | new B/elem | ratio |")
print("|---|---|---|---|---|---|---|---|")
for (tag, form, np), (s, b) in sorted(best.items()):
    if tag != "ref" or ("new", form, np) not in best:
        continue
    s2, b2 = best[("new", form, np)]
    print(f"| {form} | {np} | {s:.4f} | {s2:.4f} | {s2 / s:.3f} | {b:.0f} | {b2:.0f} | {b2 / b:.3f} |")
print(f"\n(minimum over {rep} repetitions, taken in turn; logs in {out})")
PY
