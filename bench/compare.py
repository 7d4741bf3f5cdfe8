#!/usr/bin/env python3
"""Wall time of `rot ape -a` against `evo_ape tum -a` on the same 20 000-pose TUM pair, in one run, and
the peak RSS and wall time of every command that reads trajectories on 10^6-pose files (the bar: under
64 MiB).

The files are made here: a smooth path as ground truth, and an estimate of it moved by a similarity,
with noise and dropped poses (as tests/fixtures/evo/make.py makes its small ones). Both programs run
alternately, best and median of --repeat; evo is `pip install evo` (skipped, with a note, where it is
not installed). Prints the times and the ratio evo/rot.

    python3 bench/compare.py
    python3 bench/compare.py --poses 20000 --repeat 5 --rss-poses 1000000
"""
import argparse
import math
import os
import random
import shutil
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def write_pair(n, gt_path, est_path, seed=1):
    rng = random.Random(seed)
    c, yaw, shift = 1.3, 0.4, (0.5, -1.0, 2.0)
    cy, sy = math.cos(yaw), math.sin(yaw)
    with open(gt_path, "w") as gt, open(est_path, "w") as est:
        for i in range(n):
            t = i / 30.0
            x, y, z = 3 * math.cos(0.02 * t), 2 * math.sin(0.02 * t), 1.2 + 0.3 * math.sin(0.005 * t)
            h = 0.02 * t + math.pi / 2
            q = (0.0, 0.0, math.sin(h / 2), math.cos(h / 2))
            stamp = 1317384500 + t
            gt.write("%.6f %r %r %r %r %r %r %r\n" % (stamp, x, y, z, *q))
            if rng.random() < 0.1:
                continue
            xe = c * (cy * x - sy * y) + shift[0] + rng.gauss(0, 0.01)
            ye = c * (sy * x + cy * y) + shift[1] + rng.gauss(0, 0.01)
            ze = c * z + shift[2] + rng.gauss(0, 0.01)
            he = h + yaw + rng.gauss(0, 0.003)
            qe = (0.0, 0.0, math.sin(he / 2), math.cos(he / 2))
            est.write("%.6f %r %r %r %r %r %r %r\n" % (stamp + rng.uniform(-0.003, 0.003), xe, ye, ze, *qe))


def timed(cmd):
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def peak_rss_mib(cmd, stdin=None):
    """Peak RSS (MiB) and wall time (s) of one run."""
    with open(stdin) if stdin else open(os.devnull) as source:
        out = subprocess.run(["/usr/bin/time", "-f", "%M %e"] + cmd, stdin=source,
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, check=True)
    rss, wall = out.stderr.strip().splitlines()[-1].split()
    return int(rss) / 1024, float(wall)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--poses", type=int, default=20000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--rss-poses", type=int, default=1000000)
    args = parser.parse_args()
    subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=ROOT, check=True)
    rot = os.path.join(ROOT, "target", "release", "rot")
    evo = shutil.which("evo_ape")
    with tempfile.TemporaryDirectory() as tmp:
        gt, est = os.path.join(tmp, "gt.txt"), os.path.join(tmp, "est.txt")
        write_pair(args.poses, gt, est)
        rot_cmd = [rot, "ape", gt, est, "-a", "-q"]
        evo_cmd = [evo, "tum", gt, est, "-a"] if evo else None
        rot_times, evo_times = [], []
        for _ in range(args.repeat):
            rot_times.append(timed(rot_cmd))
            if evo_cmd:
                evo_times.append(timed(evo_cmd))
        print(f"{args.poses} poses, best and median of {args.repeat}, alternating")
        print(f"rot ape -a     {min(rot_times):8.4f} s  {statistics.median(rot_times):8.4f} s")
        if evo_cmd:
            print(f"evo_ape tum -a {min(evo_times):8.4f} s  {statistics.median(evo_times):8.4f} s")
            print(f"evo/rot        {statistics.median(evo_times) / statistics.median(rot_times):8.1f}x (medians)")
        else:
            print("evo_ape is not installed (pip install evo): no side-by-side time")
        if args.rss_poses:
            write_pair(args.rss_poses, gt, est)
            print(f"\n{args.rss_poses} poses a file: peak RSS and wall time")
            svg = os.path.join(tmp, "ape.svg")
            for name, cmd, stdin in [
                ("ape -a", ["ape", gt, est, "-a", "-q"], None),
                ("ape -a --plot", ["ape", gt, est, "-a", "-q", "--plot", svg], None),
                ("ape -a, GT on stdin", ["ape", "-", est, "-i", "tum", "-a", "-q"], gt),
                ("ape --interpolate -a", ["ape", gt, est, "--interpolate", "-a", "-q"], None),
                ("rpe --delta 10", ["rpe", gt, est, "--delta", "10", "-q"], None),
                ("rpe --delta 1 -u m", ["rpe", gt, est, "--delta", "1", "--delta-unit", "m", "-q"], None),
                ("diff GT EST", ["diff", gt, est], None),
                ("compose A B", ["compose", gt, est], None),
                ("resample --rate 10", ["resample", gt, "--rate", "10"], None),
                ("resample --at EST", ["resample", gt, "--at", est, "-q"], None),
                ("check --trajectory", ["check", "--trajectory", "-i", "tum", "--file", gt], None),
            ]:
                rss, wall = peak_rss_mib([rot] + cmd, stdin)
                print(f"rot {name:24} {rss:7.1f} MiB {wall:7.2f} s")


if __name__ == "__main__":
    main()
