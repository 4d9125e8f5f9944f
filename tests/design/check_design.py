#!/usr/bin/env python3
"""`dropgrid design` from the command line, checked against what the test computes itself.

usage: check_design.py DROPGRID SOURCE_DIR WORK_DIR

1. The M37 model at G = 11 (the report's forces are 12 W, F = W (G + 1)) with a 4,000 psf
   honeycomb in 0.5 in layers:
   - design.csv's tributary weights are the report's free bodies, summed here from its data:
     M1 + M5 = 20.6 on pad A, half of M2 on B, half of M2 and M6 (10 in beyond C) on C, the
     wheels on D and E;
   - every stack's force is one factor times its weight (one scale keeps the balance), its area is
     force / stress, its thickness whole layers, its stroke thickness x 0.7;
   - the stacks' forces balance about the centre of mass, summed here from the model's numbers;
   - the written model runs (`dropgrid run`) with its main masses peaking in [0.95 G, G] and no
     pad bottoming.
2. A G too low for --max-thickness: exit 2, one line that names the least G, nothing written.
3. A stacks file with a word that is not a node id: exit 2, FILE:LINE in the message.
4. The truck example with its pads where every node carries weight (--stacks auto): each stack
   carries its node's own weight, the design is met.
5. The truck with a yield stress its frame exceeds: exit 3, the member named, files written.
"""
import csv
import json
import os
import shutil
import subprocess
import sys

dropgrid, source, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
m37 = os.path.join(source, "examples", "m37", "m37.yaml")
honeycomb = "cushion_materials={paper: {stress: 27.7778, densification_strain: 0.7, layer: 0.5}}"
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def run(*args):
    return subprocess.run([dropgrid, *args], capture_output=True, text=True)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# 1. M37.
out = os.path.join(work, "m37")
r = run("design", m37, "--g", "11", "--out", out, "--set", honeycomb)
check(r.returncode == 0, f"m37 design exit {r.returncode}: {r.stderr}")
pads = rows(os.path.join(out, "design.csv"))
weight_on = {1: 20.0 + 0.6, 3: 30.0 / 2, 4: 30.0 / 2 + 0.6, 13: 10.0, 14: 10.0}
x_of = {1: 0.0, 3: 9.0, 4: 17.0, 13: 0.0, 14: 13.0}
check(sorted(int(p["node"]) for p in pads) == sorted(weight_on), f"pads on {[p['node'] for p in pads]}")
factor = None
for p in pads:
    node = int(p["node"])
    tw, force, area, thick = (float(p[k]) for k in ("tributary_weight", "force", "area", "thickness"))
    check(abs(tw - weight_on[node]) < 1e-9, f"pad on {node}: tributary weight {tw}, statics {weight_on[node]}")
    factor = factor or force / tw
    check(abs(force / tw - factor) < 1e-9 * factor, f"pad on {node}: force / weight {force / tw} against {factor}")
    check(abs(area * 27.7778 - force) < 1e-9 * force, f"pad on {node}: area x stress {area * 27.7778} != force {force}")
    check(int(p["layers"]) * 0.5 == thick, f"pad on {node}: {p['layers']} layers, thickness {thick}")
    check(abs(float(p["stroke"]) - 0.7 * thick) < 1e-12, f"pad on {node}: stroke {p['stroke']}")
    check(p["bottomed"] == "0", f"pad on {node} bottomed")
# Balance about the centre of mass (masses at x: M1 0, M5 -10, M2 13, M6 27, M3 0, M4 13).
masses = [(20.0, 0.0), (0.6, -10.0), (30.0, 13.0), (0.6, 27.0), (10.0, 0.0), (10.0, 13.0)]
w = sum(m for m, _ in masses)
cg = sum(m * x for m, x in masses) / w
moment = sum(float(p["force"]) * (x_of[int(p["node"])] - cg) for p in pads)
check(abs(moment) < 1e-9 * w * 30, f"net moment of the stacks about the centre of mass: {moment}")
check(os.path.exists(os.path.join(out, "report.html")), "no report.html")
report = open(os.path.join(out, "report.html")).read()
check("meets its target" in report and "<svg" in report, "report.html: no verdict or no plan view")
rerun = os.path.join(work, "m37_run")
r = run("run", os.path.join(out, "model.yaml"), "--out", rerun, "-q")
check(r.returncode == 0, f"the designed model does not run: {r.stderr}")
summary = json.load(open(os.path.join(rerun, "summary.json")))
for node in ("1", "2", "13", "14"):  # the main masses: at least 10 % of the heaviest node's 30 lb
    g = summary["nodes"][node]["peak_accel_g"]
    check(g <= 11 * (1 + 1e-9), f"node {node} peaks at {g} g in the rerun")
check(max(summary["nodes"][n]["peak_accel_g"] for n in ("1", "2", "13", "14")) >= 0.95 * 11, "no main mass within the band")
check(not any(c["bottomed"] for c in summary["cushions"]), "a designed stack bottoms in the rerun")

# 2. A G too low for the stacks' height: 18 in at 0.7 x 0.9 of 3 in needs G >= 9.53.
out2 = os.path.join(work, "too_low")
r = run("design", m37, "--g", "5", "--max-thickness", "3", "--out", out2, "--set", honeycomb)
lines = r.stderr.strip().splitlines()
check(r.returncode == 2 and len(lines) == 1 and "at least 9.53 g" in r.stderr, f"too low a G: exit {r.returncode}, {r.stderr!r}")
check(not os.path.exists(out2), "too low a G wrote its folder")

# 3. A bad stacks file.
stacks = os.path.join(work, "stacks.txt")
with open(stacks, "w") as f:
    f.write("# pads\n1, 3\n4 x\n")
r = run("design", m37, "--g", "11", "--out", os.path.join(work, "bad"), "--stacks", stacks, "--set", honeycomb)
check(r.returncode == 2 and f"{stacks}:3: 'x' is not a node id" in r.stderr, f"bad stacks file: exit {r.returncode}, {r.stderr!r}")

# 4. The truck, a stack under every node.
out4 = os.path.join(work, "truck")
r = run("design", os.path.join(source, "examples", "truck", "truck.yaml"), "--g", "12", "--stacks", "auto", "--out", out4)
check(r.returncode == 0, f"truck auto design exit {r.returncode}: {r.stderr}")
truck = rows(os.path.join(out4, "design.csv"))
check(len(truck) == 40, f"{len(truck)} stacks under the truck's 40 nodes")
ratios = [float(p["force"]) / float(p["tributary_weight"]) for p in truck]
check(max(ratios) - min(ratios) < 1e-9 * max(ratios), "truck stacks not in proportion to their nodes' weights")

# 5. A frame that yields at the target (the truck's steel given a 3,000 psi yield): exit 3, the
#    member and its margin named, the files written all the same.
out5 = os.path.join(work, "truck_yields")
r = run("design", os.path.join(source, "examples", "truck", "truck.yaml"), "--g", "12", "--out", out5, "-q",
        "--set", "materials.steel.yield=3000")
check(r.returncode == 3 and "yields (margin -" in r.stderr, f"yielding frame: exit {r.returncode}, {r.stderr!r}")
check(all(os.path.exists(os.path.join(out5, f)) for f in ("model.yaml", "design.csv", "report.html")), "yielding frame: files missing")
check("does not meet its target" in open(os.path.join(out5, "report.html")).read(), "yielding frame: the report does not say so")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("design checks passed")
