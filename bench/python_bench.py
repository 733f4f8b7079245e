#!/usr/bin/env python3
"""Python against the CLI on the Iron Harvest map, in one run: the same queries (every STEP-th,
r = 0.03) planned by `psoplan batch --jobs 1`, by the Python module on one thread, and by the
module on two threads sharing one World. Prints a table: per-query time (wall time over the
queries, the C-space built once excluded: the corner lists are built by the queries in every
row) and throughput. The three runs alternate ROUNDS times (the machine is noisy) and the table
gives each one's median wall time.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [STEP=4] [PSOPLAN=build/cli/psoplan] [ROUNDS=3]
"""
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time

import psoplan

HERE = os.path.dirname(os.path.abspath(__file__))
MAP = os.environ.get("IRON_HARVEST", os.path.join(HERE, "..", "..", "shared", "benchmarks", "iron-harvest"))
OBSTACLES = os.path.join(MAP, "scene_mp_2p_01.obstacles.wkt")


def queries(step):
    with open(os.path.join(MAP, "scene_mp_2p_01.queries.csv")) as f:
        rows = list(csv.reader(f))[1:]
    return [((float(r[0]), float(r[1])), (float(r[2]), float(r[3]))) for r in rows[::step]]


def batch(cli, qs, work):
    path = os.path.join(work, "q.csv")
    with open(path, "w") as f:
        f.write("obstacles,start_x,start_y,goal_x,goal_y,radius\n")
        for (sx, sy), (gx, gy) in qs:
            f.write(f"{OBSTACLES},{sx!r},{sy!r},{gx!r},{gy!r},0.03\n")
    t = time.perf_counter()
    subprocess.run([cli, "batch", path, "--out", os.path.join(work, "out"), "--jobs", "1"], capture_output=True)
    wall = time.perf_counter() - t
    lines = [json.loads(l) for l in open(os.path.join(work, "out", "results.jsonl"))]
    cspace = max(l.get("cspace_ms", 0) for l in lines) / 1000
    return wall - cspace, [tuple(map(tuple, l["waypoints"])) for l in lines if l["status"] == "ok"]


def python_run(qs, threads):
    world = psoplan.World.from_file(OBSTACLES, robot_radius=0.03)
    world.prepare()  # the C-space, built once, is not per-query time (the batch row leaves it out too)
    paths = [None] * len(qs)

    def work(k):
        for i in range(k, len(qs), threads):
            try:
                p = world.plan(*qs[i])
                paths[i] = tuple(map(tuple, p.path.tolist())) if p.ok else None
            except psoplan.InputError:
                paths[i] = None

    t = time.perf_counter()
    pool = [threading.Thread(target=work, args=(k,)) for k in range(threads)]
    for th in pool:
        th.start()
    for th in pool:
        th.join()
    wall = time.perf_counter() - t
    return wall, [p for p in paths if p is not None]


def main():
    step = int(sys.argv[1]) if len(sys.argv) > 1 else 4
    cli = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "build", "cli", "psoplan")
    qs = queries(step)
    t = time.perf_counter()
    psoplan.World.from_file(OBSTACLES, robot_radius=0.03).plan(*qs[1])  # qs[0] starts against a wall
    first = time.perf_counter() - t
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    walls = {0: [], 1: [], 2: []}
    paths = {}
    for _ in range(rounds):
        with tempfile.TemporaryDirectory() as work:
            wall, paths[0] = batch(cli, qs, work)
        walls[0].append(wall)
        for threads in (1, 2):
            wall, paths[threads] = python_run(qs, threads)
            walls[threads].append(wall)
    names = {0: "psoplan batch --jobs 1", 1: "Python, 1 thread", 2: "Python, 2 threads"}
    rows = [(names[k], statistics.median(walls[k]), paths[k]) for k in (0, 1, 2)]
    for k in (0, 1, 2):
        print(f"{names[k]}: wall s per round " + ", ".join(f"{w:.2f}" for w in walls[k]))
    n = len(qs)
    base = rows[0][1]
    print(f"{n} Iron Harvest queries (every {step}-th), r = 0.03; the first query on a fresh World "
          f"(C-space and corner lists built) took {1000 * first:.0f} ms\n")
    print("| run | ok | same paths as batch | wall s | ms per query | vs batch --jobs 1 | queries/s |")
    print("|---|---|---|---|---|---|---|")
    one_thread = None
    for name, wall, paths in rows:
        same = paths == rows[0][2]
        if name.startswith("Python, 1"):
            one_thread = wall
        print(f"| {name} | {len(paths)} | {'yes' if same else 'NO'} | {wall:.2f} | {1000 * wall / n:.2f} | "
              f"{wall / base:.3f} | {n / wall:.1f} |")
    print(f"\ntwo threads / one thread throughput: {one_thread / rows[2][1]:.2f}x")


if __name__ == "__main__":
    main()
