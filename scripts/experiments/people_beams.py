#!/usr/bin/env python3
"""Beams the walking people blocked: compares the scans.bin of a run with people to the scans.bin of the same
scenario and seed without them (docs/reliability.md, "Moving obstacles"). With the same ground truth (no
person touched the robot) and the same noise streams, a beam differs exactly where a person stood in it.

usage: people_beams.py RUN_WITH_PEOPLE RUN_WITHOUT
"""
import struct
import sys


def read_scans(path):
    data = open(path, "rb").read()
    if data[:8] != b"SLSCAN01":
        sys.exit(f"{path}: not a scans.bin")
    n = struct.unpack_from("<I", data, 12)[0]
    record = 8 * 3 + 8 * 12 + 5 * n
    first = 24 + 4 * n
    scans = []
    for off in range(first, len(data) - record + 1, record):
        stamp = struct.unpack_from("<d", data, off)[0]
        ranges = struct.unpack_from(f"<{n}f", data, off + 8 * 15)
        scans.append((stamp, ranges))
    return n, scans


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    n, with_people = read_scans(sys.argv[1] + "/scans.bin")
    m, without = read_scans(sys.argv[2] + "/scans.bin")
    if n != m or len(with_people) != len(without):
        sys.exit("the runs differ in beams or scans: not the same scenario and seed")
    shares = []
    for (ta, a), (tb, b) in zip(with_people, without):
        if ta != tb:
            sys.exit(f"scan stamps differ ({ta} vs {tb})")
        shares.append(sum(1 for x, y in zip(a, b) if x != y) / n)
    seeing = sum(1 for s in shares if s > 0)
    print(f"{len(shares)} scans of {n} beams: {seeing} ({100.0 * seeing / len(shares):.1f} %) with a person in view; "
          f"beams blocked per scan: mean {100.0 * sum(shares) / len(shares):.2f} %, max {100.0 * max(shares):.1f} %")


if __name__ == "__main__":
    main()
