#!/usr/bin/python3
"""Writes the seed corpora fuzz/corpus/<target>/ (deterministic; run from anywhere).

The seeds cover each input mode of each target and its hard cases; libFuzzer grows its own
working copy from them (fuzz/run.sh never writes here). Inputs that once broke a property are
kept next to these as regress-* files and are not touched by this script.
"""
import math
import os
import struct

here = os.path.dirname(os.path.abspath(__file__))


def write(target, name, data):
    d = os.path.join(here, "corpus", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


# fuzz_convention: every accepted spelling, and near misses.
seqs = [a + b + c for a in "xyz" for b in "xyz" for c in "xyz" if a != b and b != c]
for s in seqs:
    write("fuzz_convention", "ok-" + s.upper(), s.upper().encode())
    write("fuzz_convention", "ok-" + s + "-ext", s.encode())
    write("fuzz_convention", "ok-r" + s, ("r" + s).encode())
    write("fuzz_convention", "ok-s" + s, ("s" + s).encode())
for p in ["rpy", "ypr"]:
    write("fuzz_convention", "ok-" + p, p.encode())
for i, bad in enumerate(["", "ZZX", "XyZ", "zyxx", "rZYX", "qzyx", "sxx", "RPY", "ZYX\0",
                         " ZYX", "zyx ", "seed_", "seed_yzx", "xyz\n", "\xff\xfe\xfd",
                         "seed_zyx", "seed_xyz"]):
    write("fuzz_convention", "bad-%02d" % i, bad.encode("latin-1"))


# fuzz_matrix: byte 0 = mode (see fuzz_matrix.cpp).
def doubles(vals):
    return struct.pack("<9d", *vals)


I = [1, 0, 0, 0, 1, 0, 0, 0, 1]
nan, inf = float("nan"), float("inf")
raw = {
    "identity": I,
    "reflection": [-1, 0, 0, 0, 1, 0, 0, 0, 1],
    "rot180x": [1, 0, 0, 0, -1, 0, 0, 0, -1],
    "zero": [0] * 9,
    "nan00": [nan] + I[1:],
    "inf22": I[:8] + [inf],
    "scaled": [2 * v for v in I],
    "subnormal": [5e-324] * 9,
    "huge": [1e308] * 9,
    "lock_zyx": [0, 0, 1, 0, 1, 0, -1, 0, 0],
    "nearly": [1 + 2 ** -40, 0, 0, 0, 1, 0, 0, 0, 1],
}
for name, m in raw.items():
    write("fuzz_matrix", "raw-" + name, b"\x00" + doubles(m))
for i, q in enumerate([(1, 0, 0, 0), (0, 1, 0, 0), (1, 1, 0, 0), (3, -7, 11, 13), (-32768, 32767, 1, -1)]):
    for j, pert in enumerate([b"", bytes([0, 0] * 9), bytes([1, 60] * 9), bytes([127, 20] * 9), bytes([255, 35] * 9)]):
        write("fuzz_matrix", "rot-%d-%d" % (i, j), b"\x01" + struct.pack("<4h", *q) + pert)
write("fuzz_matrix", "signed-perm", b"\x02" + bytes([2, 1, 1, 1, 1, 2, 1, 0, 1, 0]))
write("fuzz_matrix", "signed-junk", b"\x02" + bytes([0, 2, 1, 1, 0, 2, 2, 2, 0, 1]) + bytes([1, 30] * 9))
for c in range(24):
    for pole in (0, 1):
        for k in (0, 1, 8, 15, 0x80 + 9):
            write("fuzz_matrix", "lock-%02d-%d-%d" % (c, pole, k),
                  b"\x03" + bytes([c, pole, k]) + struct.pack("<2h", 12345, -321) + b"\x00")
write("fuzz_matrix", "lock-perturbed", b"\x03" + bytes([5, 1, 12]) + struct.pack("<2h", 1000, 2000) + b"\x01" + bytes([3, 50] * 9))
for i in range(8):
    write("fuzz_matrix", "special-%d" % i, b"\x04" + bytes(((i * 7 + k * 3) % 20) for k in range(9)))

# fuzz_row_parser: byte 0 = expected_count - 1, then the line.
rows = [
    (3, "0.1 0.2 0.3"), (3, "0.1,0.2,0.3"), (3, "  1\t2 \t 3  "), (9, "1 0 0 0 1 0 0 0 1"),
    (4, "1, 0, 0, 0"), (3, "-0 -0.0 +1"), (3, "1e308 -1e-308 4.9e-324"), (3, "1e309 0 0"),
    (3, "nan 0 0"), (3, "inf 0 0"), (3, "1 2"), (3, "1 2 3 4"), (3, "1 x 3"), (3, "0x1p3 0 0"),
    (3, ""), (3, "   "), (3, "# comment"), (3, "1 2 3 # trailing"), (3, "1,,3"), (3, "1 2 3\r"),
    (3, "1.5e 2 3"), (3, ".5 5. 5"), (16, " ".join(str(k) for k in range(16))),
    (1, "0." + "0" * 320 + "4940656458412465441765687928682213723651e-3"),  # long, subnormal
]
for i, (n, line) in enumerate(rows):
    write("fuzz_row_parser", "row-%02d" % i, bytes([n - 1]) + line.encode())
