"""psoplan.batch and psoplan.merge against `psoplan batch` / `psoplan merge`: the same results
folder from the same inputs; shards, resume, bad input, and the GIL released while it plans."""
import json
import os
import shutil
import subprocess
import sys
import threading

import pytest

import psoplan

CLI = os.environ.get("PSOPLAN_CLI", "psoplan")
DATA = os.environ.get("PSOPLAN_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
FAST = {"particles": 40, "iterations": 20, "waypoints": 20}
FAST_FLAGS = ["--particles", "40", "--iterations", "20", "--waypoints", "20"]
# a row whose start lies in the square (bad input) and one whose goal lies in the ring's hole (no path)
EXTRA_ROWS = "obstacles.wkt,1.5,1.5,5,1,0.1\nobstacles.wkt,0,0,7.5,7.5,0.1\n"
RING = "POLYGON((6 6, 9 6, 9 9, 6 9, 6 6), (7 7, 8 7, 8 8, 7 8, 7 7))\n"


@pytest.fixture
def inputs(tmp_path, monkeypatch):
    """data/'s queries (with two more rows: bad input, no path) and env1, in the working folder."""
    shutil.copy(os.path.join(DATA, "env1.json"), tmp_path)
    with open(os.path.join(DATA, "obstacles.wkt")) as f:
        (tmp_path / "obstacles.wkt").write_text(f.read() + RING)
    with open(os.path.join(DATA, "queries.csv")) as f:
        (tmp_path / "queries.csv").write_text(f.read() + EXTRA_ROWS)
    monkeypatch.chdir(tmp_path)
    return ["queries.csv", "env1.json"]


def cli(*args):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)


def lines(folder):
    """results.jsonl without the times, which differ from run to run."""
    out = []
    with open(os.path.join(folder, "results.jsonl")) as f:
        for line in f:
            j = json.loads(line)
            j.pop("time_ms", None)
            j.pop("cspace_ms", None)
            j.pop("line_hash", None)  # (it seals the times too)
            out.append(j)
    return out


def counts(summary):
    return [summary.items, summary.ok, summary.no_path, summary.bad_input, summary.timeout, summary.internal_error]


def test_results_equal_the_cli(inputs):
    r = cli("batch", *inputs, "--out", "cli", "--jobs", "2", "--svg", "--compare-optimal", "--seed", "5", *FAST_FLAGS)
    s = psoplan.batch(inputs, "py", jobs=2, svg=True, compare_optimal=True, seed=5, **FAST)
    assert r.returncode == 2, r.stderr  # the gravest status: bad input
    assert s.status == "bad_input"
    assert counts(s) == [6, 4, 1, 1, 0, 0]
    assert lines("py") == lines("cli")
    # every other file byte for byte: batch.json (settings, input hashes), each .wkt and .svg
    names = sorted(os.listdir("cli"))
    assert sorted(os.listdir("py")) == names
    assert sum(n.endswith(".svg") for n in names) == 5 and sum(n.endswith(".wkt") for n in names) == 4
    for name in names:
        if name != "results.jsonl":
            assert open(os.path.join("py", name), "rb").read() == open(os.path.join("cli", name), "rb").read(), name
    # the CLI's table row, but for the time columns (from median plan ms on)
    row = r.stdout.splitlines()[2].split(" | ")
    assert row[:8] == s.table.splitlines()[2].split(" | ")[:8]
    assert s.median_gap is not None and s.max_gap >= s.median_gap >= 0
    assert [j["status"] for j in s.results()] == ["ok", "ok", "ok", "bad_input", "no_path", "ok"]
    assert "items=6, ok=4" in repr(s) and "status='bad_input'" in repr(s)


def test_obstacles_and_overrides_equal_the_cli(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = cli("batch", os.path.join(DATA, "endpoints.csv"), "--obstacles", os.path.join(DATA, "obstacles.wkt"),
            "--radius", "0.1", "--planner", "visibility", "--out", "cli")
    s = psoplan.batch(os.path.join(DATA, "endpoints.csv"), "py", obstacles=os.path.join(DATA, "obstacles.wkt"),
                      robot_radius=0.1, planner="visibility")
    assert r.returncode == 0, r.stderr
    assert counts(s) == [3, 3, 0, 0, 0, 0]
    assert lines("py") == lines("cli")
    assert open("py/batch.json").read() == open("cli/batch.json").read()


def test_shards_merged_equal_the_whole(inputs):
    whole = psoplan.batch(inputs, "whole", jobs=2, **FAST)
    shards = []
    for k in range(3):
        s = psoplan.batch(inputs, f"shard{k}", shard=(k, 3), **FAST)
        assert s.items == len(range(k, 6, 3))
        shards.append(f"shard{k}")
    assert psoplan.batch(inputs, "text_shard", shard="1/3", **FAST).items == 2  # "K/N" as the CLI takes it
    merged = psoplan.merge(reversed(shards), "merged")
    assert counts(merged) == counts(whole)
    assert merged.seconds is None and merged.peak_rss_mb is None
    assert lines("merged") == lines("whole")
    # as `psoplan merge` merges them
    r = cli("merge", *shards, "--out", "cli_merged")
    assert r.returncode == 2, r.stderr
    assert lines("cli_merged") == lines("merged")
    assert open("cli_merged/batch.json").read() == open("merged/batch.json").read()


def test_resume_skips_done_items(inputs):
    first = psoplan.batch(inputs, "out", **FAST)
    again = psoplan.batch(inputs, "out", resume=True, **FAST)
    # the planned items are kept; the bad input is planned again
    assert (again.skipped, again.replanned) == (first.items - 1, 1)
    assert counts(again) == counts(first)
    # a new row: only it is planned (its time is the only new one)
    # a new row (before env1.json): only it and the bad input planned; the planned lines kept
    # whole, their times too, but for env1.json's index, which is one more now
    def planned():
        return {j["id"]: j for j in (json.loads(line) for line in open("out/results.jsonl")) if "time_ms" in j}
    before = planned()
    with open("queries.csv", "a") as f:
        f.write("obstacles.wkt,0,0,5,2,0.1\n")
    grown = psoplan.batch(inputs, "out", resume=True, **FAST)
    assert (grown.items, grown.skipped, grown.replanned) == (first.items + 1, first.items - 1, 1)
    after = planned()
    assert len(before) == first.items - 1 and len(after) == first.items
    assert after["env1.json"]["index"] == before["env1.json"]["index"] + 1
    for item in before:
        # (the line_hash seals the index too)
        assert {**after[item], "index": None, "line_hash": None} == {**before[item], "index": None, "line_hash": None}
    assert [j["index"] for j in lines("out")] == list(range(first.items + 1))


def test_an_incomplete_shard_is_refused_or_marked(inputs):
    for k in range(2):
        psoplan.batch(inputs, f"shard{k}", shard=(k, 2), **FAST)
    with open("shard1/results.jsonl") as f:
        first = f.readline()
    with open("shard1/results.jsonl", "w") as f:
        f.write(first + first[:40])  # stopped while it wrote its second line
    with pytest.raises(psoplan.InputError, match=r"merge: incomplete: shard1 lacks 2 of 3 items"):
        psoplan.merge(["shard0", "shard1"], "merged")
    assert not os.path.exists("merged")
    with pytest.warns(psoplan.InputWarning, match="merged is incomplete: 2 items"):
        m = psoplan.merge(["shard0", "shard1"], "merged", allow_incomplete=True)
    assert (m.items, m.missing, m.missing_shards) == (4, 2, 0)
    assert len(json.load(open("merged/batch.json"))["incomplete"]["missing_items"]) == 2


def test_a_full_disk_stops_the_batch_and_resume_completes_it(inputs):
    os.mkdir("full")
    os.symlink("/dev/full", "full/results.jsonl")
    with pytest.raises(OSError, match=r"full/results.jsonl: cannot write file: No space left on device \(the batch"):
        psoplan.batch(inputs, "full", **FAST)
    with pytest.raises(psoplan.InputError, match=r"full/results.jsonl: not a regular file \(a character device\)"):
        psoplan.batch(inputs, "full", resume=True, **FAST)
    os.remove("full/results.jsonl")
    assert psoplan.batch(inputs, "full", resume=True, **FAST).items == 6


def test_bad_input_raises_input_error_naming_the_file(inputs):
    with open("bad.csv", "w") as f:
        f.write("start_x,start_y\n0,0\n")
    with pytest.raises(psoplan.InputError, match=r"bad\.csv: header: missing column \"obstacles\""):
        psoplan.batch("bad.csv", "never")
    assert not os.path.exists("never")
    with pytest.raises(FileNotFoundError):
        psoplan.batch("missing.csv", "never")
    with pytest.raises(psoplan.InputError, match=r"^shard 3/3: expected K/N with 0 <= K < N"):
        psoplan.batch(inputs, "never", shard=(3, 3))
    with pytest.raises(psoplan.InputError, match=r"^planner: unknown planner rrt"):
        psoplan.batch(inputs, "never", planner="rrt")
    with pytest.raises(TypeError, match=r"batch\(\) got an unexpected keyword argument 'particle'"):
        psoplan.batch(inputs, "never", particle=3)
    with pytest.raises(psoplan.InputError, match=r"^time_limit_ms: -1 is not a time limit"):
        psoplan.batch(inputs, "never", time_limit_ms=-1)
    with pytest.raises(psoplan.InputError, match=r"^disk_sides 2: disk sides must be 3 \.\.\. 4096"):
        psoplan.batch(inputs, "never", disk_sides=2)
    with pytest.raises(psoplan.InputError, match=r"^jobs: expected 1 \.\.\. 1024"):
        psoplan.batch(inputs, "never", jobs=5000)
    assert not os.path.exists("never")
    # resume over other settings: refused, the earlier results untouched
    psoplan.batch(inputs, "out", **FAST)
    kept = open("out/results.jsonl").read()
    with pytest.raises(psoplan.InputError, match=r"^resume: out/batch\.json: planned with other settings: seed was 1, "
                                                 r"now 2 \(run without resume, or with the same settings\)"):
        psoplan.batch(inputs, "out", resume=True, seed=2, **FAST)
    assert open("out/results.jsonl").read() == kept
    # merge: a folder without results, and shards planned differently
    os.mkdir("empty")
    with pytest.raises(psoplan.InputError, match=r"empty/results\.jsonl: cannot read file: no results here"):
        psoplan.merge(["empty"], "m")
    psoplan.batch(inputs, "seed2", seed=2, **FAST)
    with pytest.raises(psoplan.InputError, match=r"seed2/batch\.json: planned with other settings than out/batch\.json"):
        psoplan.merge(["out", "seed2"], "m")
    assert not os.path.exists("m")


def test_warnings_are_input_warnings(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "z.wkt").write_text("POLYGON Z ((1 1 0, 2 1 0, 2 2 0, 1 2 0, 1 1 0))\n")
    (tmp_path / "q.csv").write_text("obstacles,start_x,start_y,goal_x,goal_y,radius\nz.wkt,0,0,3,3,0.1\nz.wkt,0,0,3,2,0.1\n")
    with pytest.warns(psoplan.InputWarning, match="z coordinates ignored") as record:
        s = psoplan.batch("q.csv", "out", jobs=2, planner="visibility")
    assert s.ok == 2
    assert len([w for w in record if "z coordinates" in str(w.message)]) == 1  # one world, built once


# Run in its own interpreter: were the GIL held, this thread could not run at all, and the test
# would hang instead of failing.
GIL_CHECK = r"""
import errno, os, sys, threading, time
import psoplan
result = {}

def run():
    try:
        result["summary"] = psoplan.batch(["s.json", "s.json"], "out", jobs=2, planner="visibility")
    except Exception as e:  # reported below, not lost in the thread
        result["error"] = e

worker = threading.Thread(target=run)
worker.start()
fed = 0
while worker.is_alive():
    try:
        fd = os.open("obstacles.wkt", os.O_WRONLY | os.O_NONBLOCK)
    except OSError as e:  # no reader yet
        assert e.errno == errno.ENXIO
        time.sleep(0.01)
        continue
    os.write(fd, b"POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n")
    os.close(fd)
    fed += 1
    time.sleep(0.05)  # a pause, so that the reader sees the end of the file before the next writer opens
worker.join()
print(result.get("error"), result["summary"].ok if "summary" in result else None, fed)
"""


def test_batch_releases_the_gil(tmp_path):
    """The scenario's obstacle file is a FIFO that only the main thread writes: the batch (which
    reads it on another thread, to hash it and to build its world) can finish only while the main
    thread runs Python, that is, when psoplan.batch does not hold the GIL."""
    os.mkfifo(tmp_path / "obstacles.wkt")
    (tmp_path / "s.json").write_text(json.dumps({"obstacles": "obstacles.wkt", "start": [0, 0], "goal": [3, 3],
                                                 "robot_radius": 0.1}))
    try:
        r = subprocess.run([sys.executable, "-c", GIL_CHECK], cwd=tmp_path, capture_output=True, text=True,
                           timeout=120)  # (a bound on a hang, not a measure)
    except subprocess.TimeoutExpired:
        pytest.fail("psoplan.batch holds the GIL: the FIFO it reads was never written")
    assert r.returncode == 0, r.stderr
    error, ok, fed = r.stdout.split()
    assert (error, ok) == ("None", "1")  # the same scenario twice is one item
    assert int(fed) >= 2  # read to hash it, and to build its world


def test_two_python_threads_batch_at_once(inputs):
    summaries = {}
    threads = [threading.Thread(target=lambda k=k: summaries.update({k: psoplan.batch(inputs, f"t{k}", jobs=2, **FAST)}))
               for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(120)
    assert not any(t.is_alive() for t in threads)
    assert counts(summaries[0]) == counts(summaries[1]) == [6, 4, 1, 1, 0, 0]
    assert lines("t0") == lines("t1")
