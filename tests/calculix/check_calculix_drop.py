#!/usr/bin/env python3
"""`dropgrid export inp --step dynamic` against CalculiX's own drop (issue 18).

usage: check_calculix_drop.py DROPGRID CCX SOURCE_DIR WORK_DIR

Each case is exported twice, at the export's default increment dt and at 2 dt, and run by ccx.
Its w at every printed time is compared with `dropgrid run` (integrator `exact`, whose own error
is far below anything compared here) up to the step's end, the first pad's stop, where the
constant pad forces of the step stop being the drop.

What the difference may be, derived rather than fitted:
- Time. ccx's trapezoidal rule (ALPHA = 0) is of second order, so its error at dt is about
  |u(2 dt) - u(dt)| / 3. With Rayleigh damping ccx also starts from accelerations without the
  damping force (measured: a velocity offset of dt alpha v0 / 2 from the first increment on), an
  error of first order whose size at dt is |u(2 dt) - u(dt)|. Allowed: 2 |u(2 dt) - u(dt)|.
- Model. The bricks' frequencies differ from dropgrid's by at most eps, measured in this run by
  the frequency comparison of the same structure (check_calculix.py explains it; with ccx's
  torsion, which the dropgrid runs here use too). An elastic motion of amplitude A with
  frequencies up to f_top drifts in phase by eps 2 pi f_top t at most, so it may differ by
  eps 2 pi f_top t A; A is the node's largest |w - w_rigid| so far, w_rigid the motion of the
  structure as one rigid body under the same forces (and mass-proportional damping).
- Print. ccx writes 7 significant digits: 1e-6 |w|.
The check is sensitive: the M37 drop without its rotary inertia (a difference of 1e-2 at the
overhangs) must fail it.
"""
import csv
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ccx_tools  # noqa: E402
from ccx_tools import check, failures, frequency_case, run, setup, torsion_settings  # noqa: E402

dropgrid, ccx, source, work = sys.argv[1:5]
setup(dropgrid, ccx, work)
DISPLACEMENTS = re.compile(r"displacements \(vx,vy,vz\) for set NOUT and time\s+(\S+)\n\n((?:\s+\d+\s+\S+\s+\S+\s+\S+\n)+)")


def ccx_histories(jobs):
    """Runs the ccx jobs side by side; for each, {(t, node id): w} from its .dat."""
    procs = [subprocess.Popen([ccx, job], cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True) for job in jobs]
    out = []
    for job, p in zip(jobs, procs):
        log = p.communicate()[0]
        if p.returncode != 0:
            sys.exit(f"ccx {job} failed ({p.returncode}): {log[-2000:]}")
        w = {}
        for t, block in DISPLACEMENTS.findall(open(os.path.join(work, job + ".dat")).read()):
            for line in block.strip().splitlines():
                node, _, _, wz = line.split()
                w[(round(float(t), 9), node)] = float(wz)
        out.append(w)
    return out


def export(name, model, settings, increment=None):
    args = [dropgrid, "export", "inp", model, "-o", os.path.join(work, name + ".inp"), "--step", "dynamic"]
    if increment:
        args += ["--increment", repr(increment)]
    for s in settings:
        args += ["--set", s]
    text = run(*args)
    inp = open(os.path.join(work, name + ".inp")).read()
    step = re.search(r"\*DYNAMIC,DIRECT,ALPHA=0\.\n(\S+),(\S+)\n", inp)
    alpha = re.search(r"\*DAMPING,ALPHA=(\S+),BETA=", inp)
    rigid = re.search(r"decelerates at (\S+) g \(g = (\S+)\)", text)
    return {"dt": float(step.group(1)), "t_end": float(step.group(2)), "v0": float(re.search(r"Nall,3,(\S+)\n", inp).group(1)),
            "alpha": float(alpha.group(1)) if alpha else 0.0, "a": float(rigid.group(1)) * float(rigid.group(2)), "text": text}


def rigid_w(e, t):
    """The structure as one rigid body: w'' = a - alpha w', from w = 0, w' = v0."""
    a, alpha, v0 = e["a"], e["alpha"], e["v0"]
    if alpha == 0:
        return v0 * t + 0.5 * a * t * t
    return a / alpha * t + (v0 - a / alpha) * (1 - math.exp(-alpha * t)) / alpha


def ccx_drop(name, model, settings):
    """The model's drop exported at increments of a quarter and a half of its output interval
    (both print at every output time), run by ccx side by side."""
    interval = float(re.search(r"output_interval:\s*(\S+)", open(model).read()).group(1))
    fine = export(name, model, settings, interval / 4)
    export(name + "_2dt", model, settings, interval / 2)
    fine["w"], fine["w_2dt"] = ccx_histories([name, name + "_2dt"])
    fine["torsion"] = torsion_settings(fine["text"])
    return fine


def compare(name, drop, model, settings, eps, f_top, expect_failure=False):
    """ccx's drop against `dropgrid run` of `model` with the same settings and ccx's torsion;
    returns whether every node kept within the tolerance."""
    out = os.path.join(work, "run_" + name)
    args = [dropgrid, "run", model, "--out", out, "-q", "--set", "analysis.integrator=exact"]
    for s in settings + drop["torsion"]:
        args += ["--set", s]
    run(*args)
    rows = list(csv.DictReader(open(os.path.join(out, "history.csv"))))
    nodes = [k[2:] for k in rows[0] if k.startswith("w_")]
    omega = eps * 2 * math.pi * f_top
    ok, worst, compared = True, {}, 0
    amplitude = dict.fromkeys(nodes, 0.0)
    for r in rows:
        t = float(r["t"])
        if t > drop["t_end"] * (1 + 1e-9):
            break
        key = round(t, 9)
        for n in nodes:
            w = float(r["w_" + n])
            amplitude[n] = max(amplitude[n], abs(w - rigid_w(drop, t)))
            if (key, n) not in drop["w"] or (key, n) not in drop["w_2dt"]:
                continue
            compared += 1
            tol = 2 * abs(drop["w_2dt"][(key, n)] - drop["w"][(key, n)]) + omega * t * amplitude[n] + 1e-6 * abs(w) + 1e-9
            d = abs(drop["w"][(key, n)] - w)
            worst[n] = max(worst.get(n, (0, 0, 0)), (d, tol, t))
            ok = ok and d <= tol
    check(compared >= 100 * len(nodes), f"{name}: only {compared} values compared")
    print(f"{name}: step to {drop['t_end']:.6g} s in increments of {drop['dt']:.3g} s; {'; '.join(drop['torsion']) or 'no torsion to calibrate'}")
    for n, (d, tol, t) in worst.items():
        print(f"  node {n}: largest difference {d:.2e} (tolerance there {tol:.2e}, t = {t:.4g} s)")
    if not expect_failure:
        check(ok, f"{name}: ccx's drop differs from dropgrid's beyond the tolerance")
    return ok


m37 = os.path.join(source, "examples", "m37", "m37.yaml")
grid = os.path.join(work, "grid_4x4.yaml")
run(dropgrid, "generate", "grid", "--nx", "4", "--ny", "4", "--pad-every", "3", "-o", grid)  # pads at the four corners


def top_frequency(model, n):
    return ccx_tools.dropgrid_frequencies(model, n)[-1]


eps_m37 = frequency_case("m37", m37, 8)
eps_grid = frequency_case("grid_4x4", grid, 9)
f_m37, f_grid = top_frequency(m37, 8), top_frequency(grid, 9)

m37_drop = ccx_drop("m37_drop", m37, [])
compare("m37_drop", m37_drop, m37, [], eps_m37, f_m37)
# Mass-proportional damping and a dashpot between the spring-hung mass and its beam node.
damped = ["damping.alpha=20", "dampers=[{nodes: [2, 14], c: 1.0}]"]
compare("m37_damped", ccx_drop("m37_damped", m37, damped), m37, damped, eps_m37, f_m37)
# Rayleigh damping with its stiffness part (the grid's pads are on nodes with mass, where ccx's
# beta K on the full stiffness and dropgrid's on the condensed one are the same damping).
rayleigh = ["damping.ratio=0.02", "damping.f1=61", "damping.f2=365"]
compare("grid_damped", ccx_drop("grid_damped", grid, rayleigh), grid, rayleigh, eps_grid, f_grid)

# Sensitivity: the same drop without the rotary inertia (that ccx has through its equations)
# must not pass.
bare = os.path.join(work, "m37_no_rotary_inertia.yaml")
with open(bare, "w") as f:
    f.write(re.sub(r",\s*Iy:\s*[0-9.eE+-]+", "", open(m37).read()))
check(not compare("m37_sensitivity", m37_drop, bare, [], eps_m37, f_m37, expect_failure=True),
      "the comparison does not tell the M37 drop from the same drop without rotary inertia")

# What a *DYNAMIC step of constant pad forces cannot express: one error line naming the key,
# nothing written.
for what, settings, key in [("elastic-plastic pads", [], "analysis.cushion_law"),
                            ("a pad's gap", ["cushions[0].gap=0.1"], "cushions[0].gap"),
                            ("a turning drop", ["drop.rates={rx: 0, ry: 5}"], "drop.rates")]:
    model = os.path.join(source, "examples", "platform", "platform.yaml") if what == "elastic-plastic pads" else m37
    target = os.path.join(work, "refused.inp")
    args = [dropgrid, "export", "inp", model, "-o", target, "--step", "dynamic"]
    for s in settings:
        args += ["--set", s]
    r = subprocess.run(args, capture_output=True, text=True)
    check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and key in r.stderr,
          f"{what}: exit {r.returncode}, {r.stderr!r}")
    check(not os.path.exists(target), f"{what}: the refused export wrote its file")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("calculix drop checks passed")
