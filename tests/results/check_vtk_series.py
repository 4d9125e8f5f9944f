"""Reads a dropgrid ParaView series with VTK's own XML readers (python3-vtk9) and checks it
against the run's history.csv and against statics.

Usage: check_vtk_series.py DROPGRID MODEL WORKDIR

Runs `dropgrid run MODEL --out WORKDIR --vtk --vtk-every 10` on the M37 model, then:
- drop.pvd lists every 10th history row, at the rows' times, a frame and a pads file each;
- every file opens with vtkXMLUnstructuredGridReader / vtkXMLPolyDataReader, with one point per
  node, one line per member, one vertex per pad, and the documented arrays and sizes;
- at t = 0.02 s the displacement, velocity and acceleration of every output node and the force
  and crush of every pad equal history.csv's values (Float32: relative 1e-6 of the column's
  largest magnitude);
- the bending moment of the massless 10-in cantilever that carries M5 equals the statics of its
  tip load, M = m5 |a5 + g| x 10 in (the beam has no mass, so its shear is the force that
  accelerates M5), to 1e-4 (Float32 rounding of a, then of M).
"""
import csv
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import vtk
from vtk.util.numpy_support import vtk_to_numpy

dropgrid, model, work = sys.argv[1:4]
out = os.path.join(work, "run")
subprocess.run([dropgrid, "run", model, "--out", out, "--vtk", "--vtk-every", "10", "-q"], check=True)

with open(os.path.join(out, "history.csv")) as f:
    rows = list(csv.DictReader(f))
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


pvd = ET.parse(os.path.join(out, "vtk", "drop.pvd")).getroot()
datasets = pvd.find("Collection").findall("DataSet")
frames = [d for d in datasets if d.get("part") == "0"]
pads = [d for d in datasets if d.get("part") == "1"]
expected_rows = list(range(0, len(rows), 10))
check(len(frames) == len(expected_rows) and len(pads) == len(expected_rows),
      f"{len(frames)} frames / {len(pads)} pad files, expected {len(expected_rows)}")
for d, k in zip(frames, expected_rows):
    check(abs(float(d.get("timestep")) - float(rows[k]["t"])) < 1e-12, f"frame time {d.get('timestep')} vs row {k}")

NODES, MEMBERS, PADS = 9, 6, 5  # the M37 model file


def read(path, reader_type):
    r = reader_type()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def arrays(data):
    return {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)) for i in range(data.GetNumberOfArrays())}


for d in frames:
    g = read(os.path.join(out, "vtk", d.get("file")), vtk.vtkXMLUnstructuredGridReader)
    check(g.GetNumberOfPoints() == NODES and g.GetNumberOfCells() == MEMBERS, f"{d.get('file')}: sizes")
    check(all(g.GetCellType(c) == vtk.VTK_LINE for c in range(g.GetNumberOfCells())), f"{d.get('file')}: cell types")
    pd, cd = arrays(g.GetPointData()), arrays(g.GetCellData())
    for name, shape in [("displacement", (NODES, 3)), ("velocity", (NODES, 3)), ("acceleration_g", (NODES,)),
                        ("rotation", (NODES, 3)), ("node_id", (NODES,))]:
        check(name in pd and pd[name].shape == shape, f"{d.get('file')}: point array {name}")
    for name, shape in [("bending_moment", (MEMBERS,)), ("torque", (MEMBERS,)), ("end_moments", (MEMBERS, 2)),
                        ("member", (MEMBERS,))]:
        check(name in cd and cd[name].shape == shape, f"{d.get('file')}: cell array {name}")
for d in pads:
    p = read(os.path.join(out, "vtk", d.get("file")), vtk.vtkXMLPolyDataReader)
    check(p.GetNumberOfPoints() == PADS and p.GetNumberOfVerts() == PADS, f"{d.get('file')}: sizes")
    pd = arrays(p.GetPointData())
    for name in ["force", "crush", "displacement", "node_id"]:
        check(name in pd, f"{d.get('file')}: point array {name}")

# Values at t = 0.02 s (row 200).
k = 200
row = rows[k]
frame = [d for d in frames if abs(float(d.get("timestep")) - 0.02) < 1e-12]
check(len(frame) == 1, "no frame at t = 0.02")
if frame:
    g = read(os.path.join(out, "vtk", frame[0].get("file")), vtk.vtkXMLUnstructuredGridReader)
    pd, cd = arrays(g.GetPointData()), arrays(g.GetCellData())
    gravity = 386.04
    scale = {q: max(abs(float(r[c])) for r in rows for c in r if c.startswith(q + "_")) for q in "wva"}
    for i, node in enumerate(pd["node_id"]):
        if f"w_{node}" not in row:
            continue
        for q, value in [("w", pd["displacement"][i, 2]), ("v", pd["velocity"][i, 2]),
                         ("a", pd["acceleration_g"][i] * gravity)]:
            ref = float(row[f"{q}_{node}"])
            check(abs(value - ref) <= 1e-6 * scale[q], f"node {node} {q}: vtk {value} vs history {ref}")
    # Member 0 joins M5 (node 5) to M1: a massless cantilever of 10 in with M5 at its tip.
    a5 = float(row["a_5"])
    statics = 0.6 / gravity * abs(a5 + gravity) * 10.0
    check(abs(cd["bending_moment"][0] - statics) <= 1e-4 * statics,
          f"cantilever moment {cd['bending_moment'][0]} vs statics {statics}")
    p = read(os.path.join(out, "vtk", frame[0].get("file").replace("frame_", "pads_").replace(".vtu", ".vtp")),
             vtk.vtkXMLPolyDataReader)
    pd = arrays(p.GetPointData())
    for i, node in enumerate(pd["node_id"]):
        for q, name in [("force", "cushion_force"), ("crush", "cushion_crush")]:
            ref = float(row[f"{name}_{node}"])
            check(abs(pd[q][i] - ref) <= 1e-6 * max(1.0, abs(ref)), f"pad {node} {q}: vtk {pd[q][i]} vs history {ref}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"vtk series OK: {len(frames)} frames")
