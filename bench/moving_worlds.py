#!/usr/bin/env python3
"""Writes the moving worlds bench/time_limits.sh plans (issue 32, item 10) into DIR:
  mover_100k.json  one box with 100,000 motion keys, weaving across the straight route
  door_400.json    two walls and a door panel that opens and closes 200 times (400 keys)
  movers_200.json  200 random circles and boxes, 8 keys each, across a 40 x 40 field
  idle_20k.json    a box with 20,000 keys that stays far from the route (never in the way)
Deterministic: the random world is drawn from seed 1.
  bench/moving_worlds.py DIR"""
import json
import math
import random
import sys


def box(x0, y0, x1, y1):
    return f"POLYGON(({x0} {y0}, {x1} {y0}, {x1} {y1}, {x0} {y1}, {x0} {y0}))"


def scene(name, start, goal, bounds, obstacles, radius=0.25, speed=1):
    return {"name": name, "start": start, "goal": goal, "robot_radius": radius, "robot_speed": speed,
            "bounds": bounds, "obstacles": obstacles}


def mover_100k():
    # a 1 x 1 box swinging up and down across y = 0 at x = 10, a key every 0.01 s
    keys = [[round(0.01 * k, 2), 0, round(3 * math.sin(0.05 * k), 6)] for k in range(100_000)]
    return scene("mover_100k", [0, 0], [20, 0], [-1, -6, 21, 6], [{"wkt": box(9.5, -0.5, 10.5, 0.5), "motion": keys}])


def door_400():
    # a panel in the gap between two walls, open (moved up by 1.2) and closed in turn
    keys = []
    for k in range(200):
        keys += [[4.0 * k, 0, 0], [4.0 * k + 2, 0, 1.2]]
    return scene("door_400", [0, 0], [6, 0], [-1, -7, 7, 7],
                 [box(3, 0.5, 3.2, 6), box(3, -6, 3.2, -0.5),
                  {"wkt": box(3, -0.5, 3.2, 0.5), "motion": keys}])


def movers_200():
    rnd = random.Random(1)
    obstacles = []
    for i in range(200):
        x, y = rnd.uniform(2, 38), rnd.uniform(-18, 18)
        keys, t = [], 0.0
        for _ in range(8):
            keys.append([round(t, 3), round(rnd.uniform(-4, 4), 3), round(rnd.uniform(-4, 4), 3)])
            t += rnd.uniform(1, 6)
        s = rnd.uniform(0.2, 0.6)
        shape = {"circle": [round(x, 3), round(y, 3), round(s, 3)]} if i % 2 else {
            "wkt": box(round(x - s, 3), round(y - s, 3), round(x + s, 3), round(y + s, 3))}
        obstacles.append({**shape, "motion": keys})
    return scene("movers_200", [0, 0], [40, 0], [-1, -25, 41, 25], obstacles)


def idle_20k():
    keys = [[round(0.01 * k, 2), round(math.sin(0.01 * k), 6), 0] for k in range(20_000)]
    return scene("idle_20k", [0, 0], [20, 0], [-1, -6, 21, 12], [{"wkt": box(9.5, 8, 10.5, 9), "motion": keys}])


if __name__ == "__main__":
    out = sys.argv[1]
    for make in (mover_100k, door_400, movers_200, idle_20k):
        world = make()
        with open(f"{out}/{world['name']}.json", "w") as f:
            json.dump(world, f)
