#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the broken meshes of this folder (Gmsh 2.2): a small tensor mesh
of the pn bar of deck.toml (x in [0, 4], y and z in [0, 1] um; the regions
p_side x < 2 and n_side x > 2), each copy broken in one way. Run it from
anywhere; it writes beside itself. The files are committed; this says how
they were made."""
import itertools
import os

HERE = os.path.dirname(os.path.abspath(__file__))
XS = [0.25 * i for i in range(17)]
YS = ZS = [0.0, 0.5, 1.0]
REGIONS = {"p_side": 1, "n_side": 2}


def orientation(p, a, b, c, d):
    u = [p[b][k] - p[a][k] for k in range(3)]
    v = [p[c][k] - p[a][k] for k in range(3)]
    w = [p[d][k] - p[a][k] for k in range(3)]
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
            u[2] * (v[0] * w[1] - v[1] * w[0]))


def positive(points, tet):
    a, b, c, d = tet
    return (a, c, b, d) if orientation(points, a, b, c, d) < 0 else (a, b, c, d)


def bar():
    """Points, tetrahedra (positive), region of each: every box cut into the
    six tetrahedra around its diagonal (Kuhn), so neighbours conform."""
    index = {}
    points = []
    for x, y, z in itertools.product(XS, YS, ZS):
        index[(x, y, z)] = len(points)
        points.append((x, y, z))
    tets, regions = [], []
    for i, j, k in itertools.product(range(len(XS) - 1), range(len(YS) - 1), range(len(ZS) - 1)):
        lo = (i, j, k)
        for order in itertools.permutations(range(3)):
            corner = list(lo)
            path = [tuple(corner)]
            for axis in order:
                corner[axis] += 1
                path.append(tuple(corner))
            ids = [index[(XS[a], YS[b], ZS[c])] for a, b, c in path]
            tets.append(positive(points, ids))
            regions.append("p_side" if XS[i] < 2 else "n_side")
    return points, tets, regions


def write(name, points, tets, regions):
    with open(os.path.join(HERE, name), "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n")
        f.write("$PhysicalNames\n2\n")
        for region, tag in REGIONS.items():
            f.write('3 %d "%s"\n' % (tag, region))
        f.write("$EndPhysicalNames\n$Nodes\n%d\n" % len(points))
        for n, p in enumerate(points):
            f.write("%d %.17g %.17g %.17g\n" % (n + 1, p[0], p[1], p[2]))
        f.write("$EndNodes\n$Elements\n%d\n" % len(tets))
        for e, (t, r) in enumerate(zip(tets, regions)):
            tag = REGIONS[r]
            f.write("%d 4 2 %d %d %d %d %d %d\n" % (e + 1, tag, tag, t[0] + 1, t[1] + 1, t[2] + 1,
                                                     t[3] + 1))
        f.write("$EndElements\n")


def centroid_x(points, t):
    return sum(points[v][0] for v in t) / 4


def cracked():
    points, tets, regions = bar()
    copy = {}  # node of the plane x = 2 -> its copy for n_side
    out = []
    for t in tets:
        if centroid_x(points, t) > 2:
            t = tuple(copy.setdefault(v, len(points) + len(copy)) if points[v][0] == 2 else v
                      for v in t)
        out.append(t)
    points = points + [points[v] for v, _ in sorted(copy.items(), key=lambda kv: kv[1])]
    return points, out, regions


def soup():
    points, tets, regions = bar()
    out_points, out = [], []
    for t in tets:
        out.append(tuple(range(len(out_points), len(out_points) + 4)))
        out_points += [points[v] for v in t]
    return out_points, out, regions


def find(points, p):
    return points.index(p)


def flat():
    # The four corners of a square of the face y = 0 as one more tetrahedron.
    points, tets, regions = bar()
    square = [find(points, p) for p in [(1.0, 0.0, 0.0), (1.25, 0.0, 0.0), (1.0, 0.0, 0.5),
                                        (1.25, 0.0, 0.5)]]
    return points, tets + [tuple(square)], regions + ["p_side"]


def inverted():
    # The interior node (1, 0.5, 0.5) moved through its neighbours' faces;
    # written positively oriented, as a tool that re-orients would.
    points, tets, regions = bar()
    v = find(points, (1.0, 0.5, 0.5))
    points[v] = (1.35, 0.55, 0.6)
    return points, [positive(points, t) for t in tets], regions


def overlapping():
    # One more tetrahedron on a boundary triangle of the face y = 0, its
    # apex inside the bar: it overlaps the tetrahedron on that triangle.
    points, tets, regions = bar()
    tri = [find(points, p) for p in [(3.0, 0.0, 0.0), (3.25, 0.0, 0.0), (3.25, 0.0, 0.5)]]
    for t in tets:
        if set(tri) <= set(t):
            break
    else:
        tri = [find(points, p) for p in [(3.0, 0.0, 0.0), (3.0, 0.0, 0.5), (3.25, 0.0, 0.5)]]
    points = points + [(3.15, 0.2, 0.3)]
    return points, tets + [positive(points, tuple(tri) + (len(points) - 1,))], regions + ["n_side"]


def non_manifold_face():
    # A third tetrahedron on an interior triangle (x = 1 plane, inside).
    points, tets, regions = bar()
    faces = {}
    for t in tets:
        for skip in range(4):
            f = tuple(sorted(v for n, v in enumerate(t) if n != skip))
            faces[f] = faces.get(f, 0) + 1
    tri = next(f for f, n in sorted(faces.items()) if n == 2 and
               all(points[v][0] == 1.0 for v in f))
    points = points + [(0.9, 0.3, 0.6)]
    return points, tets + [positive(points, tri + (len(points) - 1,))], regions + ["p_side"]


def pinched():
    # A cube of six tetrahedra touching the bar along the edge
    # x in [0, 0.25], y = z = 1 only: the boundary surface pinches there.
    points, tets, regions = bar()
    index = {p: n for n, p in enumerate(points)}
    xs, ys, zs = [0.0, 0.25], [1.0, 1.5], [1.0, 1.5]
    for x, y, z in itertools.product(xs, ys, zs):
        if (x, y, z) not in index:
            index[(x, y, z)] = len(points)
            points.append((x, y, z))
    for order in itertools.permutations(range(3)):
        corner = [0, 0, 0]
        path = [tuple(corner)]
        for axis in order:
            corner[axis] += 1
            path.append(tuple(corner))
        ids = [index[(xs[a], ys[b], zs[c])] for a, b, c in path]
        tets.append(positive(points, ids))
        regions.append("p_side")
    return points, tets, regions


MESHES = {
    "good.msh": (bar, "the pn bar, unbroken"),
    "cracked.msh": (cracked, "n_side has its own copies of the junction plane's nodes: a crack"),
    "soup.msh": (soup, "every tetrahedron has its own four nodes"),
    "flat.msh": (flat, "one more tetrahedron: four coplanar corners of a boundary square"),
    "inverted.msh": (inverted, "an interior node moved through its neighbours' faces"),
    "overlapping.msh": (overlapping, "one more tetrahedron on a boundary triangle, apex inside"),
    "non_manifold_face.msh": (non_manifold_face, "a third tetrahedron on an interior triangle"),
    "pinched.msh": (pinched, "a cube touching the bar along an edge only"),
}

if __name__ == "__main__":
    for name, (make, _) in MESHES.items():
        write(name, *make())
