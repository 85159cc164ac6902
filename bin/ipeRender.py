"""ipeRender.py: a picture of an ipe case's deposits, for ParaView's pvbatch
(run it through bin/ipeRender, which finds pvbatch and a virtual display).

The case's wall patches (every patch of type wall in constant/polyMesh/boundary)
semi-transparent, and the cloud's deposited parcels (fate 1 impaction, 2
interception) at one time: each fibre a cylinder along its body axis (the
cloud's written field `axis`, the body's e1 in the lab frame), each sphere
(lambda 1) a sphere, coloured by particle type (`ptype`, the index into
ipe.types), with a legend naming the types.
Read by ParaView's OpenFOAM reader: v1912 writes lagrangian/<cloud>/positions
in the pre-barycentric form "(x y z) celli", which the reader takes with
"positions without extra data" on. In-flight parcels are not drawn.

  pvbatch ipeRender.py CASE OUT.png [--time T] [--cloud NAME] [--types REGEX]
      [--focus X,Y,Z] [--radius R] [--view X,Y,Z] [--up X,Y,Z]
      [--glyph L] [--size W,H]

  --time     the time to draw (default: the latest)
  --types    draw only the types whose name matches REGEX (re.search): the
             colours are those of the types drawn, in their order
  --focus    the point looked at [m] (default: the centre of the deposits)
  --radius   half the width seen around it [m] (default: the deposits' extent)
  --view     direction from the focus to the camera (default 0,0,1)
  --up       the picture's up direction (default 0,1,0)
  --glyph    glyph length [m] (default: radius / 12; the parcels themselves are
             microns long, drawn to scale they would not show)
Prints one line "ipeRender: OUT.png: N deposits of M parcels drawn (...)".
"""
import argparse
import os
import re
import sys

from paraview.simple import (GetActiveViewOrCreate, GetColorTransferFunction,
                             GetScalarBar, Glyph, OpenFOAMReader, PythonCalculator,
                             SaveScreenshot, Show, Threshold, servermanager)

# Per type drawn (the first, the second, ...), ColorBrewer Set1, repeated past
# six; tests/cases/pictures/checkPng.py looks for these
PALETTE = [(0.894, 0.102, 0.110), (0.216, 0.494, 0.722), (0.302, 0.686, 0.290),
           (0.596, 0.306, 0.639), (1.000, 0.498, 0.000), (0.651, 0.337, 0.157)]
WALL = (0.62, 0.62, 0.66)


def vec(s):
    v = [float(x) for x in s.split(",")]
    if len(v) != 3:
        raise argparse.ArgumentTypeError("three comma-separated numbers expected: %s" % s)
    return v


def wall_patches(case):
    """Names of the patches of type wall in constant/polyMesh/boundary."""
    text = open(os.path.join(case, "constant/polyMesh/boundary")).read()
    text = re.sub(r"//[^\n]*|/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"FoamFile\s*\{[^}]*\}", " ", text, flags=re.S)
    return [m.group(1) for m in re.finditer(r"(\S+)\s*\{[^}]*\btype\s+wall\s*;", text)]


def particle_types(case):
    """[(name, lambda)] of ipe.types in constant/ipeCloudProperties, in their
    order (ptype)."""
    path = os.path.join(case, "constant/ipeCloudProperties")
    text = re.sub(r"//[^\n]*|/\*.*?\*/", " ", open(path).read(), flags=re.S)
    m = re.search(r"\btypes\s*\{", text)
    if not m:
        return []
    out, depth, i, word, body = [], 1, m.end(), "", ""
    while i < len(text) and depth > 0:
        c = text[i]
        if depth >= 2:
            body += c
        if c == "{":
            if depth == 1 and word.strip():
                out.append([word.split()[-1], ""])
                body = ""
            depth += 1
            word = ""
        elif c == "}":
            depth -= 1
            if depth == 1 and out:
                out[-1][1] = body
            word = ""
        elif c == ";":
            word = ""
        else:
            word += c
        i += 1
    types = []
    for name, body in out:
        lam = re.search(r"\blambda\s+([-+0-9.eE]+)\s*;", body)
        types.append((name, float(lam.group(1)) if lam else 0.0))
    return types


def blocks(data):
    """The non-empty datasets of a multiblock."""
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        d = it.GetCurrentDataObject()
        if d.GetNumberOfPoints() > 0:
            yield d
        it.GoToNextItem()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--time", type=float)
    ap.add_argument("--cloud", default="ipeCloud")
    ap.add_argument("--types")
    ap.add_argument("--focus", type=vec)
    ap.add_argument("--radius", type=float)
    ap.add_argument("--view", type=vec, default=[0, 0, 1])
    ap.add_argument("--up", type=vec, default=[0, 1, 0])
    ap.add_argument("--glyph", type=float)
    ap.add_argument("--size", default="1200,900")
    a = ap.parse_args()
    case = os.path.abspath(a.case)
    foam = os.path.join(case, "ipeRender.foam")  # the reader opens a case by a file in it
    open(foam, "a").close()

    walls = wall_patches(case)
    if not walls:
        sys.exit("ipeRender: %s: no patch of type wall" % case)
    types = particle_types(case)
    names = [n for n, _ in types]

    mesh = OpenFOAMReader(FileName=foam)
    mesh.MeshRegions = ["patch/" + w for w in walls]
    mesh.CellArrays = []
    times = list(mesh.TimestepValues) or [0.0]
    t = times[-1] if a.time is None else min(times, key=lambda x: abs(x - a.time))

    cloud = OpenFOAMReader(FileName=foam)
    cloud.MeshRegions = ["lagrangian/" + a.cloud]
    cloud.LagrangianArrays = ["fate", "ptype", "axis"]
    cloud.Lagrangianpositionswithoutextradata = 1
    cloud.UpdatePipeline(t)
    nAll = sum(b.GetNumberOfPoints() for b in blocks(servermanager.Fetch(cloud)))

    # the types drawn, and each one's colour index: -1 for the others
    # fibres first, then spheres (lambda 1), each drawn by its own glyph
    shown = sorted((k for k, n in enumerate(names) if not a.types or re.search(a.types, n)),
                   key=lambda k: (types[k][1] == 1, k))
    nFibres = sum(1 for k in shown if types[k][1] != 1)
    if a.types and not shown:
        sys.exit("ipeRender: no type matches %r (types: %s)" % (a.types, " ".join(names)))
    if not names:
        shown = list(range(len(PALETTE)))  # ptype as it is
        nFibres = len(shown)
    sel = PythonCalculator(Input=cloud, ArrayName="shown", Expression=" + ".join(
        ["-1 + 0 * fate"] + ["(ptype == %d) * %d" % (s, k + 1) for k, s in enumerate(shown)]))
    dep = Threshold(Input=sel)
    dep.Scalars = ["POINTS", "fate"]
    dep.LowerThreshold, dep.UpperThreshold = 1, 2  # impaction, interception
    drawnDep = Threshold(Input=dep)
    drawnDep.Scalars = ["POINTS", "shown"]
    drawnDep.LowerThreshold, drawnDep.UpperThreshold = 0, len(shown) - 1
    drawnDep.UpdatePipeline(t)
    pts = [b.GetPoint(i) for b in blocks(servermanager.Fetch(drawnDep))
           for i in range(b.GetNumberOfPoints())]

    mesh.UpdatePipeline(t)
    bounds = mesh.GetDataInformation().GetBounds()
    if a.focus is None:
        src = pts or [(bounds[0], bounds[2], bounds[4]), (bounds[1], bounds[3], bounds[5])]
        lo = [min(p[k] for p in src) for k in range(3)]
        hi = [max(p[k] for p in src) for k in range(3)]
        a.focus = [(lo[k] + hi[k]) / 2 for k in range(3)]
        if a.radius is None:
            size = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
            a.radius = max(0.55 * max(h - l for h, l in zip(hi, lo)), 0.05 * size)
    if a.radius is None:
        a.radius = 0.1 * max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
    glyphLength = a.glyph or a.radius / 12

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [int(x) for x in a.size.split(",")]
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0  # ParaView >= 5.10
    except AttributeError:
        pass
    view.OrientationAxesVisibility = 1
    view.ViewTime = t

    wd = Show(mesh, view)
    wd.Representation = "Surface"
    wd.ColorArrayName = [None, ""]
    wd.AmbientColor = wd.DiffuseColor = list(WALL)
    wd.Opacity = 0.3

    drawn = len(pts)
    if drawn:
        lut = GetColorTransferFunction("shown")
        for lo, hi, shape in ((0, nFibres - 1, "Cylinder"), (nFibres, len(shown) - 1, "Sphere")):
            if hi < lo:
                continue
            part = Threshold(Input=drawnDep)
            part.Scalars = ["POINTS", "shown"]
            part.LowerThreshold, part.UpperThreshold = lo, hi
            gl = Glyph(Input=part, GlyphType=shape)
            gl.ScaleArray = ["POINTS", "No scale array"]
            gl.ScaleFactor = glyphLength
            gl.GlyphMode = "All Points"
            if shape == "Cylinder":
                gl.OrientationArray = ["POINTS", "axis"]
                gl.GlyphType.Radius = 0.15
                gl.GlyphType.Resolution = 12
                # the cylinder source lies along y; the glyph filter orients x
                gl.GlyphTransform.Rotate = [0, 0, 90]
            else:
                gl.OrientationArray = ["POINTS", "No orientation array"]
                gl.GlyphType.Radius = 0.25
            gd = Show(gl, view)
            gd.ColorArrayName = ["POINTS", "shown"]
            gd.Ambient, gd.Diffuse = 0.35, 0.75
            gd.LookupTable = lut
        lut.InterpretValuesAsCategories = 1
        lut.Annotations = sum(([str(k), names[s] if names else "type %d" % s]
                               for k, s in enumerate(shown)), [])
        lut.IndexedColors = sum((list(PALETTE[k % len(PALETTE)]) for k in range(len(shown))), [])
        gd.SetScalarBarVisibility(view, True)
        sb = GetScalarBar(lut, view)
        sb.Title = "particle type"
        sb.ComponentTitle = ""
        sb.TitleColor = sb.LabelColor = [0, 0, 0]

    cam = view.GetActiveCamera()
    n = sum(x * x for x in a.view) ** 0.5
    cam.SetFocalPoint(*a.focus)
    # outside everything: the clipping range then holds the whole case
    far = 2 * sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)) ** 0.5 + a.radius
    cam.SetPosition(*[a.focus[k] + far * a.view[k] / n for k in range(3)])
    cam.SetViewUp(*a.up)
    cam.SetParallelProjection(1)
    cam.SetParallelScale(a.radius)
    view.CameraParallelProjection = 1
    SaveScreenshot(a.out, view, ImageResolution=view.ViewSize)
    print("ipeRender: %s: %d deposits of %d parcels drawn (t = %g, cloud %s, walls %s, types %s)"
          % (a.out, drawn, nAll, t, a.cloud, " ".join(walls),
             " ".join(names[s] for s in shown) if names else "-"))


main()
