#!/usr/bin/env python3
"""Throughput and memory of `rot convert` on CSV and trajectory files against the I/O floor, in one run.

The floor (../shared/bench/floor) only parses a CSV of float columns and writes float columns, with no
rotation mathematics: whatever rot costs above it is the price of the rest. For each case this script
generates random rotations (and, for TUM -> KITTI, poses: a TUM file for rot and the same numbers as a
CSV for the floor, which writes the 12 KITTI columns), runs the floor and rot alternately (best of --repeat), and prints rows/s,
the ratio rot/floor (1 = as fast as the floor; the bar is 0.9) and the peak RSS of each.

    python3 bench/stream.py                 # 10^6 rows, and peak RSS at 4·10^6 too
    python3 bench/stream.py --rows 100000 --repeat 3 --rss-rows 0

Run from anywhere; it builds both programs (release) first.
"""
import argparse
import math
import os
import random
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FLOOR = os.path.join(ROOT, "..", "shared", "bench", "floor", "Cargo.toml")
TIME = "/usr/bin/time"


def build():
    subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=ROOT, check=True)
    subprocess.run(["cargo", "build", "--release", "--quiet", "--locked", "--manifest-path", FLOOR,
                    "--target-dir", os.path.join(ROOT, "target", "floor")], cwd=ROOT, check=True)
    return (os.path.join(ROOT, "target", "release", "rot"),
            os.path.join(ROOT, "target", "floor", "release", "floor"))


def quaternions(n, rng):
    for _ in range(n):
        q = [rng.gauss(0, 1) for _ in range(4)]
        s = math.sqrt(sum(c * c for c in q))
        yield [c / s for c in q]


def matrix(q):
    w, x, y, z = q
    return [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]


def write_inputs(directory, rows):
    """quats.csv, matrices.csv, a TUM trajectory and its CSV twin, with `rows` random rotations (the same
    ones; the poses add a random walk of translations and timestamps 0.01 s apart)."""
    rng = random.Random(1)
    names = ("quats_%d.csv", "matrices_%d.csv", "trajectory_%d.tum", "trajectory_%d.csv")
    paths = tuple(os.path.join(directory, n % rows) for n in names)
    with open(paths[0], "w") as fq, open(paths[1], "w") as fm, open(paths[2], "w") as ft, \
            open(paths[3], "w") as fc:
        fq.write("qw,qx,qy,qz\n")
        fm.write("r11,r12,r13,r21,r22,r23,r31,r32,r33\n")
        ft.write("# timestamp tx ty tz qx qy qz qw\n")
        fc.write("timestamp,tx,ty,tz,qx,qy,qz,qw\n")
        t = [0.0, 0.0, 0.0]
        for i, q in enumerate(quaternions(rows, rng)):
            fq.write(",".join(repr(c) for c in q) + "\n")
            fm.write(",".join(repr(c) for c in matrix(q)) + "\n")
            t = [c + rng.gauss(0, 0.05) for c in t]
            pose = ["%.6f" % (1305031102.0 + 0.01 * i)] + [repr(c) for c in t] + [repr(c) for c in q[1:] + q[:1]]
            ft.write(" ".join(pose) + "\n")
            fc.write(",".join(pose) + "\n")
    return paths


def run(argv, stdin_path):
    """Runs argv with stdin from a file and stdout to /dev/null; returns (seconds, peak RSS in MiB).

    The peak RSS comes from GNU time where it is installed (the rusage of a child forked from Python
    counts the interpreter's pages), else from wait4."""
    timed = os.path.exists(TIME)
    with open(stdin_path, "rb") as stdin, open(os.devnull, "wb") as devnull:
        start = time.perf_counter()
        proc = subprocess.Popen(([TIME, "-f", "%M"] if timed else []) + argv, stdin=stdin, stdout=devnull,
                                stderr=subprocess.PIPE)
        _, err = proc.communicate()
        elapsed = time.perf_counter() - start
    if proc.returncode != 0:
        sys.exit("%s failed with status %d: %s" % (" ".join(argv), proc.returncode, err.decode()))
    if timed:
        return elapsed, int(err.decode().split()[-1]) / 1024.0
    return elapsed, float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", type=int, default=1_000_000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--rss-rows", type=int, default=4_000_000, help="also measure peak RSS at this size (0: skip)")
    args = ap.parse_args()
    rot, floor = build()
    # (name, floor's input, rot's input, rot's arguments, the floor's output columns)
    cases = [("quat -> euler", 0, 0, ["-i", "csv", "-o", "csv", "--from", "quat", "--to", "euler"], "3"),
             ("matrix -> quat", 1, 1, ["-i", "csv", "-o", "csv", "--from", "matrix", "--to", "quat"], "4"),
             ("TUM -> KITTI", 3, 2, ["-i", "tum", "-o", "kitti", "--quiet"], "12")]
    with tempfile.TemporaryDirectory() as tmp:
        inputs = write_inputs(tmp, args.rows)
        print("%d rows, best of %d runs each, floor and rot alternating" % (args.rows, args.repeat))
        print("%-16s %14s %14s %7s %10s %10s" % ("case", "floor rows/s", "rot rows/s", "ratio", "floor MiB", "rot MiB"))
        worst = math.inf
        for name, floor_in, rot_in, conv, out_cols in cases:
            floor_best, rot_best, floor_rss, rot_rss = math.inf, math.inf, 0.0, 0.0
            rot_argv = [rot, "convert"] + conv
            for _ in range(args.repeat):
                t, m = run([floor, out_cols], inputs[floor_in])
                floor_best, floor_rss = min(floor_best, t), max(floor_rss, m)
                t, m = run(rot_argv, inputs[rot_in])
                rot_best, rot_rss = min(rot_best, t), max(rot_rss, m)
            ratio = floor_best / rot_best
            worst = min(worst, ratio)
            print("%-16s %14.0f %14.0f %7.3f %10.1f %10.1f" % (name, args.rows / floor_best, args.rows / rot_best,
                                                               ratio, floor_rss, rot_rss))
        if args.rss_rows:
            big = write_inputs(tmp, args.rss_rows)
            for name, _, rot_in, conv, _ in cases:
                _, m = run([rot, "convert"] + conv, big[rot_in])
                print("peak RSS of rot at %d rows, %s: %.1f MiB" % (args.rss_rows, name, m))
        print("bar: ratio >= 0.9 on every case, peak RSS < 16 MiB; worst ratio here %.3f" % worst)


if __name__ == "__main__":
    main()
