"""The predict stage of bench/cloud (bench.py imports it): the particle-work speed-up bound at
4 .. 128 ranks for the simple, hierarchical and work-weighted decompositions, without
running them (issue 26).

A pilot -- ipe fibres, 9 P parcels released at once (scale.py's case), writeSubSteps on --
writes its cumulative sub-steps per cell (ipeCloud:subSteps) every EVERY flow steps up to
STEPS. Between two writes the work of a rank is the sub-steps taken in its cells; a flow
step waits for the busiest rank, so the bound over the run is

    S(N) = sum over intervals of W / sum over intervals of max_rank W_rank,

W the interval's sub-steps (a static decomposition cannot follow the cloud; the whole-run
bound sum W / max_rank sum W is printed next to it). The decompositions come from
decomposePar -dry-run -cellDist (simple, hierarchical) and ipeWorkDecomposition (the
hierarchical one weighted by the pilot's sub-steps per cell), none run. Writes
OUT/predicted.csv.
"""
import os
import re
import shutil

import bench
import scale

RANKS = (4, 8, 16, 32, 64, 128)
# The processors along x1 (the parent's axis), x2 (the daughters' plane), x3: few along the
# flow, since the parcels travel together
LAYOUT = {4: "1 2 2", 8: "2 2 2", 16: "2 4 2", 32: "2 4 4", 64: "4 4 4", 128: "4 8 4"}


def decomposition(case, n, method, dirs):
    """The cell -> rank list of a decomposition of case into n (decomposePar -dry-run)."""
    with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary;"
                " object decomposeParDict; }\nnumberOfSubdomains %d;\nmethod %s;\n"
                "coeffs { n (%s); order xyz; }\nmanualCoeffs { dataFile \"cellDecomposition\"; }\n"
                "weighted { method hierarchical; coeffs { n (%s); order xyz; } }\n"
                % (n, method, dirs, dirs))
    if method == "manual":
        bench.run(["ipeWorkDecomposition"], case, "log.ipeWorkDecomposition")
        path = os.path.join(case, "constant", "cellDecomposition")
    else:
        bench.run(["decomposePar", "-dry-run", "-cellDist"], case, "log.decomposePar")
        path = os.path.join(case, bench.last_time(case), "cellDist")  # dry-run: the latest
    return [int(v[0]) for v in bench.read_field(path)]


def stage_predict(work, flow, out, positions=333, steps=600, every=20):
    case = os.path.join(work, "runs", "scale_fibres_%d" % positions)
    log = os.path.join(case, "log.run")
    if os.path.isfile(log) and "writeSubSteps 1" in open(log).read() and "\nEnd" in open(log).read():
        print("bench/cloud: predict: the pilot of an earlier run (%s)" % case, flush=True)
    else:
        pilot(work, flow, positions, steps, every)
    times = sorted((t for t in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", t) and t != "0"
                    and os.path.isfile(os.path.join(case, t, "ipeCloud:subSteps"))), key=float)
    cum = [[v[0] for v in bench.read_field(os.path.join(case, t, "ipeCloud:subSteps"))]
           for t in times]
    work_per = [[b - a for a, b in zip(prev, cur)]
                for prev, cur in zip([[0.0] * len(cum[0])] + cum[:-1], cum)]
    header = ["ranks", "decomposition", "n", "bound per interval", "bound whole run",
              "cells busiest / mean"]
    rows = []
    for n in RANKS:
        for method, label in (("simple", "simple"), ("hierarchical", "hierarchical"),
                              ("manual", "hierarchical weighted by the pilot")):
            print("bench/cloud: predict: %d ranks, %s ..." % (n, label), flush=True)
            d = decomposition(case, n, method, LAYOUT[n])
            busiest = total = 0.0
            for w in work_per:
                per = [0.0] * n
                for c, r in enumerate(d):
                    per[r] += w[c]
                busiest += max(per)
                total += sum(per)
            whole = [0.0] * n
            cells = [0] * n
            for c, r in enumerate(d):
                whole[r] += cum[-1][c]
                cells[r] += 1
            rows.append([n, label, "(%s)" % LAYOUT[n], "%.1f" % (total / busiest),
                         "%.1f" % (sum(whole) / max(whole)),
                         "%.2f" % (max(cells) * n / len(d))])
    bench.write_csv(os.path.join(out, "predicted.csv"), header, rows)
    bench.table("Predicted particle-work speed-up bound (pilot: %d fibres, %d steps, intervals"
                " of %d):" % (9 * positions, steps, every), header, rows)


def pilot(work, flow, positions, steps, every):
    """The pilot: ipe fibres with writeSubSteps, written every EVERY steps."""
    case, _ = scale.make_case(work, flow, "ipe fibres", "fibres", "(0)", False, positions,
                              steps - 2, None)
    props = os.path.join(case, "constant", "ipeCloudProperties")
    text, n = re.subn(r"(?m)^(\s*interception\s+\w+;)", r"\g<1>\n    writeSubSteps yes;",
                      open(props).read(), count=1)
    if n != 1:
        bench.fail("no interception entry in %s" % props)
    with open(props, "w") as f:
        f.write(text)
    scale.set_entries(os.path.join(case, "system", "controlDict"),
                      {"writeInterval": str(every)})
    print("bench/cloud: predict: pilot, %d parcels, %d steps ..." % (9 * positions, steps),
          flush=True)
    bench.clean_times(case)
    bench.run(["ipeParcelFoam"], case, "log.run")
