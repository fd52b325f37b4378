#!/usr/bin/env bash
# Runs bench_batch (gimbal batch and scalar vs Eigen 3.4 and the two floors of bench/floors.hpp,
# same arrays, N = 10^6) and prints side-by-side tables of rotations per second with ratios.
# Usage:
#   bash bench/run_batch.sh [BUILD_DIR] [REPETITIONS] [CPUS]
# CPUS (default: none), e.g. 0,1, runs the benchmark under `taskset -c CPUS` (keep two cores
# for the 2-thread rows).
# It configures and builds BUILD_DIR (default build-bench) with GIMBAL_BUILD_BENCH=ON if needed.
# Each benchmark runs REPETITIONS times (default 5); the table shows the best repetition (the
# one least disturbed by other processes), then the same on CPU time; the JSON file it leaves
# in BUILD_DIR has every repetition.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build-bench}
reps=${2:-5}
pin=()
if [ -n "${3:-}" ]; then pin=(taskset -c "$3"); fi
if [ ! -x "$build/bench/bench_batch" ]; then
  bash "$here/scripts/configure.sh" "$build" -DGIMBAL_BUILD_BENCH=ON -DGIMBAL_BUILD_PYTHON=OFF \
    -DGIMBAL_BUILD_CLI=OFF -DGIMBAL_BUILD_TESTS=OFF >/dev/null
fi
cmake --build "$build" -j2 --target bench_batch >/dev/null
json=$build/bench_batch.json
"${pin[@]}" "$build/bench/bench_batch" --benchmark_repetitions="$reps" --benchmark_format=json \
  --benchmark_out="$json" --benchmark_out_format=json >/dev/null
/usr/bin/python3 - "$json" <<'PY'
import json, re, sys
from collections import defaultdict
doc = json.load(open(sys.argv[1]))
wall = defaultdict(float)   # (op, impl, dtype, threads) -> best rotations/s on wall-clock time
cpu = defaultdict(float)    # the same on the benchmark thread's CPU time
scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
label = ""
for b in doc["benchmarks"]:
    if b.get("run_type") != "iteration":
        continue
    m = re.match(r"BM_(\w+?)_(\w+)<(\w+)>(?:/(\d+))?", b["name"])
    op, impl, dtype, thr = m.group(1), m.group(2), m.group(3), int(m.group(4) or 1)
    key = (op, impl, dtype, thr)
    wall[key] = max(wall[key], b["items_per_second"])
    items = b["items_per_second"] * b["real_time"] * scale[b["time_unit"]]  # per iteration
    cpu[key] = max(cpu[key], items / (b["cpu_time"] * scale[b["time_unit"]]))
    label = b.get("label", label) or label
ctx = doc["context"]
print(f"host: {ctx.get('host_name')}, {ctx.get('num_cpus')} CPUs @ {ctx.get('mhz_per_cpu')} MHz, "
      f"load avg {ctx.get('load_avg')}, best of {doc['benchmarks'][0].get('repetitions', '?')} "
      f"repetitions, floors on {label}")
ops = ["MatrixToZYX", "MatrixToZXZ", "ZYXToMatrix", "MatrixToQuaternion", "QuaternionToMatrix",
       "QuaternionConjugate"]
peers = {"MatrixToZYX": ["EigenEulerAngles", "EigenModule"], "MatrixToZXZ": ["EigenEulerAngles", "EigenModule"],
         "ZYXToMatrix": ["EigenAngleAxis", "EigenModule"],
         "MatrixToQuaternion": ["EigenQuaternion"], "QuaternionToMatrix": ["EigenQuaternion"],
         "QuaternionConjugate": ["EigenConjugate"]}
def M(x): return f"{x / 1e6:7.1f}" if x else "    n/a"
def R(a, b): return f"{a / b:5.2f}x" if a and b else "  n/a"
def table(rate, title):
    print(f"\n{title}: 1 thread, M rotations/s (ns/rot = 1000 / value); floor ratios are time "
          "ratios (batch time / floor time, 1.00x = at the floor)\n")
    print("| operation | type | batch | gimbal scalar | best Eigen | stream floor | compute floor "
          "| batch / best Eigen | batch / stream floor | batch / compute floor |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for op in ops:
        for dt in ["double", "float"]:
            b = rate[(op, "GimbalBatch", dt, 1)]
            if not b:
                continue
            pe = {p: rate[(op, p, dt, 1)] for p in peers[op]}
            best_peer = max(pe, key=pe.get)
            sf, cf = rate[(op, "StreamFloor", dt, 1)], rate[(op, "ComputeFloor", dt, 1)]
            print(f"| {op} | {dt} | {M(b)} | {M(rate[(op, 'GimbalScalar', dt, 1)])} | "
                  f"{M(pe[best_peer]).strip()} ({best_peer}) | {M(sf)} | {M(cf)} | {R(b, pe[best_peer])} | "
                  f"{R(sf, b)} | {R(cf, b)} |")
table(cpu, "On CPU time (the benchmark thread's own time: least disturbed by other processes)")
table(wall, "On wall-clock time")
print("\nThreads, wall clock, M rotations/s:\n")
print("| operation | type | batch 1 thr | batch 2 thr | batch 2 / 1 | stream floor 1 thr | stream floor 2 thr | floor 2 / 1 |")
print("|---|---|---|---|---|---|---|---|")
for op in ops:
    for dt in ["double", "float"]:
        b1, b2 = wall[(op, "GimbalBatch", dt, 1)], wall[(op, "GimbalBatch", dt, 2)]
        f1, f2 = wall[(op, "StreamFloor", dt, 1)], wall[(op, "StreamFloor", dt, 2)]
        print(f"| {op} | {dt} | {M(b1)} | {M(b2)} | {R(b2, b1)} | {M(f1)} | {M(f2)} | {R(f2, f1)} |")
print("\nfloat / double, batch 1 thread (CPU time | wall clock):")
for op in ops:
    print(f"  {op}: {R(cpu[(op, 'GimbalBatch', 'float', 1)], cpu[(op, 'GimbalBatch', 'double', 1)])} | "
          f"{R(wall[(op, 'GimbalBatch', 'float', 1)], wall[(op, 'GimbalBatch', 'double', 1)])}")
print("\natan2 alone, L1-resident, ns per call on CPU time (SLEEF 3.5-ulp, SLEEF 1-ulp, the engine's own):")
for dt in ["double", "float"]:
    v = [cpu[("Atan2Alone", impl, dt, 1)] for impl in ["SleefU35", "SleefU10", "Gimbal"]]
    if all(v):
        print(f"  {dt}: u35 {1e9 / v[0]:.2f}, u10 {1e9 / v[1]:.2f}, own {1e9 / v[2]:.2f} "
              f"(own speed / u10 {v[2] / v[1]:.2f}x, own speed / u35 {v[2] / v[0]:.2f}x)")
print("\nThe same kernels on L2-resident data (the first 2048 rotations, again and again: the")
print("arithmetic without the memory traffic), 1 thread, CPU time, M rotations/s (hot / streamed):")
for op in ["MatrixToZYX", "MatrixToQuaternion"]:
    for dt in ["double", "float"]:
        h, b = cpu[(op, "GimbalHot", dt, 1)], cpu[(op, "GimbalBatch", dt, 1)]
        if h and b:
            print(f"  {op} {dt}: {M(h).strip()} / {M(b).strip()} = {h / b:4.2f}x")
print("\nInput checks on (rotation_tolerance for matrices, unit_tolerance for quaternions, at")
print("kInputTolerance) / off, batch 1 thread, CPU time:")
for op in ["MatrixToZYX", "MatrixToQuaternion", "QuaternionToMatrix"]:
    for dt in ["double", "float"]:
        on, off = cpu[(op, "GimbalChecked", dt, 1)], cpu[(op, "GimbalBatch", dt, 1)]
        if on and off:
            print(f"  {op} {dt}: {M(on).strip()} / {M(off).strip()} M/s = {on / off:4.2f}x")
PY
