#!/usr/bin/env bash
# The speed-up a host allows two ranks, measured without MPI (docs/performance.md).
#
# A 2-rank run of the 40 x 40 x 20 benchmark gives each rank half the block. The best that two
# ranks can do is the speed of two independent 1-rank runs of that half, side by side on the two
# CPUs: no messages, no reductions, no load imbalance. This script measures, REPEAT times in
# turn (each run pinned with taskset):
#   full   one 1-rank run of bench/block_40x40x20.yaml alone on CPU 0
#   half   one 1-rank run of the half block (40 x 40 x 10) alone on CPU 0
#   pair   two 1-rank runs of the half block at once, on CPU 0 and CPU 1
# and reports the time loop (timers.steps_s - timers.output_s) in microseconds per
# element-cycle. The ceiling of the 2-rank speed-up is  2 * us(full) / us(pair)  (the slower of
# the pair); us(pair) / us(half) > 1 says the two CPUs share something (a physical core, cache
# or memory bandwidth). The same is done for three loops: bench_host's BM_FmaLatency and
# BM_FmaThroughput (vector FMAs in registers, one dependent chain and twelve independent ones:
# the second slows down if the two CPUs share one core's vector units) and bench_hex8's
# BM_StreamTriad (arrays far larger than the cache: the memory bandwidth).
#
#   REPEAT=5 FORM=reduced bench/host_ceiling.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
GRIP="${GRIP:-$root/build/grip}"
BENCH="${BENCH:-$root/build/bench}"
SCENE="$here/block_40x40x20.yaml"
FORM="${FORM:-reduced}"
REPEAT="${REPEAT:-3}"
WORK="${WORK:-$(mktemp -d /tmp/grip_host_ceiling.XXXXXX)}"
[ -x "$GRIP" ] || { echo "no grip executable at $GRIP (build it first)" >&2; exit 1; }
[ "$(nproc)" -ge 2 ] || { echo "this host has one CPU: nothing to measure" >&2; exit 1; }

# grip_on CPU DIR CELLS: a pinned grip run in the background; prints nothing
grip_on() {
  rm -rf "$2"
  taskset -c "$1" "$GRIP" run "$SCENE" --output "$2" --set "scene.mesh.cells=$3" \
    --set "scene.element.formulation=$FORM" >"$2.stdout" 2>"$2.stderr" &
}

# us DIR ELEMENTS: microseconds per element-cycle of the time loop without its output
us() {
  python3 - "$1/summary.json" "$2" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["status"] == "ok", s.get("message")
t = s["timers"]
print(f"{1e6 * (t['steps_s'] - t['output_s']) / (s['steps'] * int(sys.argv[2])):.4f}")
EOF
}

# bench_on CPU PROGRAM FILTER OUT: a pinned benchmark loop in the background (JSON to OUT)
bench_on() {
  taskset -c "$1" "$BENCH/$2" --benchmark_filter="$3" --benchmark_min_time=2 \
    --benchmark_format=json >"$4" 2>/dev/null &
}
# rate OUT: the benchmark's real time per iteration, ns
rate() {
  python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['benchmarks'][0]['real_time'])" "$1"
}

echo "# $(uptime)"
echo "# formulation $FORM, $REPEAT repetitions; us = microseconds per element-cycle"
echo "| repetition | us full | us half | us pair (CPU 0, CPU 1) | pair / half | ceiling 2 full / pair |"
echo "|---|---|---|---|---|---|"
for r in $(seq "$REPEAT"); do
  grip_on 0 "$WORK/full_$r" "[40,40,20]"; wait
  grip_on 0 "$WORK/half_$r" "[40,40,10]"; wait
  grip_on 0 "$WORK/pairA_$r" "[40,40,10]"; grip_on 1 "$WORK/pairB_$r" "[40,40,10]"; wait
  f=$(us "$WORK/full_$r" 32000); h=$(us "$WORK/half_$r" 16000)
  a=$(us "$WORK/pairA_$r" 16000); b=$(us "$WORK/pairB_$r" 16000)
  python3 -c "
f, h, a, b = $f, $h, $a, $b
p = max(a, b)
print(f'| $r | {f:.4f} | {h:.4f} | {a:.4f}, {b:.4f} | {p / h:.2f} | {2 * f / p:.2f} |')
print(f, h, p, file=open('$WORK/rows.txt', 'a'))"
done
python3 - "$WORK/rows.txt" <<'PY'
import statistics, sys
rows = [[float(x) for x in l.split()] for l in open(sys.argv[1])]
col = lambda f: [f(r) for r in rows]
for name, g in (("median", statistics.median), ("minimum", min)):
    f, h, p = g(col(lambda r: r[0])), g(col(lambda r: r[1])), g(col(lambda r: r[2]))
    print(f"| {name} | {f:.4f} | {h:.4f} | {p:.4f} | {g(col(lambda r: r[2] / r[1])):.2f} | "
          f"{g(col(lambda r: 2 * r[0] / r[2])):.2f} |")
PY

if [ -x "$BENCH/bench_host" ] && [ -x "$BENCH/bench_hex8" ]; then
  echo
  echo "| loop | ns alone (CPU 0) | ns pair (CPU 0, CPU 1) | pair / alone |"
  echo "|---|---|---|---|"
  for pf in bench_host:BM_FmaLatency bench_host:BM_FmaThroughput bench_hex8:BM_StreamTriad; do
    prog=${pf%%:*} filt=${pf#*:}
    bench_on 0 "$prog" "^$filt" "$WORK/$filt.alone.json"; wait
    bench_on 0 "$prog" "^$filt" "$WORK/$filt.a.json"; bench_on 1 "$prog" "^$filt" "$WORK/$filt.b.json"
    wait
    s=$(rate "$WORK/$filt.alone.json"); a=$(rate "$WORK/$filt.a.json"); b=$(rate "$WORK/$filt.b.json")
    python3 -c "
s, a, b = $s, $a, $b
print(f'| $filt | {s:.4g} | {a:.4g}, {b:.4g} | {max(a, b) / s:.2f} |')"
  done
fi
echo "# work directory: $WORK"
