#!/usr/bin/env python3
"""The Iron Harvest map (a real game map, 267 polygons): load it once, plan its 2,000 queries
with a disk robot of radius 0.03, and print the gap to each query's exact point-robot optimum
and the time per query. With matplotlib installed, also plot the gap histogram and one path.

    python3 examples/python/iron_harvest.py [MAP_FOLDER] [--step N] [--threads T] [--plot out.png]
"""
import argparse
import csv
import os
import statistics
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import psoplan

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_MAP = os.path.join(HERE, "..", "..", "..", "shared", "benchmarks", "iron-harvest")


def read_queries(folder, step):
    with open(os.path.join(folder, "scene_mp_2p_01.queries.csv")) as f:
        rows = list(csv.reader(f))[1:]
    return [((float(r[0]), float(r[1])), (float(r[2]), float(r[3])), float(r[4])) for r in rows[::step]]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", nargs="?", default=DEFAULT_MAP)
    ap.add_argument("--step", type=int, default=1, help="plan every STEP-th query (default: all)")
    ap.add_argument("--threads", type=int, default=1, help="worker threads sharing the one World")
    ap.add_argument("--radius", type=float, default=0.03)
    ap.add_argument("--plot", help="write the gap histogram and one path to this PNG (needs matplotlib)")
    args = ap.parse_args()

    t = time.perf_counter()
    world = psoplan.World.from_file(os.path.join(args.folder, "scene_mp_2p_01.obstacles.wkt"), robot_radius=args.radius)
    queries = read_queries(args.folder, args.step)
    print(f"{len(world)} obstacles, {len(queries)} queries, robot radius {args.radius}")

    def one(q):
        start, goal, optimum = q
        t0 = time.perf_counter()
        try:
            plan = world.plan(start, goal)
        except psoplan.InputError as e:  # a start closer than r to a wall
            return None, str(e), time.perf_counter() - t0
        return plan, optimum, time.perf_counter() - t0

    first = time.perf_counter()
    with ThreadPoolExecutor(max_workers=args.threads) as pool:
        results = list(pool.map(one, queries))
    wall = time.perf_counter() - first
    ok = [(p, opt, dt) for p, opt, dt in results if p is not None and p.ok]
    bad = [msg for p, msg, dt in results if p is None]
    gaps = [100 * (p.length / opt - 1) for p, opt, dt in ok]
    per_query = [1000 * dt for _, _, dt in results]
    print(f"ok {len(ok)}, bad input {len(bad)}, no path {len(results) - len(ok) - len(bad)}; all paths exactly valid: "
          f"{all(p.valid for p, _, _ in ok)}")
    print(f"gap to the point-robot optimum: median {statistics.median(gaps):.4f} %, max {max(gaps):.4f} %")
    print(f"per query (Python call, wall): median {statistics.median(per_query):.2f} ms, "
          f"p90 {np.percentile(per_query, 90):.2f} ms; planning alone median "
          f"{statistics.median(p.time_ms for p, _, _ in ok):.2f} ms")
    print(f"{len(results)} queries in {wall:.2f} s on {args.threads} thread(s): {len(results) / wall:.1f} queries/s "
          f"(first query includes the C-space; load {1000 * (first - t):.0f} ms)")
    if args.plot:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("matplotlib is not installed: no plot", file=sys.stderr)
            return
        fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
        a.hist(gaps, bins=40)
        a.set_xlabel("gap to the point-robot optimum (%)")
        a.set_ylabel("queries")
        longest = max(ok, key=lambda x: x[0].length)[0]
        b.plot(longest.path[:, 0], longest.path[:, 1], "r-")
        b.set_aspect("equal")
        b.set_title(f"longest path, {longest.length:.3f}")
        fig.savefig(args.plot, dpi=120)
        print(f"plot written to {args.plot}")


if __name__ == "__main__":
    main()
