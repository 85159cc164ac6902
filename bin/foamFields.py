"""Readers of OpenFOAM ASCII list files for ipe's scripts (standard library only).

    import os, sys
    sys.path.insert(0, os.path.join(os.environ["IPE_ROOT"], "bin"))
    from foamFields import read_field, read_scalars

read_field(path): an ASCII list - labelField, scalarField, vectorField, the
lagrangian "positions" file ("(x y z) celli"), a uniform "N{value}" or the
nonuniform internalField of a volField - as a list of tuples of floats, one
tuple per entry. read_scalars(path): the same for
a list of numbers, as a list of floats.
"""
import os
import re


def tokens(text):
    """The tokens of an OpenFOAM file without comments and FoamFile header."""
    text = re.sub(r"//[^\n]*", " ", text)
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"FoamFile\s*\{[^}]*\}", " ", text, flags=re.S)
    return re.sub(r"([(){}])", r" \1 ", text).split()


def read_field(path):
    t = tokens(open(path).read())
    i = t.index("internalField") if "internalField" in t else 0
    if t[i] == "internalField" and t[i + 1] == "uniform":
        raise ValueError("%s: uniform internalField (no list)" % path)
    while not re.match(r"^\d+$", t[i]):
        i += 1
    n = int(t[i])
    i += 1
    out = []
    if t[i] == "{":  # uniform N{value}
        j = t.index("}", i)
        val = tuple(float(x) for x in t[i + 1:j] if x not in "()")
        return [val] * n
    assert t[i] == "(", path
    i += 1
    while t[i] != ")":
        if t[i] == "(":
            j = t.index(")", i)
            out.append(tuple(float(x) for x in t[i + 1:j]))
            i = j + 1
            # positions: "(x y z) celli": skip the cell label
            if os.path.basename(path) == "positions":
                i += 1
        else:
            out.append((float(t[i]),))
            i += 1
    if len(out) != n:
        raise ValueError("%s: %d entries, header says %d" % (path, len(out), n))
    return out


def read_scalars(path):
    return [v[0] for v in read_field(path)]
