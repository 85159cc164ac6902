#!/usr/bin/env python3
"""Orientation and trajectory history of the pipe tutorial's fibres from the
lagrangian fields written by ipeParcelFoam, next to the analytic-Poiseuille
scene of the C core (ipeScene). Standard library only.

Usage: history.py RUNDIR OUTDIR
Writes OUTDIR/foam_<type>.csv (t, x1 unwrapped, x2, x3, e1_1, e1_2, e1_3,
fate) and OUTDIR/scene_<type>.csv (the same fibre in the analytic Poiseuille
scene, ipeScene), and prints per type the wall contact time and distance of
both, the RMS difference of cos(x1) up to the contact, and the differences
the paper reports (Sec. 4.4: 3788 and 4846 d_eq). Returns the summary in
OUTDIR/summary.csv.
"""
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.environ["IPE_ROOT"], "bin"))
from foamFields import read_field, read_scalars  # noqa: E402

LENGTH = 0.021          # periodic segment (system/pipeDict L)
DEQ = 2.41014226e-6     # fibre d_eq [m]
X0 = 0.001              # release point x1 (constant/ipeCloudPositions)


def foam_entry(dict_file, entry):
    """An entry of an OpenFOAM dictionary, or None."""
    r = subprocess.run(["foamDictionary", "-entry", entry, "-value", dict_file],
                       capture_output=True, text=True)
    return r.stdout.strip() if r.returncode == 0 else None


def scene(props, name, t_end, dt_out, v0, out_csv):
    """The same fibre in the analytic Poiseuille scene (ipeScene)."""
    base = "ipe.types." + name
    args = ["ipeScene", "--scene", "poiseuille", "--pipe-diameter", "4.2e-3",
            "--pipe-velocity", "0.485", "--lambda", foam_entry(props, base + ".lambda"),
            "--d-eq", foam_entry(props, base + ".dEq"),
            "--rho-e", foam_entry(props, base + ".rho"),
            "--x0", "0,-1.65e-3,0", "--euler", "-90,0,0", "--v0", v0,
            "--wall", "centre", "--t-end", str(t_end), "--dt-out", str(dt_out),
            "--rtol", "1e-4", "--flip-normal", "none", "--out", out_csv]
    mhat = foam_entry(props, base + ".inclusion.massRatio")
    if mhat is None:
        args += ["--homogeneous"]
    else:
        args += ["--mass-ratio-fixed", mhat, "--d-s-deq",
                 foam_entry(props, base + ".inclusion.dsByDeq"), "--offset-axes", "0.8,0,0"]
    subprocess.run(args, check=True, capture_output=True, text=True)
    rows = []
    with open(out_csv) as f:
        head = f.readline().strip().split(",")
        ix = {k: i for i, k in enumerate(head)}
        for line in f:
            v = line.strip().split(",")
            rows.append((float(v[ix["t"]]), float(v[ix["x1"]]), float(v[ix["cos_x1"]]),
                         int(float(v[ix["event"]]))))
    wall = [r for r in rows if r[3] & 16]
    return rows, (wall[0][0], wall[0][1]) if wall else (float("nan"), float("nan"))


def main():
    run, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    times = sorted((d for d in os.listdir(run)
                    if re.fullmatch(r"[0-9.eE+-]+", d) and float(d) > 0
                    and os.path.isdir(os.path.join(run, d, "lagrangian", "ipeCloud"))),
                   key=float)
    types = subprocess.run(
        ["foamDictionary", "-keywords", "-entry", "ipe.types",
         os.path.join(run, "constant", "ipeCloudProperties")],
        check=True, capture_output=True, text=True).stdout.split()
    series = {}
    for t in times:
        d = os.path.join(run, t, "lagrangian", "ipeCloud")
        ptype = [int(v) for v in read_scalars(os.path.join(d, "ptype"))]
        age = read_scalars(os.path.join(d, "age"))
        axis = read_field(os.path.join(d, "axis"))
        fate = [int(v) for v in read_scalars(os.path.join(d, "fate"))]
        pos = read_field(os.path.join(d, "positions"))
        for k, p in enumerate(ptype):
            series.setdefault(p, []).append((float(t), pos[k], axis[k], fate[k], age[k]))
    summary = {}
    for p, rows in sorted(series.items()):
        name = types[p] if p < len(types) else str(p)
        x1u, wraps, last = [], 0, None
        with open(os.path.join(out, "foam_%s.csv" % name), "w") as f:
            f.write("t,x1,x2,x3,e1_1,e1_2,e1_3,fate\n")
            for t, x, e, fa, _ in rows:
                if last is not None and x[0] - last < -LENGTH / 2:
                    wraps += 1
                elif last is not None and x[0] - last > LENGTH / 2:
                    wraps -= 1
                last = x[0]
                x1 = x[0] + wraps * LENGTH
                x1u.append(x1)
                f.write("%.8g,%.10g,%.10g,%.10g,%.8g,%.8g,%.8g,%d\n"
                        % (t, x1, x[1], x[2], e[0], e[1], e[2], fa))
        dep = [r for r in rows if r[3] > 0]
        # contact time: the age, frozen at deposition; contact x1: its position
        t_wall = dep[0][4] if dep else float("nan")
        x_wall = x1u[rows.index(dep[0])] - X0 if dep else float("nan")
        props = os.path.join(run, "constant", "ipeCloudProperties")
        v0 = "fluid" if foam_entry(props, "ipe.initialVelocity") == "fluid" else "rest"
        srows, (ts_wall, xs_wall) = scene(props, name, 4.0, 1e-3, v0,
                                          os.path.join(out, "scene_%s.csv" % name))
        # cos(x1) difference up to the earlier contact, at the written times
        cos_s = {round(r[0], 6): r[2] for r in srows}
        t_stop = min(t_wall, ts_wall)
        d = [(r[2][0] - cos_s[round(r[0], 6)]) for r in rows
             if r[0] < t_stop and round(r[0], 6) in cos_s]
        rms = math.sqrt(sum(x * x for x in d) / len(d)) if d else float("nan")
        summary[name] = (t_wall, x_wall, ts_wall, xs_wall, rms)
        print("%-9s wall: OpenFOAM t = %.4f s, x1 = %.1f d_eq; analytic t = %.4f s, x1 = %.1f d_eq;"
              " RMS of cos(x1) difference %.3f" % (name, t_wall, x_wall / DEQ, ts_wall, xs_wall / DEQ, rms))
    with open(os.path.join(out, "summary.csv"), "w") as f:
        f.write("type,t_wall_foam,x1_wall_foam_deq,t_wall_scene,x1_wall_scene_deq,rms_cos_x1\n")
        for name, (a, b, c, e, r) in summary.items():
            f.write("%s,%.6g,%.6g,%.6g,%.6g,%.4g\n" % (name, a, b / DEQ, c, e / DEQ, r))
    if {"mhat0", "mhat005", "mhat01"} <= summary.keys():
        for col, label in ((1, "OpenFOAM"), (3, "analytic")):
            d1 = (summary["mhat01"][col] - summary["mhat005"][col]) / DEQ
            d2 = (summary["mhat01"][col] - summary["mhat0"][col]) / DEQ
            print("%-8s x1(mhat 0.1) - x1(mhat 0.05) = %.0f d_eq (paper 3788),"
                  " x1(mhat 0.1) - x1(mhat 0) = %.0f d_eq (paper 4846)" % (label, d1, d2))


if __name__ == "__main__":
    main()
