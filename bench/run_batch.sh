#!/usr/bin/env bash
# Runs bench_batch (gimbal batch and scalar vs Eigen 3.4, same arrays, N = 10^6) and prints a
# side-by-side table of rotations per second with ratios. Usage:
#   bash bench/run_batch.sh [BUILD_DIR] [REPETITIONS]
# It configures and builds BUILD_DIR (default build-bench) with GIMBAL_BUILD_BENCH=ON if needed.
# Each benchmark runs REPETITIONS times (default 5); the table shows the best repetition (the
# one least disturbed by other processes), then the same on CPU time; the JSON file it leaves
# in BUILD_DIR has every repetition.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build-bench}
reps=${2:-5}
if [ ! -x "$build/bench/bench_batch" ]; then
  bash "$here/scripts/configure.sh" "$build" -DGIMBAL_BUILD_BENCH=ON -DGIMBAL_BUILD_PYTHON=OFF \
    -DGIMBAL_BUILD_CLI=OFF -DGIMBAL_BUILD_TESTS=OFF >/dev/null
fi
cmake --build "$build" -j2 --target bench_batch >/dev/null
json=$build/bench_batch.json
"$build/bench/bench_batch" --benchmark_repetitions="$reps" --benchmark_format=json \
  --benchmark_out="$json" --benchmark_out_format=json >/dev/null
/usr/bin/python3 - "$json" <<'PY'
import json, re, sys
from collections import defaultdict
doc = json.load(open(sys.argv[1]))
best = defaultdict(float)   # (op, impl, dtype, threads) -> best rotations/s (wall clock)
cpu = defaultdict(float)    # the same on the calling thread's CPU time (1 thread only)
scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
for b in doc["benchmarks"]:
    if b.get("run_type") != "iteration":
        continue
    m = re.match(r"BM_(\w+?)_(\w+)<(\w+)>(?:/(\d+))?", b["name"])
    op, impl, dtype, thr = m.group(1), m.group(2), m.group(3), int(m.group(4) or 1)
    key = (op, impl, dtype, thr)
    best[key] = max(best[key], b["items_per_second"])
    if thr == 1:
        cpu[key] = max(cpu[key], 1e6 / (b["cpu_time"] * scale[b["time_unit"]]))
ctx = doc["context"]
print(f"host: {ctx.get('host_name')}, {ctx.get('num_cpus')} CPUs @ {ctx.get('mhz_per_cpu')} MHz, "
      f"load avg {ctx.get('load_avg')}, best of {doc['benchmarks'][0].get('repetitions', '?')} repetitions")
peers = {"MatrixToZYX": ["EigenEulerAngles", "EigenModule"], "ZYXToMatrix": ["EigenAngleAxis", "EigenModule"],
         "MatrixToQuat": ["EigenQuaternion"], "QuatToMatrix": ["EigenQuaternion"]}
def M(x): return f"{x / 1e6:7.1f}"
print("\nrotations/s in millions (M/s); ns/rot = 1000 / (M/s)\n")
print("| operation | type | batch 1 thr | batch 2 thr | gimbal scalar | Eigen peers | batch / best Eigen | batch / scalar | 2 thr / 1 thr |")
print("|---|---|---|---|---|---|---|---|---|")
for op in ["MatrixToZYX", "ZYXToMatrix", "MatrixToQuat", "QuatToMatrix"]:
    for dt in ["double", "float"]:
        b1 = best[(op, "GimbalBatch", dt, 1)]; b2 = best[(op, "GimbalBatch", dt, 2)]
        sc = best[(op, "GimbalScalar", dt, 1)]
        pe = {p: best[(op, p, dt, 1)] for p in peers[op]}
        pes = ", ".join(f"{p} {M(v).strip()}" for p, v in pe.items())
        bestpeer = max(pe.values())
        print(f"| {op} | {dt} | {M(b1)} | {M(b2)} | {M(sc)} | {pes} | {b1 / bestpeer:5.1f}x | {b1 / sc:5.1f}x | {b2 / b1:4.2f}x |")
print("\nOn CPU time (the thread's own time; less disturbed when other processes share the cores), 1 thread, M/s:\n")
print("| operation | type | batch | gimbal scalar | Eigen peers | batch / best Eigen |")
print("|---|---|---|---|---|---|")
for op in ["MatrixToZYX", "ZYXToMatrix", "MatrixToQuat", "QuatToMatrix"]:
    for dt in ["double", "float"]:
        b1 = cpu[(op, "GimbalBatch", dt, 1)]; sc = cpu[(op, "GimbalScalar", dt, 1)]
        pe = {p: cpu[(op, p, dt, 1)] for p in peers[op]}
        pes = ", ".join(f"{p} {M(v).strip()}" for p, v in pe.items())
        print(f"| {op} | {dt} | {M(b1)} | {M(sc)} | {pes} | {b1 / max(pe.values()):5.1f}x |")
print("\nInput checks on (rotation_tolerance for matrices, unit_tolerance for quaternions, at")
print("kInputTolerance) / off, batch 1 thread, CPU time:")
for op in ["MatrixToZYX", "MatrixToQuat", "QuatToMatrix"]:
    for dt in ["double", "float"]:
        on, off = cpu[(op, "GimbalChecked", dt, 1)], cpu[(op, "GimbalBatch", dt, 1)]
        if on and off:
            print(f"  {op} {dt}: {M(on).strip()} / {M(off).strip()} M/s = {on / off:4.2f}x")
print("\nfloat / double, batch 1 thread (wall clock):")
for op in ["MatrixToZYX", "ZYXToMatrix", "MatrixToQuat", "QuatToMatrix"]:
    print(f"  {op}: {best[(op, 'GimbalBatch', 'float', 1)] / best[(op, 'GimbalBatch', 'double', 1)]:4.2f}x")
PY
