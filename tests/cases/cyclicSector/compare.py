"""compare.py MODE SECTOR FULL TIME...: the parcels of the sector run against
the same parcels (same type and release point x0) of the full-pipe run, the
full pipe's state carried into the sector by the symmetry that maps the full
pipe's quadrant onto the sector's:
  rotate   the quarter turns about x (the rotational cyclic of pipeCyclic)
  mirror   the reflections about the sector's sides, phi = +-45 deg (its
           symmetry planes): one for a neighbouring quadrant, two (a half
           turn) for the opposite one
For each time it prints one line
  TIME n N mapped K fates F pos P U V axis A omega W frame D
with the largest differences over the parcels: position [m], U [m/s] and
omega [rad/s] relative to their largest magnitude, the long axis, and the
orientation relative to the local (radial, azimuthal, axial) frame: the
largest element of Q_s^T M Q_f - S, with Q the body -> lab rotation, M the
map and S = I after an even number of reflections, the body's mirror
diag(1, 1, -1) after an odd one (a spheroid about body axis 1 whose
inclusion lies in the plane of body axes 1 and 2 is symmetric about that
plane: the mirrored body is the same body, reoriented). F counts the parcels
whose fate or deposition patch (by name) differ; a missing parcel makes n
and N differ; K counts the parcels of the full pipe outside the sector's
quadrant (their sector twins crossed the cyclic or were reflected). Then, over the last time, "stats" lines: per type the
deposited fraction of each run and the binomial standard error of their
difference, and the deposits' axial positions in 5 bins of the pipe's
length, each bin's fraction of the type's parcels with its error (a type's
parcels: those of the first time given, when none has left yet).
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.environ["IPE_ROOT"], "bin"))
from foamFields import read_field  # noqa: E402
from cloudRecords import patch_names  # noqa: E402

mode, sector, full = sys.argv[1], sys.argv[2], sys.argv[3]
times = sys.argv[4:]
assert mode in ("rotate", "mirror"), mode


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def matvec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def rot_of_q(q):
    """body -> lab rotation Q of the unit quaternion q (scalar first)"""
    w, x, y, z = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def mirror(n):
    s = 1 / math.sqrt(sum(c * c for c in n))
    n = [c * s for c in n]
    return [[(1.0 if i == j else 0.0) - 2 * n[i] * n[j] for j in range(3)] for i in range(3)]


I3 = [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]
QUARTER = [[1.0, 0, 0], [0, 0, 1.0], [0, -1.0, 0]]  # phi -> phi - 90 deg
SIDE_PLUS = mirror((0, 1, 1))    # the side phi = +45 deg (y = -z)
SIDE_MINUS = mirror((0, 1, -1))  # the side phi = -45 deg (y = z)


def azimuth(p):
    return math.degrees(math.atan2(-p[1], p[2]))


def to_sector(p):
    """the map M (and its number of reflections) that takes the point p of the
    full pipe into the sector |phi| <= 45 deg"""
    M, nref = [row[:] for row in I3], 0
    for _ in range(4):
        q = matvec(M, p)
        phi = azimuth(q)
        if abs(phi) <= 45.0:
            return M, nref
        if mode == "rotate":
            step = QUARTER if phi > 0 else transpose(QUARTER)
        else:
            step = SIDE_PLUS if phi > 0 else SIDE_MINUS
            nref += 1
        M = matmul(step, M)
    raise ValueError("no map into the sector for %s" % (p,))


def parcels(case, time):
    d = os.path.join(case, time, "lagrangian", "ipeCloud")
    if not os.path.isdir(d):
        return {}
    f = {k: read_field(os.path.join(d, k)) for k in
         ("ptype", "fate", "depositPatch", "positions", "U", "omega", "axis",
          "q0", "q1", "q2", "q3", "x0")}
    names = patch_names(case)
    out = {}
    for i in range(len(f["ptype"])):
        key = (int(f["ptype"][i][0]),) + tuple(round(c, 12) for c in f["x0"][i])
        patch = int(f["depositPatch"][i][0])
        out[key] = {
            "fate": int(f["fate"][i][0]), "patch": names[patch] if patch >= 0 else "",
            "x": f["positions"][i], "U": f["U"][i], "omega": f["omega"][i],
            "axis": f["axis"][i], "q": [f["q%d" % k][i][0] for k in range(4)]}
    return out


def vmax(a, b):
    return max(abs(x - y) for x, y in zip(a, b))


first = last = None
for t in times:
    a, b = parcels(sector, t), parcels(full, t)
    dfate = dpos = dU = daxis = domega = dframe = 0.0
    nfate = nmapped = 0
    Umax = max([1e-300] + [math.sqrt(sum(c * c for c in r["U"])) for r in b.values()])
    wmax = max([1e-300] + [math.sqrt(sum(c * c for c in r["omega"])) for r in b.values()])
    for key, ra in a.items():
        rb = b.get(key)
        if rb is None:
            continue
        if ra["fate"] != rb["fate"] or ra["patch"] != rb["patch"]:
            nfate += 1
            continue
        M, nref = to_sector(rb["x"])
        nmapped += M != I3
        det = -1.0 if nref % 2 else 1.0
        dpos = max(dpos, vmax(ra["x"], matvec(M, rb["x"])))
        dU = max(dU, vmax(ra["U"], matvec(M, rb["U"])) / Umax)
        domega = max(domega, vmax(ra["omega"], [det * c for c in matvec(M, rb["omega"])]) / wmax)
        daxis = max(daxis, vmax(ra["axis"], matvec(M, rb["axis"])))
        D = matmul(transpose(rot_of_q(ra["q"])), matmul(M, rot_of_q(rb["q"])))
        S = [[1.0, 0, 0], [0, 1.0, 0], [0, 0, det]]
        dframe = max(dframe, max(abs(D[i][j] - S[i][j]) for i in range(3) for j in range(3)))
    print("%s n %d N %d mapped %d fates %d pos %.3g U %.3g axis %.3g omega %.3g frame %.3g"
          % (t, len(a), len(b), nmapped, nfate, dpos, dU, daxis, domega, dframe))
    last = (a, b)
    first = first or (a, b)

# statistics of the last time: deposited fraction, axial penetration
a, b = last
L = 10.0
for ptype in sorted({k[0] for k in a}):
    n = [sum(1 for k in r if k[0] == ptype) for r in first]
    dep = [[r[k]["x"][0] for k in r if k[0] == ptype and r[k]["fate"] in (1, 2)] for r in (a, b)]
    p = [len(d) / m for d, m in zip(dep, n)]
    pm = (len(dep[0]) + len(dep[1])) / (n[0] + n[1])
    se = math.sqrt(max(pm * (1 - pm), 1e-300) * (1 / n[0] + 1 / n[1]))
    print("stats type %d n %d %d deposited %.6f %.6f se %.6f" % (ptype, n[0], n[1], p[0], p[1], se))
    for k in range(5):
        lo, hi = k * L / 5, (k + 1) * L / 5
        c = [sum(1 for x in d if lo <= x < hi) / m for d, m in zip(dep, n)]
        cm = (c[0] * n[0] + c[1] * n[1]) / (n[0] + n[1])
        se = math.sqrt(max(cm * (1 - cm), 1e-300) * (1 / n[0] + 1 / n[1]))
        print("stats type %d bin %g-%g %.6f %.6f se %.6f" % (ptype, lo, hi, c[0], c[1], se))
