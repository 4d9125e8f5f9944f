"""Checks `dropgrid plot` on real runs, reading the pictures back with independent tools (VTK's
PNG reader, Python's XML parser).

Usage: check_plots.py DROPGRID RUN_A RUN_B WORKDIR   (RUN_A, RUN_B: run folders of M37 with
and without M7)

- PNG: the requested size (1000 x 560, the chart default), not blank: the plot area holds at
  least as many distinct line colours as lines (gnuplot's default palette);
- SVG: valid XML, one legend entry per requested node, with the given titles, and one plotted
  line per node with at least one point per history row;
- overlay of two runs: one line per run and node, titled with the run folder's name;
- acceleration is drawn in g: the SVG's y tick labels span the peak g of summary.json (a plot in
  in/s^2 would have ticks in the thousands).
"""
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import vtk
from vtk.util.numpy_support import vtk_to_numpy

dropgrid, run_a, run_b, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def plot(*args):
    subprocess.run([dropgrid, "plot", *args], check=True, stdout=subprocess.DEVNULL)


# PNG of the acceleration of nodes 1, 2, 5.
png = os.path.join(work, "a.png")
plot(run_a, "--nodes", "1,2,5", "-o", png)
r = vtk.vtkPNGReader()
r.SetFileName(png)
r.Update()
img = r.GetOutput()
nx, ny, _ = img.GetDimensions()
check((nx, ny) == (1000, 560), f"PNG size {nx} x {ny}")
pixels = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3]
colours = {tuple(p) for p in pixels[::7]}
check(len(colours) > 3, f"PNG has {len(colours)} colours: blank?")
saturated = {c for c in colours if max(c) - min(c) > 80}  # the coloured lines, not grey text/grid
check(len(saturated) >= 3, f"PNG has {len(saturated)} saturated colours for 3 lines")

# SVG of the same, read as XML.
svg = os.path.join(work, "a.svg")
plot(run_a, "--nodes", "1,2,5", "-o", svg)
root = ET.parse(svg).getroot()
texts = ["".join(t.itertext()).strip() for t in root.iter() if t.tag.endswith("text")]
for n in ["node 1", "node 2", "node 5"]:
    check(n in texts, f"SVG legend lacks '{n}'")
check("acceleration (g)" in texts, "SVG y label is not 'acceleration (g)'")
check("time (ms)" in texts, "SVG x label is not 'time (ms)'")
groups = [g for g in root.iter() if g.tag.endswith("}g") and g.get("id", "").startswith("gnuplot_plot_")]
check(len(groups) == 3, f"SVG has {len(groups)} plotted lines, expected 3")
rows = sum(1 for _ in open(os.path.join(run_a, "history.csv"))) - 1
for g in groups:
    points = sum(len(re.findall(r"-?[\d.]+,-?[\d.]+", p.get("d", ""))) for p in g.iter() if p.tag.endswith("}path"))
    check(points >= rows, f"{g.get('id')}: {points} points for {rows} history rows")
ticks = [float(t) for t in texts if re.fullmatch(r"-?\d+(\.\d+)?", t)]
with open(os.path.join(run_a, "summary.json")) as f:
    summary = json.load(f)
peak = max(summary["nodes"][n]["peak_accel_g"] for n in ["1", "2", "5"])
check(ticks and max(ticks) >= peak and max(ticks) < 3 * peak, f"y ticks {ticks} do not span the peak {peak} g")

# Overlay of two runs, pad forces.
over = os.path.join(work, "overlay.svg")
plot(run_a, run_b, "--quantity", "force", "--nodes", "1,3", "-o", over)
texts = ["".join(t.itertext()).strip() for t in ET.parse(over).getroot().iter() if t.tag.endswith("text")]
for run in [run_a, run_b]:
    for n in ["1", "3"]:
        title = f"{os.path.basename(run)}: pad {n}"
        check(title in texts, f"overlay legend lacks '{title}'")
check("pad force (lbf)" in texts, "overlay y label is not 'pad force (lbf)'")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("plots OK")
