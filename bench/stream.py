#!/usr/bin/env python3
"""Throughput and memory of `rot convert` against the I/O floors, in one run.

The floors do only the input and output of a conversion, with no rotation mathematics, so that
whatever rot costs above them is the price of the rest:
- ../shared/bench/floor (the csv crate's ByteRecord reader, std float parsing, ryu) for CSV, and for
  TUM -> KITTI on the same numbers as a CSV (it writes the 12 KITTI columns);
- bench/json-floor (serde_json, the member "quat" as numbers and every other as raw text, ryu) for
  JSON Lines.
Each is thus the baseline that rot's own hand-written reader of that format must beat.

For each case the script generates random rotations (and poses), runs each program alternately (best
of --repeat) with its output sent where users send it: /dev/null, a file, and a pipe read by another
process (cat); and prints rows/s and the ratio rot/floor (1 = as fast as the floor). With --baseline
PATH (an earlier build of rot) that build runs in the same rounds, and its ratios and the ratio of the
two builds are printed too. Peak RSS is measured at --rss-rows rows.

    python3 bench/stream.py                        # 10^6 rows on -j1 and -jN, and peak RSS at 4·10^6
    python3 bench/stream.py --baseline /tmp/rot-before --repeat 9
    python3 bench/stream.py --rows 100000 --repeat 3 --rss-rows 0 --sinks null

Run from anywhere; it builds the programs (release) first.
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
JSON_FLOOR = os.path.join(ROOT, "bench", "json-floor", "Cargo.toml")
TIME = "/usr/bin/time"


def build():
    subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=ROOT, check=True)
    target = os.path.join(ROOT, "target")
    for manifest, name in ((FLOOR, "floor"), (JSON_FLOOR, "json-floor")):
        subprocess.run(["cargo", "build", "--release", "--quiet", "--locked", "--manifest-path", manifest,
                        "--target-dir", os.path.join(target, name)], cwd=ROOT, check=True)
    return (os.path.join(target, "release", "rot"), os.path.join(target, "floor", "release", "floor"),
            os.path.join(target, "json-floor", "release", "json-floor"))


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
    """The inputs of every case, with `rows` random rotations (the same ones; the poses add a random
    walk of translations and timestamps 0.01 s apart)."""
    rng = random.Random(1)
    names = {"quats": "quats_%d.csv", "matrices": "matrices_%d.csv", "tum": "trajectory_%d.tum",
             "tum_csv": "trajectory_%d.csv", "jsonl": "quats_%d.jsonl"}
    paths = {k: os.path.join(directory, n % rows) for k, n in names.items()}
    with open(paths["quats"], "w") as fq, open(paths["matrices"], "w") as fm, open(paths["tum"], "w") as ft, \
            open(paths["tum_csv"], "w") as fc, open(paths["jsonl"], "w") as fj:
        fq.write("qw,qx,qy,qz\n")
        fm.write("r11,r12,r13,r21,r22,r23,r31,r32,r33\n")
        ft.write("# timestamp tx ty tz qx qy qz qw\n")
        fc.write("timestamp,tx,ty,tz,qx,qy,qz,qw\n")
        t = [0.0, 0.0, 0.0]
        for i, q in enumerate(quaternions(rows, rng)):
            text = ",".join(repr(c) for c in q)
            fq.write(text + "\n")
            fj.write('{"t":%d,"quat":[%s]}\n' % (i, text))
            fm.write(",".join(repr(c) for c in matrix(q)) + "\n")
            t = [c + rng.gauss(0, 0.05) for c in t]
            pose = ["%.6f" % (1305031102.0 + 0.01 * i)] + [repr(c) for c in t] + [repr(c) for c in q[1:] + q[:1]]
            ft.write(" ".join(pose) + "\n")
            fc.write(",".join(pose) + "\n")
    return paths


def run(argv, stdin_path, sink, directory):
    """Runs argv with stdin from a file and stdout to `sink` (null, file or pipe); returns (seconds,
    peak RSS in MiB).

    The peak RSS comes from GNU time where it is installed (the rusage of a child forked from Python
    counts the interpreter's pages), else it is NaN."""
    timed = os.path.exists(TIME)
    prefix = [TIME, "-f", "%M"] if timed else []
    out_path = os.path.join(directory, "out")
    with open(stdin_path, "rb") as stdin:
        if sink == "null":
            out = open(os.devnull, "wb")
        elif sink == "file":
            out = open(out_path, "wb")
        else:
            out = subprocess.PIPE
        start = time.perf_counter()
        proc = subprocess.Popen(prefix + argv, stdin=stdin, stdout=out, stderr=subprocess.PIPE)
        reader = None
        if sink == "pipe":
            reader = subprocess.Popen(["cat"], stdin=proc.stdout, stdout=subprocess.DEVNULL)
            proc.stdout.close()
        _, err = proc.communicate()
        if reader:
            reader.wait()
        elapsed = time.perf_counter() - start
        if sink != "pipe":
            out.close()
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
    ap.add_argument("--baseline", help="an earlier build of rot, run in the same rounds with its own default threads "
                    "(every core for a build that has -j, one thread for one before it)")
    ap.add_argument("--sinks", default="null,file,pipe", help="where the output goes: null, file, pipe")
    ap.add_argument("--threads", default="1,%d" % (os.cpu_count() or 1),
                    help="rot's -j values, each run in the same rounds [default: 1 and the machine's cores]")
    args = ap.parse_args()
    rot, floor, json_floor = build()
    sinks = args.sinks.split(",")
    threads = [int(j) for j in args.threads.split(",")]
    # (name, floor program and its arguments, floor's input, rot's input, rot's arguments)
    cases = [("quat -> euler", [floor, "3"], "quats", "quats", ["-i", "csv", "-o", "csv", "--from", "quat", "--to", "euler"]),
             ("matrix -> quat", [floor, "4"], "matrices", "matrices", ["-i", "csv", "-o", "csv", "--from", "matrix", "--to", "quat"]),
             ("TUM -> KITTI", [floor, "12"], "tum_csv", "tum", ["-i", "tum", "-o", "kitti", "--quiet"]),
             ("JSON quat -> euler", [json_floor, "3"], "jsonl", "jsonl", ["-i", "json", "--from", "quat", "--to", "euler"])]
    programs = [("-j%d" % j, [rot, "convert", "-j%d" % j]) for j in threads]
    if args.baseline:
        programs.append(("baseline", [args.baseline, "convert"]))
    with tempfile.TemporaryDirectory() as tmp:
        inputs = write_inputs(tmp, args.rows)
        print("%d rows, best of %d runs each, the floor and %s alternating; rows/s, and the ratio to the floor" % (
            args.rows, args.repeat, ", ".join("rot " + label for label, _ in programs)))
        head = "%-20s %-5s %13s" % ("case", "sink", "floor rows/s")
        for label, _ in programs:
            head += " %13s %7s" % (label + " rows/s", "ratio")
        print(head + " %9s" % "floor MiB" + "".join(" %9s" % (label + " MiB") for label, _ in programs))
        ratios = {}
        for name, floor_argv, floor_in, rot_in, conv in cases:
            for sink in sinks:
                best = {"floor": math.inf}
                rss = {"floor": 0.0}
                for _ in range(args.repeat):
                    t, m = run(floor_argv, inputs[floor_in], sink, tmp)
                    best["floor"], rss["floor"] = min(best["floor"], t), max(rss["floor"], m)
                    for label, argv in programs:
                        t, m = run(argv + conv, inputs[rot_in], sink, tmp)
                        best[label] = min(best.get(label, math.inf), t)
                        rss[label] = max(rss.get(label, 0.0), m)
                line = "%-20s %-5s %13.0f" % (name, sink, args.rows / best["floor"])
                for label, _ in programs:
                    ratio = best["floor"] / best[label]
                    ratios[(name, sink, label)] = ratio
                    line += " %13.0f %7.3f" % (args.rows / best[label], ratio)
                print(line + " %9.1f" % rss["floor"] + "".join(" %9.1f" % rss[label] for label, _ in programs))
        if args.rss_rows:
            big = write_inputs(tmp, args.rss_rows)
            for name, _, _, rot_in, conv in cases:
                for label, argv in programs[:len(threads)]:
                    _, m = run(argv + conv, big[rot_in], "null", tmp)
                    print("peak RSS of rot %s at %d rows, %s: %.1f MiB" % (label, args.rss_rows, name, m))
        bars = [("-j1", 1.0)] + ([("-j%d" % max(threads), 1.6)] if max(threads) > 1 else [])
        for label, bar in bars:
            if any(k[2] == label for k in ratios):
                worst = min(r for (name, _, l), r in ratios.items()
                            if l == label and name in ("quat -> euler", "matrix -> quat"))
                print("bar: rot %s at least %.1f of the floor on quat -> euler and matrix -> quat; worst here %.3f"
                      % (label, bar, worst))
        print("bar: peak RSS < 32 MiB at 10^7 rows (--rss-rows 10000000)")


if __name__ == "__main__":
    main()
