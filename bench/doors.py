#!/usr/bin/env python3
"""The door family of issue 33 as a bench table: the full family of tests/doors/door_family.py (the
suite runs its --check --quick), by radius, width, feature pair and route kind, in markdown.
  bench/doors.py [--psoplan build/cli/psoplan] [--planner visibility] [--jobs 2] [--check] [--quick]"""
import os
import sys

script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "doors", "door_family.py")
os.execv(sys.executable, [sys.executable, script] + sys.argv[1:])
