#!/usr/bin/python3
"""Checks the `timings` block of a run's summary.json.

Usage: check_summary.py SUMMARY_JSON [--method NAME ...]
Every linear solve is counted under exactly one method (the counts in
timings.linear_methods sum to timings.linear_solves), and each NAME given is
among the methods used. Exits 0, or prints what is wrong and exits 1.
"""
import json
import sys


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    with open(argv[1]) as f:
        summary = json.load(f)
    problems = []
    t = summary.get("timings")
    if not isinstance(t, dict):
        problems.append("no timings block")
    else:
        methods = t.get("linear_methods", {})
        if sum(methods.values()) != t.get("linear_solves"):
            problems.append(f"linear_methods {methods} do not sum to linear_solves = {t.get('linear_solves')}")
        wanted = [argv[i + 1] for i, a in enumerate(argv) if a == "--method" and i + 1 < len(argv)]
        for name in wanted:
            if methods.get(name, 0) < 1:
                problems.append(f"method '{name}' not used (used: {methods})")
    if problems:
        print("\n".join(problems))
        return 1
    print(f"summary ok: {t['linear_solves']} solves, {t['linear_methods']}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
