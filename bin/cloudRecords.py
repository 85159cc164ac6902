#!/usr/bin/env python3
"""cloudRecords.py: read an ipe cloud's log, lagrangian fields and patch records (the
tests' checks and bench/cloud). Standard library only.

  cloudRecords.py accounting LOG NINJECTED [NBLOCKS]
      checks the accounting block of EVERY time step of LOG (NBLOCKS blocks,
      default: one per "Time = " line; a steady-mode cloud evolves only every
      calcFrequency iterations): per type
      injected = in flight + deposited + escaped + removed, deposited =
      impaction + interception, injected = NINJECTED at every step; prints
      one summary line "steps S types T final <type>:<inj>,<fl>,<imp>,<int>,<esc>,<rem> ..."
      and the final per-patch lines as "patch NAME DEPOSITED ESCAPED"
  cloudRecords.py steps LOG
      the per-step type lines "TIME TYPE: counts" (to compare two runs)
  cloudRecords.py reynolds LOG
      the particle Reynolds number lines of the last accounting block,
      "reynolds TYPE MAX P99 PERCENT" (4 digits), and "warned TYPE" for each
      type the log warns of (Re_p >= 1 in more than 1 % of its sub-steps)
  cloudRecords.py recount CASE TIME
      independent recount from CASE/TIME/lagrangian/ipeCloud (fate,
      depositPatch) and the patchPostProcessing records: prints
      "fields PATCH impaction interception", "fieldsInFlight N",
      "post PATCH NRECORDS" lines
  cloudRecords.py compare CASE_A CASE_B TIMES...
      per write time, the sorted parcel records (ptype, fate, depositPatch,
      position, contact, axis, U, age) of both cases, and the sorted escape and
      deposition records of patchPostProcessing; prints the max differences
      and "n-mismatch K" when the record sets differ in size or discrete data
"""
import glob
import os
import re
import sys

sys.path.insert(0, os.path.join(os.environ["IPE_ROOT"], "bin"))
from foamFields import read_field, tokens  # noqa: E402

CLOUD = "ipeCloud"
PP = "patchPostProcessing1"


def patch_names(case):
    t = tokens(open(os.path.join(case, "constant/polyMesh/boundary")).read())
    i = 0
    while not re.match(r"^\d+$", t[i]):
        i += 1
    names, depth = [], 0
    for w in t[i + 2:]:
        if w == "{":
            depth += 1
        elif w == "}":
            depth -= 1
        elif w == ")" and depth == 0:
            break
        elif depth == 0:
            names.append(w)
    return names


TYPE_LINE = re.compile(
    r"^\s{8}(\S+): (\d+) = (\d+) \+ (\d+) \((\d+) \+ (\d+)\) \+ (\d+) \+ (\d+)\s*$")
PATCH_LINE = re.compile(r"^\s{8}patch (\S+): deposited (\d+), escaped (\d+)\s*$")
RE_LINE = re.compile(r"^\s{8}Re_p (\S+): max (\S+), 99th percentile <= (\S+), (\S+) % of"
                     r" sub-steps at Re_p >= 1\s*$")


def parse_log(log):
    """[(time, {type: (inj, fl, dep, imp, int, esc, rem)}, {patch: (dep, esc)})]"""
    steps, time, cur, patches, inblock = [], None, None, None, False
    for line in open(log):
        m = re.match(r"^Time = (\S+)", line)
        if m:
            time = m.group(1)
            continue
        if line.startswith("    ipe: injected = in flight"):
            cur, patches, inblock = {}, {}, True
            steps.append((time, cur, patches))
            continue
        if inblock:
            m = TYPE_LINE.match(line)
            if m:
                cur[m.group(1)] = tuple(int(x) for x in m.groups()[1:])
                continue
            m = PATCH_LINE.match(line)
            if m:
                patches[m.group(1)] = (int(m.group(2)), int(m.group(3)))
                continue
            if line.strip().startswith(("integrator:", "OpenFOAM's counts above:",
                                        "load balance:")) or RE_LINE.match(line):
                continue
            if line.startswith("        "):
                raise ValueError("%s: unparsed accounting line: %r" % (log, line))
            inblock = False
    return steps


def cmd_accounting(log, ninj, nblocks=None):
    ninj = int(ninj)
    steps = parse_log(log)
    ntime = sum(1 for line in open(log) if re.match(r"^Time = ", line))
    if nblocks is not None:
        ntime = int(nblocks)
    bad = 0
    if not steps:
        print("FAIL no accounting block in %s" % log)
        return 1
    if len(steps) != ntime:
        print("FAIL %d accounting blocks, expected %d" % (len(steps), ntime))
        bad += 1
    ntypes = len(steps[0][1])
    for time, types, _ in steps:
        if len(types) != ntypes or ntypes == 0:
            print("FAIL t = %s: %d type lines (first step: %d)" % (time, len(types), ntypes))
            bad += 1
        for name, (inj, fl, dep, imp, itc, esc, rem) in types.items():
            if inj != fl + dep + esc + rem or dep != imp + itc or inj != ninj:
                print("FAIL t = %s %s: %d = %d + %d (%d + %d) + %d + %d (expected injected %d)"
                      % (time, name, inj, fl, dep, imp, itc, esc, rem, ninj))
                bad += 1
        if bad > 20:
            break
    time, types, patches = steps[-1]
    print("steps %d types %d lastTime %s final %s" % (
        len(steps), ntypes, time,
        " ".join("%s:%s" % (k, ",".join(str(x) for x in (v[0], v[1], v[3], v[4], v[5], v[6])))
                 for k, v in types.items())))
    for p, (d, e) in sorted(patches.items()):
        print("patch %s %d %d" % (p, d, e))
    return 1 if bad else 0


def cmd_reynolds(log):
    last = {}
    warned = []
    for line in open(log):
        if line.startswith("    ipe: injected = in flight"):
            last = {}
        m = RE_LINE.match(line)
        if m:
            last[m.group(1)] = m.groups()[1:]
        m = re.match(r"^\s*Cloud \S+, particle type (\S+): \d+ % of its sub-steps", line)
        if m:
            warned.append(m.group(1))
    for name, v in last.items():
        print("reynolds", name, *v)
    for name in warned:
        print("warned", name)
    return 0 if last else 1


def cmd_steps(log):
    for time, types, patches in parse_log(log):
        for name, v in types.items():
            print(time, name, *v)
        for p, v in sorted(patches.items()):
            print(time, "patch", p, *v)
    return 0


def lagr(case, time):
    d = os.path.join(case, time, "lagrangian", CLOUD)
    if not os.path.isdir(d):
        return []
    f = {k: read_field(os.path.join(d, k)) for k in
         ("ptype", "fate", "depositPatch", "positions", "contact", "axis", "U", "age")}
    n = len(f["ptype"])
    recs = []
    for i in range(n):
        recs.append({
            "ptype": int(f["ptype"][i][0]), "fate": int(f["fate"][i][0]),
            "patch": int(f["depositPatch"][i][0]),
            "x": f["positions"][i], "contact": f["contact"][i],
            "axis": f["axis"][i], "U": f["U"][i], "age": f["age"][i][0]})
    return recs


def post_records(case):
    """patchPostProcessing records of all write times: {patch: [dict]}"""
    out = {}
    for path in sorted(glob.glob(os.path.join(
            case, "postProcessing/lagrangian", CLOUD, PP, "*", "*.post"))):
        patch = os.path.basename(path)[:-5]
        names = None
        for line in open(path):
            if line.startswith("#"):
                names = re.sub(r"[()]", " ", line[1:]).split()
                continue
            vals = re.sub(r"[()]", " ", line).split()
            if not vals:
                continue
            r = dict(zip(names, (float(v) for v in vals)))
            if len(r) != len(names):
                raise ValueError("%s: %d values for %d columns" % (path, len(vals), len(names)))
            out.setdefault(patch, []).append(r)
    return out


def cmd_recount(case, time):
    names = patch_names(case)
    recs = lagr(case, time)
    dep = {}
    nfl = 0
    for r in recs:
        if r["fate"] in (1, 2):
            k = names[r["patch"]]
            dep.setdefault(k, [0, 0])[r["fate"] - 1] += 1
        else:
            nfl += 1
    for k, (imp, itc) in sorted(dep.items()):
        print("fields %s %d %d" % (k, imp, itc))
    print("fieldsInFlight %d" % nfl)
    for k, rs in sorted(post_records(case).items()):
        print("post %s %d" % (k, len(rs)))
    return 0


def vec(r, stem):
    return tuple(r[stem + str(i)] for i in range(3))


def maxdiff(a, b):
    return max(abs(x - y) for x, y in zip(a, b))


def cmd_compare(ca, cb, *times):
    worst = {}
    nmis = 0
    nrec = 0

    def upd(k, v):
        worst[k] = max(worst.get(k, 0.0), v)

    def key(r, x):
        return (r["ptype"],) + tuple(round(c, 9) for c in x)

    for t in times:
        ra, rb = lagr(ca, t), lagr(cb, t)
        if len(ra) != len(rb):
            print("t = %s: %d parcels in %s, %d in %s" % (t, len(ra), ca, len(rb), cb))
            nmis += 1
            continue
        ra.sort(key=lambda r: key(r, r["x"]))
        rb.sort(key=lambda r: key(r, r["x"]))
        for a, b in zip(ra, rb):
            nrec += 1
            if (a["ptype"], a["fate"], a["patch"]) != (b["ptype"], b["fate"], b["patch"]):
                print("t = %s: parcel (ptype fate patch) %s vs %s at %s / %s" % (
                    t, (a["ptype"], a["fate"], a["patch"]), (b["ptype"], b["fate"], b["patch"]),
                    a["x"], b["x"]))
                nmis += 1
            upd("position [m]", maxdiff(a["x"], b["x"]))
            upd("contact [m]", maxdiff(a["contact"], b["contact"]))
            upd("axis [-]", maxdiff(a["axis"], b["axis"]))
            upd("U [m/s]", maxdiff(a["U"], b["U"]))
            upd("age [s]", abs(a["age"] - b["age"]))
    pa, pb = post_records(ca), post_records(cb)
    for patch in sorted(set(pa) | set(pb)):
        la, lb = pa.get(patch, []), pb.get(patch, [])
        if len(la) != len(lb):
            print("patch %s: %d records in %s, %d in %s" % (patch, len(la), ca, len(lb), cb))
            nmis += 1
            continue
        sk = lambda r: (int(r["ptype"]),) + tuple(round(c, 9) for c in vec(r, "position"))
        la.sort(key=sk)
        lb.sort(key=sk)
        for a, b in zip(la, lb):
            nrec += 1
            # the time of the record: the restarted run's time is 0.12 + k dt,
            # the uninterrupted run's (120 + k) dt: equal to round-off only
            if (a["ptype"], a["fate"]) != (b["ptype"], b["fate"]) \
                    or abs(a["Time"] - b["Time"]) > 1e-12:
                print("patch %s: record (ptype fate time) %s vs %s" % (
                    patch, (a["ptype"], a["fate"], a["Time"]), (b["ptype"], b["fate"], b["Time"])))
                nmis += 1
            upd("position [m]", maxdiff(vec(a, "position"), vec(b, "position")))
            upd("axis [-]", maxdiff(vec(a, "axis"), vec(b, "axis")))
            upd("age [s]", abs(a["age"] - b["age"]))
    print("records %d n-mismatch %d" % (nrec, nmis))
    for k in sorted(worst):
        print("maxdiff %s %.3g" % (k.split()[0], worst[k]))
    return 0


if __name__ == "__main__":
    cmds = {"accounting": cmd_accounting, "steps": cmd_steps, "reynolds": cmd_reynolds,
            "recount": cmd_recount, "compare": cmd_compare}
    if len(sys.argv) < 2 or sys.argv[1] not in cmds:
        sys.exit(__doc__)
    sys.exit(cmds[sys.argv[1]](*sys.argv[2:]))
