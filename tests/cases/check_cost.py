#!/usr/bin/env python3
"""Machine-independent cost proxies of a whole run, from summary.json
(issue 14). REGRESSION bounds, not references: the recorded counts of this
code's own runs, loosened, so that a change that makes the run markedly
costlier (more Newton iterations, factorisations or cut-backs) fails here
instead of only in docs/performance.md. The run must also complete.

usage: check_cost.py RHIZO CASE WORK [--mpi MPIEXEC NP] NAME<=BOUND ...
names: increments, newton_iterations, cutbacks, linear_iterations,
       factorisations (linear solves whose method does not reuse factors)
"""
import json, os, re, shutil, subprocess, sys

rhizo, case, work = sys.argv[1:4]
rest = sys.argv[4:]
launcher = []
if rest and rest[0] == "--mpi":
    launcher = [rest[1], "--allow-run-as-root", "--oversubscribe", "-np", rest[2]]
    rest = rest[3:]
shutil.rmtree(work, ignore_errors=True)
subprocess.run(launcher + [rhizo, "run", case, "--out", work], check=True, stderr=subprocess.DEVNULL)
s = json.load(open(os.path.join(work, "summary.json")))
assert s["status"] == "completed", s.get("message")
counts = {k: s[k] for k in ("increments", "newton_iterations", "cutbacks", "linear_iterations")}
counts["factorisations"] = sum(n for m, n in s["timings"]["linear_methods"].items() if "(reused)" not in m)
print("counts:", counts)
failed = False
for bound in rest:
    name, value = re.fullmatch(r"(\w+)<=(\d+)", bound).groups()
    ok = counts[name] <= int(value)
    failed |= not ok
    print(f"{'ok  ' if ok else 'FAIL'} {name} = {counts[name]} <= {value}")
sys.exit(1 if failed else 0)
