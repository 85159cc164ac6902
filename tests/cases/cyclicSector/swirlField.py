"""swirlField.py CASE R FLOW: writes CASE/0/U, a pipe flow about the x axis on
the cell and face centres of CASE/0/C (postProcess -func writeCellCentres);
s = r/R, phi the azimuth from +z towards -y (e_phi = e_x ^ e_r), f = 1 - s^2:
  swirl     u_x = 2 U0 f, u_phi = W r (U0 = 1 m/s, W = 4 rad/s: a pipe
            rotating about its axis): invariant under every rotation about x
  fourFold  u_x = 2 U0 f, a secondary flow u_r = A s f cos(4 phi) / 2,
            u_phi = A s f sin(4 phi) (A = 6 m/s): invariant under quarter
            turns and mirror symmetric about the planes phi = +-45 deg (the
            sector's sides)
  radial    u_x = 2 U0 f, u_r = B s f (B = -0.3 m/s, inwards):
            axisymmetric without swirl, mirror symmetric about every plane
            through the axis (the thin wedge's sides): parcels converge on
            the axis, where the wedge's sides meet
The same function on any mesh of the pipe: the frozen flow of a sector and of
the full pipe made of its copies (Allrun)."""
import math
import re
import sys

case, R, flow = sys.argv[1], float(sys.argv[2]), sys.argv[3]
U0, W, A, B = 1.0, 4.0, 6.0, -0.3
assert flow in ("swirl", "fourFold", "radial"), flow


def u(x, y, z):
    r = math.hypot(y, z)
    f = max(0.0, 1.0 - (r / R) ** 2)
    if flow == "swirl":
        return (2.0 * U0 * f, -W * z, W * y)
    if r == 0.0:
        return (2.0 * U0 * f, 0.0, 0.0)
    if flow == "radial":
        ur = B * (r / R) * f
        return (2.0 * U0 * f, ur * y / r, ur * z / r)
    phi = math.atan2(-y, z)
    ur = 0.5 * A * (r / R) * f * math.cos(4 * phi)
    uphi = A * (r / R) * f * math.sin(4 * phi)
    er, ephi = (y / r, z / r), (-z / r, y / r)
    return (2.0 * U0 * f, ur * er[0] + uphi * ephi[0], ur * er[1] + uphi * ephi[1])


def tokens(text):
    text = re.sub(r"//[^\n]*", " ", text)
    text = re.sub(r"FoamFile\s*\{[^}]*\}", " ", text, flags=re.S)
    return re.sub(r"([(){}])", r" \1 ", text).split()


def vectors(t, i):
    """the nonuniform List<vector> after t[i] = 'nonuniform': (list, next index)"""
    while not re.match(r"^\d+$", t[i]):
        i += 1
    n, i = int(t[i]), i + 2
    out = []
    for _ in range(n):
        out.append(tuple(float(v) for v in t[i + 1:i + 4]))
        i += 5
    assert t[i] == ")", "bad list"
    return out, i + 1


t = tokens(open(case + "/0/C").read())
cells, i = vectors(t, t.index("internalField"))
faces = {}
i = t.index("boundaryField") + 2
while t[i] != "}":
    name, i = t[i], i + 2
    body = []
    depth = 1
    while depth:
        if t[i] == "{":
            depth += 1
        elif t[i] == "}":
            depth -= 1
        body.append(t[i])
        i += 1
    if "nonuniform" in body:
        faces[name] = vectors(body, body.index("nonuniform"))[0]

types = {}
b = tokens(open(case + "/constant/polyMesh/boundary").read())
for j, w in enumerate(b):
    if w == "type":
        k = j
        while b[k] != "{":
            k -= 1
        types[b[k - 1]] = b[j + 1].rstrip(";")


def vlist(pts):
    return "nonuniform List<vector> %d (\n%s\n)" % (
        len(pts), "\n".join("(%.17g %.17g %.17g)" % u(*p) for p in pts))


with open(case + "/0/U", "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class volVectorField; object U; }\n")
    f.write("dimensions [0 1 -1 0 0 0 0];\ninternalField %s;\nboundaryField\n{\n" % vlist(cells))
    for name, typ in types.items():
        if typ in ("cyclic", "cyclicAMI", "empty", "symmetry", "symmetryPlane", "wedge", "processor"):
            f.write("    %s { type %s; }\n" % (name, typ))
        elif name in faces:
            f.write("    %s { type fixedValue; value %s; }\n" % (name, vlist(faces[name])))
        else:
            f.write("    %s { type zeroGradient; }\n" % name)
    f.write("}\n")
