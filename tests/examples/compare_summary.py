#!/usr/bin/env python3
"""Compares a run's summary.json with a committed answer file, field by field (numdiff-style).

  compare_summary.py SUMMARY.json ANSWER.json [--skip GLOB ...]

The answer file holds
  "source":     where its values come from;
  "expected":   the values (any subset of summary.json's tree);
  "tolerances": a list of rules {"path": GLOB, ...}; the first whose glob matches a value's
                dotted path ("nodes.5.peak_accel_g", "cushions.2.stop_time") decides:
                  "rel" and "abs":  |actual - expected| <= abs + rel * |expected|
                  "max":            actual <= max (the expected value is not used)
                  "skip": true      not compared
                Strings, booleans and null compare exactly; lists must have the same length.
--skip GLOB adds a rule {"path": GLOB, "skip": true} before the answer's own (a run of the
example by another integrator: "integrator" and "model.*" name that run, not the results).
Prints every difference and exits 1 if there is one.
"""
import fnmatch
import json
import sys


def rule_for(path, rules):
    for r in rules:
        if fnmatch.fnmatchcase(path, r["path"]):
            return r
    return {"rel": 0.0, "abs": 0.0}


def compare(actual, expected, path, rules, problems):
    rule = rule_for(path, rules)
    if rule.get("skip"):
        return
    if isinstance(expected, dict):
        if not isinstance(actual, dict):
            problems.append(f"{path}: expected an object, got {actual!r}")
            return
        for k, v in expected.items():
            p = f"{path}.{k}" if path else k
            if k not in actual:
                problems.append(f"{p}: missing")
            else:
                compare(actual[k], v, p, rules, problems)
    elif isinstance(expected, list):
        if not isinstance(actual, list) or len(actual) != len(expected):
            problems.append(f"{path}: expected a list of {len(expected)}, got {actual!r}"[:200])
            return
        for i, (a, e) in enumerate(zip(actual, expected)):
            compare(a, e, f"{path}.{i}", rules, problems)
    elif isinstance(expected, bool) or expected is None or isinstance(expected, str):
        if actual != expected:
            problems.append(f"{path}: expected {expected!r}, got {actual!r}")
    else:
        if isinstance(actual, bool) or not isinstance(actual, (int, float)):
            problems.append(f"{path}: expected a number, got {actual!r}")
            return
        if "max" in rule:
            if not actual <= rule["max"]:
                problems.append(f"{path}: {actual!r} is above {rule['max']!r}")
            return
        bound = rule.get("abs", 0.0) + rule.get("rel", 0.0) * abs(expected)
        if not abs(actual - expected) <= bound:
            problems.append(f"{path}: {actual!r} differs from {expected!r} by {abs(actual - expected):.3g} "
                            f"(allowed {bound:.3g}, rule {rule['path']})")


def main():
    args = sys.argv[1:]
    skips = []
    while "--skip" in args:
        i = args.index("--skip")
        if i + 1 >= len(args):
            sys.exit(__doc__)
        skips.append({"path": args[i + 1], "skip": True})
        del args[i:i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    with open(args[0]) as f:
        actual = json.load(f)
    with open(args[1]) as f:
        answer = json.load(f)
    problems = []
    compare(actual, answer["expected"], "", skips + answer["tolerances"], problems)
    for p in problems:
        print(f"{args[0]}: {p}")
    if problems:
        sys.exit(1)
    print(f"{args[0]}: matches {args[1]}")


if __name__ == "__main__":
    main()
