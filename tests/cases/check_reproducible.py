#!/usr/bin/env python3
"""Reproducible runs (issue 14): the same input run twice gives the same
history, bit for bit, apart from the wall times. No numerical decision may
depend on a clock (the renewal rule of LinearSolvers.cpp decides on modelled
costs). Also compares the increment log's residuals and the linear-solver
counts of summary.json.

usage: check_reproducible.py RHIZO CASE WORK
"""
import json, os, shutil, subprocess, sys

rhizo, case, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
runs = []
for k in (1, 2):
    out = os.path.join(work, f"run{k}")
    subprocess.run([rhizo, "run", case, "--out", out], check=True, stderr=subprocess.DEVNULL)
    lines = open(os.path.join(out, "history.csv")).read().splitlines()
    header = lines[0].split(",")
    keep = [i for i, c in enumerate(header) if c != "wall_seconds"]
    rows = [[r.split(",")[i] for i in keep] for r in lines]
    summary = json.load(open(os.path.join(out, "summary.json")))
    runs.append((rows, [e["residuals"] for e in summary["increment_log"]], summary["timings"]["linear_methods"]))
(a, ra, la), (b, rb, lb) = runs
assert len(a) == len(b), f"{len(a)} and {len(b)} history lines"
for i, (x, y) in enumerate(zip(a, b)):
    assert x == y, f"history line {i + 1} differs:\n{x}\n{y}"
assert ra == rb, "the residual histories differ"
assert la == lb, f"linear solves differ: {la} and {lb}"
print(f"two runs identical: {len(a) - 1} increments, linear solves {la}")
