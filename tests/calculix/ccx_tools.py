"""Shared by the CalculiX cross-checks (check_calculix.py, check_calculix_drop.py): running
dropgrid and ccx, reading ccx's .dat, measuring the torsional stiffness of an exported section
with ccx's bricks, and the frequency comparison of one model. See check_calculix.py for what
the frequencies may differ by, and why.

setup(dropgrid, ccx, work) first; failed checks collect in `failures`.
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys

dropgrid = ccx = work = None
failures = []
FREQ = re.compile(r"^\s+(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$")


def setup(dropgrid_exe, ccx_exe, work_dir):
    global dropgrid, ccx, work
    dropgrid, ccx, work = dropgrid_exe, ccx_exe, work_dir
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)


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


def calibrated_gj(name, kind, data, e, nu):
    """The torsional stiffness of one exported section (ccx's SECTION=kind with its data line) as
    ccx's beams have it."""
    size = 2 * data[0] if kind == "PIPE" else max(data[:2])  # the section's outer size
    length, arm = 100 * size, 20 * size
    side = 0.05 * arm
    outer = size ** 4 / 12 if kind == "PIPE" else data[0] * data[1] ** 3 / 12  # I of the section's outline
    e_arm = 1e4 * e * outer / (side ** 4 / 12)  # arms 1e4 times as stiff in bending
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
*BEAM SECTION,ELSET=Eb,MATERIAL=S,SECTION={kind}
{",".join(g(v) for v in data)}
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


def torsion_settings(export_text, shear_moduli=None):
    """--set arguments giving each exported section with torsion the GJ that ccx's beams have:
    GJ itself for a section of given rigidities, J = GJ / G for one of a material (the shape
    exported as itself, or a section named in shear_moduli with its material's G)."""
    settings = []
    for sec, kind, data, e, nu, what in re.findall(r"note: sections\.(\S+): SECTION=(\S+) (\S+), E = (\S+), nu = (\S+) \(([^)]*)\)", export_text):
        if "twist held" in what:
            continue
        gj = calibrated_gj(sec, kind, [float(v) for v in data.split(",")], float(e), float(nu))
        if what == "the shape's own":
            settings.append(f"sections.{sec}.J={gj / (float(e) / (2 * (1 + float(nu))))!r}")
        elif shear_moduli and sec in shear_moduli:
            settings.append(f"sections.{sec}.J={gj / shear_moduli[sec]!r}")
        else:
            settings.append(f"sections.{sec}.GJ={gj!r}")
    return settings


def frequency_case(name, model, n, export_args=(), check_it=True, shear_moduli=None):
    """Checks the model's frequencies against ccx's (only prints them without check_it); returns
    the largest relative difference (with ccx's torsion)."""
    inp = os.path.join(work, name + ".inp")
    text = run(dropgrid, "export", "inp", model, "-o", inp, "--modes", str(n + 3), *export_args)
    phi = float(re.search(r"largest shear parameter of the bricks' beams (\S+)", text).group(1))
    ours = dropgrid_frequencies(model, n)
    theirs = ccx_frequencies(name)
    settings = torsion_settings(text, shear_moduli)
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
        if check_it:
            check(abs(t * t - d * d) <= 2 * tol * d * d + noise2, f"{name}: mode {i + 1}: ccx {t} Hz, dropgrid {d} Hz (tolerance {tol}, noise {noise2})")
    return worst
