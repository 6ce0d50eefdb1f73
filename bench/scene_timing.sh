#!/usr/bin/env bash
# Whole-scene timing of bench/block_40x40x20.yaml (docs/performance.md): runs `grip run` on 1 and
# 2 MPI ranks for each formulation, REPEAT times, and prints the minimum over the repetitions of
#   wall   = wall_time_s / (steps * elements)                         (whole run, with set-up)
#   step   = (wall_time_s - wall_time_s of a 3-step run) / (steps - steps of that run) / elements
#            (the whole time step: set-up and the two field frames cancel out)
#   timers = (elements_s + exchange_s + update_s) / (steps * elements)   (rank 0's timers; leaves
#            out the untimed parts of the step: zeroing f, damping, reductions, history)
#   kernel = elements_s / (steps * elements)
#   loop   = (steps_s - output_s) / (steps * elements)   (the time loop without its output, from
#            rank 0's timers of the same run: no second run whose noise would enter)
# in microseconds per element-cycle, and the peak memory: the sum over the ranks of the maximum
# resident set size (/usr/bin/time -v) minus that of the same scene on a 2 x 2 x 1 mesh with the
# same number of ranks (libraries, MPI, Trilinos), divided by the elements = bytes per element.
# The repetitions are interleaved; with more than one rank count a second table gives the
# speed-up of the whole step, the median over the repetitions of paired runs' ratios.
#
#   bench/scene_timing.sh                    # reduced, fbar, full; 1 and 2 ranks; 3 repetitions
#   REPEAT=5 FORMS="reduced" RANKS="1 2" bench/scene_timing.sh
#   CELLS=40,40,20 GRIP=build/grip bench/scene_timing.sh --set scene.time.end=2.4e-3
#   PIN=1 bench/scene_timing.sh   # 1-rank runs pinned to one CPU (taskset), CPU 0 and 1 in
#                                 # turn over the repetitions; N-rank runs bound to cores
#   PROBE=1 bench/scene_timing.sh # before and after each run, time a probe loop on the CPUs
#                                 # (below); a third table gives the speed-up of the runs made
#                                 # while the host ran at full speed
# Host probe (PROBE=1, needs build/bench/bench_host and 2 CPUs): bench_host's BM_FmaThroughput
# (vector FMAs in registers, bound by the core's FMA pipes) for 0.2 s on CPU 0 alone, CPU 1
# alone, then on both at once, before and after every run. The host's slow spells (a core
# shared with another guest's thread, a lower clock) slow this loop as they slow the element
# loops (docs/performance.md), and a pair near 2 times one alone means that the two CPUs were
# one core's two hardware threads (the guest sees neither). A run counts as "full speed" when
# the probes that concern it (1 rank: both CPUs alone; 2 ranks: the pair) took at most 1.15
# times the fastest probe of the whole script, before and after it.
# Extra arguments are passed to every `grip run` (after the script's own --set).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
GRIP="${GRIP:-$root/build/grip}"
SCENE="${SCENE:-$here/block_40x40x20.yaml}"
CELLS="${CELLS:-40,40,20}"
FORMS="${FORMS:-reduced fbar full}"
RANKS="${RANKS:-1 2}"
REPEAT="${REPEAT:-3}"
SETUP_END="${SETUP_END:-1.0e-5}"  # time.end of the set-up run (3 steps)
PIN="${PIN:-0}"                   # 1: pin the runs to CPUs (see above)
pin_cpu=0                         # the CPU of the next 1-rank run with PIN=1
PROBE="${PROBE:-0}"               # 1: the host probe (see above)
QUIET_WAIT="${QUIET_WAIT:-120}"   # seconds to wait, before each run, for no other runnable process
WORK="${WORK:-$(mktemp -d /tmp/grip_scene_timing.XXXXXX)}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
IFS=, read -r cx cy cz <<<"$CELLS"
NE=$((cx * cy * cz))
[ -x "$GRIP" ] || { echo "no grip executable at $GRIP (build it first)" >&2; exit 1; }

# run_one DIR NP ARGS...: grip run with every rank under /usr/bin/time -v (one file per rank)
run_one() {
  local dir=$1 np=$2
  shift 2
  rm -rf "$dir"
  mkdir -p "$dir"
  local cmd=(sh -c 'exec /usr/bin/time -v -o "$0/time.${OMPI_COMM_WORLD_RANK:-0}" "$@"' "$dir"
             "$GRIP" run "$SCENE" --output "$dir" "$@")
  if [ "$np" -eq 1 ]; then
    local pin=()
    [ "$PIN" = 1 ] && pin=(taskset -c "$pin_cpu")
    "${pin[@]}" "${cmd[@]}" >"$dir/stdout" 2>"$dir/stderr" || { cat "$dir/stderr" >&2; return 1; }
  else
    local bind=(--oversubscribe)
    [ "$PIN" = 1 ] && bind=(--bind-to core)
    mpirun "${bind[@]}" -np "$np" "${cmd[@]}" >"$dir/stdout" 2>"$dir/stderr" ||
      { cat "$dir/stderr" >&2; return 1; }
  fi
}

# wait_quiet: wait up to QUIET_WAIT s until no other process is runnable (shared machine);
# prints the 1-minute load average at the start of the run
wait_quiet() {
  local t=0
  while [ "$t" -lt "$QUIET_WAIT" ]; do
    # 4th field of /proc/loadavg: runnable/total, the runnable count includes this awk
    [ "$(awk '{split($4, a, "/"); print a[1]}' /proc/loadavg)" -le 1 ] && break
    sleep 2
    t=$((t + 2))
  done
  cut -d' ' -f1 /proc/loadavg
}

# probe_fma CPU...: BM_FmaThroughput on the CPUs at once; prints the slowest real time, ms
probe_fma() {
  local c
  for c in "$@"; do
    taskset -c "$c" "$root/build/bench/bench_host" --benchmark_filter=Throughput \
      --benchmark_min_time=0.2 --benchmark_format=json >"$WORK/probe.$c.json" 2>/dev/null &
  done
  wait
  local files=()
  for c in "$@"; do files+=("$WORK/probe.$c.json"); done
  python3 -c "import json, sys; print(max(json.load(open(f))['benchmarks'][0]['real_time']
                                       for f in sys.argv[1:]))" "${files[@]}"
}
# probe: "a0/a1/pair" probe times, ms; "-" without PROBE=1
probe() {
  [ "$PROBE" = 1 ] || { echo "-"; return; }
  echo "$(probe_fma 0)/$(probe_fma 1)/$(probe_fma 0 1)"
}

# rss_kb DIR: sum over the ranks of the maximum resident set size, kB
rss_kb() { awk '/Maximum resident set size/ {s += $NF} END {print s}' "$1"/time.*; }

# json DIR: "steps wall elements exchange update output" from summary.json
json() {
  python3 - "$1/summary.json" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
t = s.get("timers", {})
assert s["status"] == "ok", s.get("message")
print(s["steps"], s["wall_time_s"], t["elements_s"], t["exchange_s"], t["update_s"], t["output_s"],
      t.get("steps_s", float("nan")))
EOF
}

echo "# grip $("$GRIP" --version 2>/dev/null | head -1), scene $SCENE, cells $CELLS ($NE elements)"
echo "# $(uptime)"
echo "# $REPEAT repetitions, minimum reported; us = microseconds per element-cycle"
[ "$PIN" = 1 ] && echo "# PIN=1: 1-rank runs on CPU 0, 1, ... in turn (taskset), N ranks --bind-to core"

if [ "$PROBE" = 1 ]; then
  [ -x "$root/build/bench/bench_host" ] && [ "$(nproc)" -ge 2 ] ||
    { echo "PROBE=1 needs build/bench/bench_host and 2 CPUs" >&2; exit 1; }
fi

# baseline memory per rank count: the same scene on a 2 x 2 x 1 mesh
declare -A base
for np in $RANKS; do
  for r in $(seq "$REPEAT"); do
    wait_quiet >/dev/null
    run_one "$WORK/base_np$np" "$np" --set "scene.mesh.cells=[2,2,1]" "$@"
    k=$(rss_kb "$WORK/base_np$np")
    if [ -z "${base[$np]:-}" ] || [ "$k" -lt "${base[$np]}" ]; then base[$np]=$k; fi
  done
  echo "#   baseline (cells 2,2,1) on $np rank(s): $((base[$np] / 1024)) MB total RSS" >&2
done

# The repetitions are interleaved (repetition r of every formulation and rank count before
# repetition r + 1), so that a slow spell of a shared machine falls on all of them alike; the
# speed-up is the median over the repetitions of the ratio of runs made one after the other.
results="$WORK/results.txt"
: >"$results"
for r in $(seq "$REPEAT"); do
  pin_cpu=$(((r - 1) % $(nproc)))
  for form in $FORMS; do
    sets=(--set "scene.mesh.cells=[$cx,$cy,$cz]" --set "scene.element.formulation=$form")
    for np in $RANKS; do
      d="$WORK/${form}_np${np}_$r"
      load=$(wait_quiet)
      pb=$(probe)
      run_one "$d" "$np" "${sets[@]}" "$@"
      pa=$(probe)
      load0=$(wait_quiet)
      run_one "$d.setup" "$np" "${sets[@]}" --set "scene.time.end=$SETUP_END" "$@"
      read -r st wall el ex up out loop < <(json "$d")
      read -r st0 wall0 _ _ _ _ _ < <(json "$d.setup")
      kb=$(rss_kb "$d")
      echo "#   run $r: $form np=$np load=$load/$load0 steps=$st wall=$wall elements=$el exchange=$ex update=$up output=$out steps=$loop setup-run wall=$wall0 (steps $st0) rss=${kb}kB probe=$pb,$pa" >&2
      echo "$form $np $r $st $wall $el $ex $up $st0 $wall0 $kb ${base[$np]} $loop $out $pb,$pa" >>"$results"
    done
  done
done

python3 - "$results" "$NE" "$FORMS" "$RANKS" <<'EOF'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
ne, forms, ranks = int(sys.argv[2]), sys.argv[3].split(), [int(x) for x in sys.argv[4].split()]
runs = {}
# host probes "a0/a1/pair,a0/a1/pair" (ms, before and after the run); '-' when not probed
probe_ms = lambda p: [[float(x) for x in q.split("/")] for q in p.split(",")]
probed_rows = [r[-1] for r in rows if "-" not in r[-1]]
fastest = min((t for p in probed_rows for q in probe_ms(p) for t in q), default=None)
def whole_cores(probes, np_):
    if "-" in probes:
        return None
    return all((max(a0, a1) if np_ == 1 else pair) <= 1.15 * fastest
               for a0, a1, pair in probe_ms(probes))
for f, np_, r, st, wall, el, ex, up, st0, wall0, kb, base, loop, out, probes in rows:
    st, st0 = int(st), int(st0)
    wall, el, ex, up, wall0, loop, out = (float(x) for x in (wall, el, ex, up, wall0, loop, out))
    runs.setdefault((f, int(np_)), {})[int(r)] = dict(
        steps=st, wall=wall, uw=1e6 * wall / (st * ne),
        us=1e6 * (wall - wall0) / ((st - st0) * ne), ut=1e6 * (el + ex + up) / (st * ne),
        uk=1e6 * el / (st * ne), ul=1e6 * (loop - out) / (st * ne), kb=int(kb), base=int(base),
        whole=whole_cores(probes, int(np_)))
print("| formulation | ranks | steps |   wall s |  us wall |  us step |  us loop | us timer |"
      " us kernel |   RSS MB | B/element |")
print("|----------|-------|-------|----------|----------|----------|----------|----------|"
      "-----------|----------|-----------|")
for f in forms:
    for n in ranks:
        rr = list(runs[(f, n)].values())
        m = lambda k: min(x[k] for x in rr)
        kb = m("kb")
        print(f"| {f:<8} | {n:5d} | {rr[0]['steps']:5d} | {m('wall'):8.3f} | {m('uw'):8.3f} | "
              f"{m('us'):8.3f} | {m('ul'):8.3f} | {m('ut'):8.3f} | {m('uk'):9.3f} | {kb / 1024:8.1f} | "
              f"{round((kb - rr[0]['base']) * 1024 / ne):9d} |")
if len(ranks) > 1:
    print()
    print("| formulation | ranks | speed-up of the whole step: median of paired runs | "
          "ratio of the minima | the same from the time loop (us loop): median | minima |")
    print("|----------|-------|------|------|------|------|")
    for f in forms:
        one = runs[(f, ranks[0])]
        for n in ranks[1:]:
            other = runs[(f, n)]
            ratios = [one[r]["us"] / other[r]["us"] for r in one if r in other]
            mins = min(x["us"] for x in one.values()) / min(x["us"] for x in other.values())
            lr = [one[r]["ul"] / other[r]["ul"] for r in one if r in other]
            lm = min(x["ul"] for x in one.values()) / min(x["ul"] for x in other.values())
            print(f"| {f:<8} | {n:5d} | {statistics.median(ratios):.2f} | {mins:.2f} | "
                  f"{statistics.median(lr):.2f} | {lm:.2f} |")
probed = [x for v in runs.values() for x in v.values() if x["whole"] is not None]
if len(ranks) > 1 and probed:
    print()
    print(f"Runs at the host's full speed (probes at most 1.15 times the fastest, {fastest:.2f} ms, "
          "before and after the run):")
    print()
    print("| formulation | ranks | 1-rank runs at full speed | N-rank runs at full speed | "
          "us loop 1 rank: median | N ranks: median | speed-up: median of pairs, both at full speed | "
          "ratio of the medians | pairs |")
    print("|----------|-------|------|------|------|------|------|------|------|")
    for f in forms:
        one = runs[(f, ranks[0])]
        for n in ranks[1:]:
            other = runs[(f, n)]
            o1 = [x["ul"] for x in one.values() if x["whole"]]
            on = [x["ul"] for x in other.values() if x["whole"]]
            pr = [one[r]["ul"] / other[r]["ul"] for r in one
                  if r in other and one[r]["whole"] and other[r]["whole"]]
            med = lambda v: f"{statistics.median(v):.3f}" if v else "-"
            rm = (f"{statistics.median(o1) / statistics.median(on):.2f}" if o1 and on else "-")
            print(f"| {f:<8} | {n:5d} | {len(o1)} of {len(one)} | {len(on)} of {len(other)} | "
                  f"{med(o1)} | {med(on)} | "
                  f"{f'{statistics.median(pr):.2f}' if pr else '-'} | {rm} | {len(pr)} |")
EOF
echo "# work directory: $WORK"
