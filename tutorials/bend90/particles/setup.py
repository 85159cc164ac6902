#!/usr/bin/env python3
"""Sets up one particle run of the bend90 tutorial from particles/particleDict
on a converged flow (standard library only).

Usage: setup.py TUTORIAL RUNNAME MODE
    TUTORIAL  the tutorial directory (system/geometryDict, system/flowDict, the
              flow cases laminar/ and turbulent/)
    RUNNAME   an entry of particleDict's runs (flow, dispersion); the run is
              written to TUTORIAL/particleRun/RUNNAME
    MODE      quick | full (the number of release positions)

Writes the run's 0/{U, k, omega} (omega's wall function as calculated), constant/{polyMesh, g,
transportProperties, turbulenceProperties, ipeCloudProperties,
ipeCloudPositions}, system/{controlDict, fvSchemes, fvSolution} and types.csv
(type index, name, Stk, d_eq, lambda, mass ratio). The positions come from
ipeSeedPatch -flux U on the undecomposed mesh, so they, and the orientations
and random numbers derived from them, do not depend on a later decomposition.
"""
import math
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def entry(dict_file, key, default=None):
    r = subprocess.run(["foamDictionary", "-entry", key, "-value", dict_file],
                       capture_output=True, text=True)
    if r.returncode != 0:
        if default is not None:
            return default
        sys.exit("setup.py: no entry '%s' in %s" % (key, dict_file))
    return r.stdout.strip()


def numbers(text):
    text = re.sub(r"^\s*\d+\s*(?=\()", "", text)
    return [float(x) for x in text.replace("(", " ").replace(")", " ").split()]


def tag(name):
    return name.replace(".", "p")


def fill(src, dst, subs):
    with open(src) as f:
        text = f.read()
    for k, v in subs.items():
        text = text.replace("@%s@" % k, v)
    with open(dst, "w") as f:
        f.write(text)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    tut, name, mode = sys.argv[1:4]
    pdict = os.path.join(HERE, "particleDict")
    flowDict = os.path.join(tut, "system", "flowDict")
    geom = os.path.join(tut, "system", "geometryDict")
    flow = entry(pdict, "runs.%s.flow" % name)
    dispersion = entry(pdict, "runs.%s.dispersion" % name)
    damping = entry(pdict, "runs.%s.wallNormalDamping" % name, "no")
    case = os.path.join(tut, flow)
    run = os.path.join(tut, "particleRun", name)
    stks = numbers(entry(pdict, "Stk"))
    rho_s = float(entry(pdict, "rhoSpheres"))
    lams = numbers(entry(pdict, "lambdas"))
    rho_f = float(entry(pdict, "rhoFibres"))
    mhats = numbers(entry(pdict, "massRatios"))
    ds = float(entry(pdict, "dsByDeq"))
    offset = entry(pdict, "offsetBySemiAxes")
    seed = int(entry(pdict, "seed"))
    npos = int(entry(pdict, mode + ".positions"))
    nres = float(entry(pdict, "residenceTimes"))
    nsteps = float(entry(pdict, "stepsPerResidenceTime"))
    nu = float(entry(flowDict, "nu"))
    rho_air = float(entry(flowDict, "rhoInf"))
    re_number = float(entry(flowDict, flow + ".Re"))
    D = float(entry(geom, "D"))
    mu = rho_air * nu
    ub = re_number * nu / D

    # types: Stk = rho d^2 U/(9 mu D) inverted for d (C_c = 1)
    types = []
    for stk in stks:
        d = math.sqrt(9 * mu * D * stk / (rho_s * ub))
        types.append((tag("sphere_Stk%g" % stk), stk, d, 1.0, 0.0, rho_s))
    for lam in lams:
        for m in mhats:
            for stk in stks:
                d = math.sqrt(9 * mu * D * stk / (rho_f * ub))
                types.append((tag("fibre_l%g_mhat%g_Stk%g" % (lam, m, stk)), stk, d, lam, m, rho_f))
    lines = []
    for tname, stk, d, l, m, rho in types:
        incl = ("" if m == 0 else
                " inclusion { mode fixedMass; massRatio %g; dsByDeq %g; offsetBySemiAxes %s; }"
                % (m, ds, offset))
        lines.append("        %s { lambda %g; dEq %.10g; rho %g;%s }" % (tname, l, d, rho, incl))

    if os.path.isdir(run):
        shutil.rmtree(run)
    os.makedirs(os.path.join(run, "0"))
    os.makedirs(os.path.join(run, "system"))
    shutil.copytree(os.path.join(case, "constant", "polyMesh"),
                    os.path.join(run, "constant", "polyMesh"))
    times = sorted((t for t in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", t)
                    and os.path.isfile(os.path.join(case, t, "U"))), key=float)
    last = os.path.join(case, times[-1])
    for f in ("U", "k", "omega"):
        if os.path.isfile(os.path.join(last, f)):
            shutil.copy(os.path.join(last, f), os.path.join(run, "0", f))
    # the wall function of omega is in the turbulence models' library, which
    # ipeParcelFoam does not load: the dispersion model needs the values only
    om = os.path.join(run, "0", "omega")
    if os.path.isfile(om):
        with open(om, "rb") as f:
            data = f.read()
        with open(om, "wb") as f:
            f.write(data.replace(b"omegaWallFunction", b"calculated"))
    for f in ("fvSolution",):
        shutil.copy(os.path.join(case, "system", f), os.path.join(run, "system", f))
    with open(os.path.join(case, "system", "fvSchemes")) as f:
        schemes = re.sub(r"(ddtSchemes\s*\{\s*default\s+)\w+", r"\1Euler", f.read())
    with open(os.path.join(run, "system", "fvSchemes"), "w") as f:
        f.write(schemes)
    shutil.copy(os.path.join(HERE, "constant", "g"), os.path.join(run, "constant", "g"))
    shutil.copy(os.path.join(case, "constant", "turbulenceProperties"),
                os.path.join(run, "constant", "turbulenceProperties"))
    with open(os.path.join(run, "constant", "transportProperties"), "w") as f:
        f.write('FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }\n'
                'transportModel  Newtonian;\nnu              %g;\nrhoInf          %g;\n' % (nu, rho_air))

    with open(os.path.join(tut, "log.checkMesh")) as f:
        volume = float(re.search(r"Total volume = ([0-9.eE+-]*[0-9])", f.read()).group(1))
    area = math.pi * D * D / 4
    t_res = volume / (ub * area)
    max_age = nres * t_res
    dt = float("%.2g" % (t_res / nsteps))
    fill(os.path.join(HERE, "system", "controlDict"), os.path.join(run, "system", "controlDict"),
         {"ENDTIME": "1", "DELTAT": "%g" % dt})
    clearance = max(d / 2 * l ** (2.0 / 3.0) for _, _, d, l, _, _ in types)
    r = subprocess.run(["ipeSeedPatch", "-case", run, "-patch", "inlet", "-n", str(npos),
                        "-seed", str(seed), "-clearance", "%.6g" % clearance, "-flux", "U"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("setup.py: ipeSeedPatch failed:\n" + r.stdout[-2000:] + r.stderr[-2000:])
    fill(os.path.join(HERE, "constant", "ipeCloudProperties.template"),
         os.path.join(run, "constant", "ipeCloudProperties"),
         {"TYPES": "\n".join(lines), "SEED": str(seed), "MAXAGE": "%.6g" % max_age,
          "DISPERSION": dispersion,
          # the eddy models' wallNormalDamping (langevinDispersionRAS takes no coefficients)
          "DISPERSIONCOEFFS": ("    %sCoeffs { wallNormalDamping %s; }\n" % (dispersion, damping)
                               if dispersion in ("stochasticDispersionRAS", "gradientDispersionRAS")
                               else "")})
    end = math.ceil(max_age / dt) * dt
    fill(os.path.join(HERE, "system", "controlDict"), os.path.join(run, "system", "controlDict"),
         {"ENDTIME": "%.6g" % end, "DELTAT": "%g" % dt})
    with open(os.path.join(run, "types.csv"), "w") as f:
        f.write("ptype,name,Stk,d_eq,lambda,mhat\n")
        for i, (tname, stk, d, l, m, _) in enumerate(types):
            f.write("%d,%s,%g,%.6g,%g,%g\n" % (i, tname, stk, d, l, m))
    print("setup.py: %s (%s flow, Re %g, Ub %.4g m/s, dispersionModel %s): %d types x %d positions"
          " = %d parcels; V/Q = %.4g s, maxAge %.4g s, flow step %g s"
          % (name, flow, re_number, ub, dispersion, len(types), npos, len(types) * npos,
             t_res, max_age, dt))


if __name__ == "__main__":
    main()
