# SPDX-License-Identifier: GPL-3.0-or-later
"""The mesh cut by a plane: each tetrahedron's polygon, coloured by region."""

import os

from plots_common import PlotError, read_mesh, save_figure


def plane_basis(normal):
    """Unit normal and two in-plane axes (u, v) with their names."""
    import numpy as np

    axes = {"x": (0, [1.0, 0, 0]), "y": (1, [0, 1.0, 0]), "z": (2, [0, 0, 1.0])}
    if normal in axes:
        k = axes[normal][0]
        n = np.zeros(3)
        n[k] = 1.0
        u_k, v_k = [(1, 2), (0, 2), (0, 1)][k]
        e = np.eye(3)
        return n, e[u_k], e[v_k], "xyz"[u_k], "xyz"[v_k]
    try:
        n = np.array([float(x) for x in normal.split(",")])
    except ValueError:
        n = np.zeros(0)
    if n.shape != (3,) or not np.linalg.norm(n) > 0:
        raise PlotError(f"--normal {normal}: give x, y, z or three numbers a,b,c")
    n = n / np.linalg.norm(n)
    # v: as close to +z as the plane allows (+y for a plane normal to z), so
    # that "up" stays up; u completes the right-handed pair.
    up = np.array([0, 0, 1.0]) if abs(n[2]) < 0.99 else np.array([0, 1.0, 0])
    v = up - (up @ n) * n
    v /= np.linalg.norm(v)
    u = np.cross(n, v)
    name = lambda w: "(" + ", ".join(f"{c:.3g}" for c in w + 0.0) + ")"
    return n, u, v, f"u = {name(u)}", f"v = {name(v)}"


def cut_polygons(points, tets, normal, offset):
    """The polygons where the plane normal . x = offset cuts the tetrahedra:
    (indices of the cut tetrahedra, m x 4 x 3 corner points, ordered around
    each polygon; a triangle repeats its last corner)."""
    import numpy as np

    s = points @ normal - offset
    scale = max(float(np.ptp(points @ normal)), 1e-30)
    s = np.where(abs(s) < 1e-12 * scale, 1e-12 * scale, s)  # a node on the plane: nudged
    st = s[tets]
    cut = np.nonzero((st.min(axis=1) < 0) & (st.max(axis=1) > 0))[0]
    st = st[cut]
    corners = points[tets[cut]]
    edges = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
    polys = np.zeros((len(cut), 4, 3))
    count = np.zeros(len(cut), dtype=int)
    for a, b in edges:
        sa, sb = st[:, a], st[:, b]
        hit = sa * sb < 0
        t = np.where(hit, sa / np.where(hit, sa - sb, 1.0), 0.0)
        p = corners[:, a] + t[:, None] * (corners[:, b] - corners[:, a])
        rows = np.nonzero(hit)[0]
        polys[rows, count[rows]] = p[rows]
        count[rows] += 1
    tri = count == 3
    polys[tri, 3] = polys[tri, 2]
    return cut, polys


def order_around(poly2d):
    """Corners of each polygon (m x 4 x 2) sorted by angle about its centre."""
    import numpy as np

    centre = poly2d.mean(axis=1, keepdims=True)
    angle = np.arctan2(poly2d[..., 1] - centre[..., 1], poly2d[..., 0] - centre[..., 0])
    order = np.argsort(angle, axis=1)
    return np.take_along_axis(poly2d, order[..., None], axis=1)


def thin_region_window(poly2d, region_of, names):
    """A zoom window (u0, u1, v0, v1) around the thinnest region of the cut
    when it is much thinner than the cut (a gate oxide), else None. The
    thickness is the region's extent across its principal direction, so a
    film on a tilted surface counts as thin too."""
    import numpy as np

    all_pts = poly2d.reshape(-1, 2)
    diameter = float(np.linalg.norm(all_pts.max(0) - all_pts.min(0)))
    best = None
    for r in range(len(names)):
        sel = region_of == r
        if not sel.any():
            continue
        pts = poly2d[sel].reshape(-1, 2)
        centre = pts.mean(0)
        # The principal axes: the film's direction and across it.
        _, vectors = np.linalg.eigh(np.cov((pts - centre).T))
        across = (pts - centre) @ vectors[:, 0]
        thickness = float(across.max() - across.min())
        ratio = thickness / max(diameter, 1e-30)
        if ratio < 0.05 and (best is None or ratio < best[0]):
            best = (ratio, thickness, centre)
    if best is None:
        return None
    _, thickness, centre = best
    half = 5 * thickness  # the film and about four of its thicknesses of mesh beside it
    return (centre[0] - half, centre[0] + half, centre[1] - half, centre[1] + half)


def draw_cut(ax, polys, region_of, colours, window=None):
    from matplotlib.collections import PolyCollection

    faces = [colours[r] for r in region_of]
    # Many polygons: a bitmap inside the SVG, which would otherwise hold a
    # path per polygon (tens of MB for a large mesh).
    ax.add_collection(PolyCollection(polys, facecolors=faces, edgecolors="0.15",
                                     linewidths=0.25 if window is None else 0.5,
                                     rasterized=len(polys) > 20000))
    if window:
        ax.set_xlim(window[0], window[1])
        ax.set_ylim(window[2], window[3])
    else:
        pts = polys.reshape(-1, 2)
        ax.set_xlim(pts[:, 0].min(), pts[:, 0].max())
        ax.set_ylim(pts[:, 1].min(), pts[:, 1].max())
    ax.set_aspect("equal")


def cross_section(h5_path, plots_dir, stem, title, normal="y", at=None):
    """Draws the mesh cut by a plane; the PNG's path and a description, or
    (None, why) when the folder has no mesh."""
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.patches import Patch, Rectangle

    if not os.path.isfile(h5_path):
        return None, f"no cross-section: {h5_path} is missing"
    points, tets, tet_region, names, materials = read_mesh(h5_path)
    if len(tets) == 0:
        return None, f"no cross-section: {h5_path} has no tetrahedra"
    n, u, v, u_name, v_name = plane_basis(normal)
    along = points @ n
    offset = 0.5 * (along.min() + along.max()) if at is None else float(at)
    cut, polys3 = cut_polygons(points, tets, n, offset)
    if len(cut) == 0:
        return None, (f"no cross-section: the plane {normal} = {offset:g} µm misses the mesh "
                      f"({along.min():g} to {along.max():g} µm)")
    poly2d = order_around(np.stack([polys3 @ u, polys3 @ v], axis=-1))
    region_of = tet_region[cut]
    # tab10 halfway to white: the thin dark edges stay readable on every region.
    palette = [tuple(0.5 + 0.5 * c for c in rgb) for rgb in plt.get_cmap("tab10").colors]
    colours = [palette[k % len(palette)] for k in range(len(names))]
    window = thin_region_window(poly2d, region_of, names)
    if window:
        fig, (ax, zoom) = plt.subplots(2, 1, figsize=(10, 9.5),
                                       gridspec_kw={"height_ratios": [1.25, 1]})
    else:
        fig, ax = plt.subplots(figsize=(10, 5.5))
    draw_cut(ax, poly2d, region_of, colours)
    where = (f"{normal} = {offset:.4g} µm" if normal in ("x", "y", "z")
             else f"n = ({normal}), n.x = {offset:.4g} µm")
    ax.set_title(f"{title}: mesh cut by the plane {where} ({len(cut)} tetrahedra cut)", fontsize=10)
    if window:
        draw_cut(zoom, poly2d, region_of, colours, window)
        ax.add_patch(Rectangle((window[0], window[2]), window[1] - window[0],
                               window[3] - window[2], fill=False, edgecolor="red", linewidth=1))
        zoom.set_title("zoom (red box above): the thinnest region and the mesh beside it "
                       f"({(window[3] - window[2]) * 1000:.3g} nm tall)", fontsize=9)
    present = sorted(set(region_of.tolist()))
    handles = [Patch(facecolor=colours[r], edgecolor="0.15", label=f"{names[r]} ({materials[r]})")
               for r in present]
    ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    for a in fig.axes:
        a.set_xlabel(f"{u_name} [µm]")
        a.set_ylabel(f"{v_name} [µm]")
    fig.tight_layout()
    return save_figure(fig, plots_dir, stem), f"plane {where}, {len(cut)} tetrahedra cut"
