#!/usr/bin/env python3
"""`dropgrid export inp` against CalculiX's own frequencies (issue 18).

usage: check_calculix.py DROPGRID CCX SOURCE_DIR WORK_DIR

For the 4 x 3 benchmark grid, the report's M37 model and the default ladder frame: export the
model, run `ccx` on it, read its .dat frequencies and compare them with `dropgrid modes`.

What the difference may be, derived here rather than assumed:
- CalculiX expands each beam (B32R) into one 20-node brick of the exported rectangle. Its bending
  is Euler-Bernoulli's up to shear: the exporter makes every member's Timoshenko parameter
  phi = 12 E I / (kappa G A L²) at most 1e-2 (it prints the largest), so bending-dominated
  frequencies may fall by phi / 2 at most.
- One brick across a section does not twist as St Venant's rectangle does. The torsional stiffness
  of each exported section is therefore measured with ccx itself: a cantilever of that section,
  100 section depths long, twisted at its tip by a couple on stiff arms (T = 2 P a, twist from the
  arms' ends). `dropgrid modes` then runs with each section's GJ set to what ccx's bricks give.
- ccx's rigid modes come out near zero rather than at zero; their f² is an absolute error of its
  eigenvalues, which matters for the soft twisting modes of a frame.
- Where members of different directions meet, ccx joins their bricks' end sections in a rigid
  knot, which holds the warping of a twisting section there; the cantilever of the calibration
  has it held at both ends too, but over its own length. What is left is of the order of
  (h / L)², the order of phi: measured, 1.2e-2 on the ladder's twisting mode (phi 1e-2), below
  2.1e-3 on every other mode.
- So every elastic frequency must agree within tol = 2 phi + 1e-3 on f (on f², 2 tol plus that
  noise); the 1e-3 is the calibration's own arms and clamp, and the bricks' bending, measured at
  4e-4 on the M37 model.
The raw difference, before the torsion is calibrated, is printed for the record.
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ccx_tools import check, failures, frequency_case, run, setup  # noqa: E402

dropgrid, ccx, source, work = sys.argv[1:5]
setup(dropgrid, ccx, work)

grid = os.path.join(work, "grid_4x3.yaml")
run(dropgrid, "generate", "grid", "--nx", "4", "--ny", "3", "-o", grid)
ladder = os.path.join(work, "ladder.yaml")
run(dropgrid, "generate", "ladder", "-o", ladder)
frequency_case("grid_4x3", grid, 9)
frequency_case("m37", os.path.join(source, "examples", "m37", "m37.yaml"), 8)
frequency_case("ladder", ladder, 12)


def shaped_frame(path, shear_modulus):
    """A 4 x 3 frame of the three shapes ccx has: pipes and a bar along x, tubes along y, 40 in
    members, 20 lbf at every node."""
    nid = lambda i, j: 4 * j + i + 1  # noqa: E731
    text = ["name: shaped frame", "units: ips", "materials:", f"  steel: {{E: 29.0e6, G: {shear_modulus}}}", "sections:",
            "  pipe: {material: steel, shape: pipe, diameter: 2.5, wall: 0.2}",
            "  box: {material: steel, shape: tube, height: 3.0, width: 1.5, wall: 0.15}",
            "  bar: {material: steel, shape: rectangle, height: 2.0, width: 1.0}", "nodes:"]
    text += [f"  {nid(i, j)}: [{40 * i}, {40 * j}]" for j in range(3) for i in range(4)]
    text += ["members:"]
    text += [f"  - {{nodes: [{nid(i, j)}, {nid(i + 1, j)}], section: {'bar' if j == 1 else 'pipe'}}}" for j in range(3) for i in range(3)]
    text += [f"  - {{nodes: [{nid(i, j)}, {nid(i, j + 1)}], section: box}}" for j in range(2) for i in range(4)]
    text += ["masses:"] + [f"  - {{node: {n}, weight: 20.0}}" for n in range(1, 13)]
    with open(path, "w") as f:
        f.write("\n".join(text) + "\n")
    return path


# Shapes: as their equivalent rectangles (the default), and as ccx's own RECT, BOX and PIPE
# (--sections native). ccx's own sections bend as dropgrid's members only at Poisson's ratio 0
# (G = E / 2), which checks their dimensions and orientation; at steel's 0.29, ccx's frame is up
# to 10 % stiffer (printed, docs/calculix.md).
steel = shaped_frame(os.path.join(work, "shaped.yaml"), 11.2e6)
frequency_case("shaped", steel, 10, shear_moduli=dict.fromkeys(["pipe", "box", "bar"], 11.2e6))
frequency_case("shaped_native_nu0", shaped_frame(os.path.join(work, "shaped_nu0.yaml"), 14.5e6), 10, ["--sections", "native"])
frequency_case("shaped_native_steel", steel, 10, ["--sections", "native"], check_it=False)

# What CalculiX cannot express is one error line, and nothing is written.
bad = os.path.join(work, "bad.inp")
r = subprocess.run([dropgrid, "export", "inp", os.path.join(source, "examples", "truck", "truck.yaml"), "-o", bad],
                   capture_output=True, text=True)
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "releases, joints and rigid end zones" in r.stderr,
      f"truck (riveted joints): exit {r.returncode}, {r.stderr!r}")
check(not os.path.exists(bad), "an export that failed wrote its file")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("calculix checks passed")
