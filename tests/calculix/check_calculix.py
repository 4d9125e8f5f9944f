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
import json
import math
import os
import re
import shutil
import subprocess
import sys

dropgrid, ccx, source, work = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []
FREQ = re.compile(r"^\s+(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$")


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def run(*args, cwd=None):
    r = subprocess.run(list(args), capture_output=True, text=True, cwd=cwd)
    if r.returncode != 0:
        sys.exit(f"{' '.join(args)} failed ({r.returncode}): {r.stdout}\n{r.stderr}")
    return r.stdout


def ccx_frequencies(job):
    """The cycles/time column of the .dat's eigenvalue table."""
    run(ccx, job, cwd=work)
    out, table = [], False
    for line in open(os.path.join(work, job + ".dat")):
        if "E I G E N V A L U E   O U T P U T" in line:
            table = True
        elif "P A R T I C I P A T I O N" in line:
            break
        elif table and (m := FREQ.match(line)):
            out.append(float(m.group(4)))
    return out


def g(v):
    """A number as ccx reads it: at most 20 characters, always with a point."""
    t = f"{v:.12g}"
    return t if any(c in t for c in ".e") else t + "."


def calibrated_gj(name, b, h, e, nu):
    """The torsional stiffness of one exported section as ccx's bricks have it."""
    length, arm = 100 * max(b, h), 20 * max(b, h)
    side = 0.05 * arm
    e_arm = 1e4 * e * b * h ** 3 / 12 / (side ** 4 / 12)
    torque_force = 1.0
    deck = f"""*NODE,NSET=Nall
1,0,0,0
2,{g(length / 2)},0,0
3,{g(length)},0,0
4,{g(length)},{g(arm / 2)},0
5,{g(length)},{g(arm)},0
6,{g(length)},{g(-arm / 2)},0
7,{g(length)},{g(-arm)},0
*ELEMENT,TYPE=B32R,ELSET=Eb
1,1,2,3
*ELEMENT,TYPE=B32R,ELSET=Ea
2,3,4,5
3,3,6,7
*BOUNDARY
1,1,6
*MATERIAL,NAME=S
*ELASTIC
{g(e)},{g(nu)}
*MATERIAL,NAME=A
*ELASTIC
{g(e_arm)},0.
*BEAM SECTION,ELSET=Eb,MATERIAL=S,SECTION=RECT
{g(b)},{g(h)}
0,1,0
*BEAM SECTION,ELSET=Ea,MATERIAL=A,SECTION=RECT
{g(side)},{g(side)}
-1,0,0
*STEP
*STATIC
*CLOAD
5,3,{g(torque_force)}
7,3,{g(-torque_force)}
*NODE PRINT,NSET=Nall
U
*END STEP
"""
    job = "twist_" + name
    with open(os.path.join(work, job + ".inp"), "w") as f:
        f.write(deck)
    run(ccx, job, cwd=work)
    w, reading = {}, False
    for line in open(os.path.join(work, job + ".dat")):
        if "displacements" in line:
            reading = True
        elif reading and (m := re.match(r"^\s+(\d+)\s+(\S+)\s+(\S+)\s+(\S+)", line)):
            w[int(m.group(1))] = float(m.group(4))
    twist = (w[5] - w[7]) / (2 * arm)  # rotation about x: w = y theta
    return 2 * torque_force * arm * length / twist


def dropgrid_frequencies(model, n, settings=()):
    out = os.path.join(work, "modes_" + os.path.basename(model))
    args = [dropgrid, "modes", model, "-n", str(n), "--out", out]
    for s in settings:
        args += ["--set", s]
    run(*args)
    return json.load(open(os.path.join(out, "modes.json")))["frequencies_hz"]


def case(name, model, n):
    inp = os.path.join(work, name + ".inp")
    text = run(dropgrid, "export", "inp", model, "-o", inp, "--modes", str(n + 3))
    phi = float(re.search(r"largest shear parameter of the bricks' beams (\S+)", text).group(1))
    ours = dropgrid_frequencies(model, n)
    theirs = ccx_frequencies(name)
    settings = []
    for sec, b, h, e, nu, kind in re.findall(r"note: sections\.(\S+): rectangle b = (\S+), h = (\S+), E = (\S+), nu = (\S+) \((\S+)", text):
        if kind == "EI" and "GJ as the model's" in text.split(f"sections.{sec}:")[1].split("\n")[0]:
            settings.append(f"sections.{sec}.GJ={calibrated_gj(sec, float(b), float(h), float(e), float(nu.rstrip(',')))!r}")
    calibrated = dropgrid_frequencies(model, n, settings) if settings else ours
    # ccx's lowest modes, as many as dropgrid's rigid ones, are the rigid modes: they come out near
    # rather than at zero, and that eigenvalue noise of its solver (its f² there) is an absolute
    # error every other eigenvalue may carry too.
    rigid = sum(1 for f in ours if f == 0)
    noise2 = max([f * f for f in theirs[:rigid]], default=0.0)
    check(all(f < 0.5 * ours[rigid] for f in theirs[:rigid]), f"{name}: ccx's lowest {rigid} modes {theirs[:rigid]} are not rigid")
    pairs = list(zip(range(rigid, len(ours)), theirs[rigid:]))
    check(len(pairs) == len(ours) - rigid, f"{name}: ccx gives {len(theirs)} modes")
    tol = 2 * phi + 1e-3
    raw = max(abs(t / ours[i] - 1) for i, t in pairs)
    worst = max(abs(t / calibrated[i] - 1) for i, t in pairs)
    print(f"{name}: {len(pairs)} elastic modes, largest difference {raw:.2e} as exported, {worst:.2e} with ccx's torsion "
          f"(tolerance {tol:.1e} on f, plus ccx's rigid-mode noise {math.sqrt(noise2):.2g} Hz on f²); "
          f"{', '.join(settings) or 'no torsion to calibrate'}")
    for i, t in pairs:
        d = calibrated[i]
        check(abs(t * t - d * d) <= 2 * tol * d * d + noise2, f"{name}: mode {i + 1}: ccx {t} Hz, dropgrid {d} Hz (tolerance {tol}, noise {noise2})")


grid = os.path.join(work, "grid_4x3.yaml")
run(dropgrid, "generate", "grid", "--nx", "4", "--ny", "3", "-o", grid)
ladder = os.path.join(work, "ladder.yaml")
run(dropgrid, "generate", "ladder", "-o", ladder)
case("grid_4x3", grid, 9)
case("m37", os.path.join(source, "examples", "m37", "m37.yaml"), 8)
case("ladder", ladder, 12)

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
