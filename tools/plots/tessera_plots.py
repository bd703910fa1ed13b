#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Plots and an HTML report for tessera's output folders.

    tessera_plots.py run DIR    [--normal y] [--at POS] [--contact NAME]
    tessera_plots.py study DIR  [--normal y] [--at POS] [--contact NAME]

`run` reads one `tessera run` folder (docs/results.md) and draws, per
sweep, the I-V curve of the current that matters (linear and log axes, one
curve per outer voltage of a nested sweep), and a cross-section of the
mesh: every tetrahedron cut by a plane, the polygons coloured by region
with their edges drawn thin, plus a zoomed panel around the thinnest
region of the cut (the gate oxide of a MOSFET), where the layered mesh at
the Si/SiO2 interface is. `study` reads a `tessera study` folder and
overlays every variant's curves, draws the study's quantity against each
parameter that varies (with the mesh error as error bars when the study
estimated it) and a cross-section per variant.

Why: a run leaves numbers (CSV, HDF5, JSON); a device engineer first wants
to see the curve, the mesh through the channel and the checks on one page.
The pictures go to DIR/plots/ (PNG and SVG), the page to DIR/report.html
(images referenced relatively, so the folder can be moved or shared).
Every file is written to a temporary file in its folder and renamed over
the target, so a reader never sees half a file and a failure leaves the
results untouched. Exit status: 0 done, 2 bad input (missing or malformed
file), 3 matplotlib, numpy or h5py missing, 1 anything else (a bug).
"""

import argparse
import csv
import html
import json
import math
import os
import sys

EXIT_BAD_INPUT = 2
EXIT_MISSING_MODULE = 3


class PlotError(Exception):
    """A problem with the input folder the user can act on."""


# --------------------------------------------------------------------------
# Reading


def read_csv(path):
    """Header and rows (lists of strings) of a CSV file; checks the shape."""
    if not os.path.isfile(path):
        raise PlotError(f"{path}: missing")
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if not rows or not rows[0]:
        raise PlotError(f"{path}: empty, expected a header line")
    header = rows[0]
    body = []
    for line, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != len(header):
            raise PlotError(
                f"{path}:{line}: {len(row)} cells, the header has {len(header)}")
        body.append(row)
    return header, body


def number(text):
    """A CSV cell as a float; empty or unreadable is NaN."""
    try:
        return float(text)
    except ValueError:
        return math.nan


def read_json(path, required=True):
    if not os.path.isfile(path):
        if required:
            raise PlotError(f"{path}: missing")
        return None
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except json.JSONDecodeError as e:
        raise PlotError(f"{path}:{e.lineno}: not valid JSON: {e.msg}") from None


def read_mesh(path):
    """Points (µm), tetrahedra, region per tetrahedron, names, materials."""
    import h5py
    import numpy as np

    try:
        with h5py.File(path, "r") as f:
            mesh = f["mesh"]
            names = [n.decode() if isinstance(n, bytes) else str(n)
                     for n in mesh["region_names"][:]]
            materials = [n.decode() if isinstance(n, bytes) else str(n)
                         for n in mesh["region_materials"][:]]
            return (np.asarray(mesh["points"][:], dtype=float),
                    np.asarray(mesh["tetrahedra"][:], dtype=np.int64),
                    np.asarray(mesh["tet_region"][:], dtype=np.int64), names, materials)
    except (OSError, KeyError) as e:
        raise PlotError(f"{path}: cannot read the mesh: {e}") from None


def curve_columns(header):
    """The contacts of `V(c)` columns and of `I(c)` columns, in order."""
    volts = [h[2:-1] for h in header if h.startswith("V(") and h.endswith(")")]
    amps = [h[2:-1] for h in header if h.startswith("I(") and h.endswith(")")]
    return volts, amps


# --------------------------------------------------------------------------
# Curves


def split_curves(rows, swept, held):
    """Groups rows {"V(c)": float, ...} by the voltages that vary apart from
    the swept one (a nested sweep's outer contact): [(label, rows)]."""
    outer = [c for c in held if len({r[f"V({c})"] for r in rows}) > 1]
    groups = {}
    for r in rows:
        key = tuple(r[f"V({c})"] for c in outer)
        groups.setdefault(key, []).append(r)
    out = []
    for key, members in groups.items():
        label = ", ".join(f"V({c}) = {v:g} V" for c, v in zip(outer, key))
        members.sort(key=lambda r: r[f"V({swept})"])
        out.append((label, members))
    return out


def main_current(rows, swept, contacts, chosen=None):
    """The contact whose current to plot: `chosen`, else the swept contact
    when it carries the largest current (a diode, a drain sweep), else the
    non-swept contact with the largest |I| (the drain of a gate sweep),
    preferring one whose current flows in (positive) among near ties."""
    if chosen:
        if chosen not in contacts:
            raise PlotError(f"--contact {chosen}: no such contact (have {', '.join(contacts)})")
        return chosen

    def peak(c):
        values = [abs(r[f"I({c})"]) for r in rows if not math.isnan(r[f"I({c})"])]
        return max(values, default=0.0)

    def inflow(c):
        return sum(r[f"I({c})"] for r in rows if not math.isnan(r[f"I({c})"]))

    largest = max(peak(c) for c in contacts) if contacts else 0.0
    if swept in contacts and peak(swept) >= 0.5 * largest:
        return swept
    others = [c for c in contacts if c != swept] or contacts
    top = max(peak(c) for c in others)
    near = [c for c in others if peak(c) >= 0.99 * top]
    return max(near, key=lambda c: (inflow(c) > 0, peak(c)))


def parse_rows(header, body):
    return [{h: number(v) for h, v in zip(header, row)} for row in body]


# --------------------------------------------------------------------------
# Output


def atomic_path(path):
    folder, name = os.path.split(path)
    return os.path.join(folder, f".{name}.tmp-{os.getpid()}")


def write_text(path, text):
    tmp = atomic_path(path)
    try:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def save_figure(fig, plots_dir, stem):
    """DIR/plots/STEM.png and .svg, each written atomically; the PNG's name."""
    import matplotlib.pyplot as plt

    for ext in ("png", "svg"):
        path = os.path.join(plots_dir, f"{stem}.{ext}")
        tmp = atomic_path(path)
        try:
            fig.savefig(tmp, format=ext, dpi=130, bbox_inches="tight")
            os.replace(tmp, path)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
    plt.close(fig)
    return f"plots/{stem}.png"


def safe_stem(text):
    return "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in text)


# --------------------------------------------------------------------------
# I-V plots


def iv_figure(title, swept, contact, series, bands=None):
    """Linear and log panels. `series`: [(label, V list, I list, style)];
    `bands`: [(V list, low list, high list, colour)] shaded (mesh error)."""
    import matplotlib.pyplot as plt

    fig, (lin, log) = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, v, i, style in series:
        lin.plot(v, i, marker="o", markersize=3, label=label, **style)
        log.plot(v, [abs(x) for x in i], marker="o", markersize=3, label=label, **style)
    for v, low, high, colour in bands or []:
        lin.fill_between(v, low, high, color=colour, alpha=0.2, linewidth=0)
        lo_abs = [max(min(abs(a), abs(b)), 1e-300) if a * b > 0 else 1e-300
                  for a, b in zip(low, high)]
        hi_abs = [max(abs(a), abs(b)) for a, b in zip(low, high)]
        log.fill_between(v, lo_abs, hi_abs, color=colour, alpha=0.2, linewidth=0)
    lin.set_ylabel(f"I({contact}) [A]")
    log.set_ylabel(f"|I({contact})| [A]")
    positive = [abs(x) for _, _, i, _ in series for x in i if x and not math.isnan(x)]
    if positive:
        log.set_yscale("log")
        log.set_ylim(min(positive) / 3, max(positive) * 3)
    for ax in (lin, log):
        ax.set_xlabel(f"V({swept}) [V]")
        ax.grid(True, which="both", alpha=0.3)
    labelled = [s for s in series if s[0]]
    if labelled:
        (log if len(labelled) > 6 else lin).legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def run_iv_plot(rows, sweep, contacts, plots_dir, chosen=None):
    swept = sweep["contact"]
    contact = main_current(rows, swept, contacts, chosen)
    held = [c for c in contacts if c != swept]
    series = []
    for label, members in split_curves(rows, swept, held):
        series.append((label, [r[f"V({swept})"] for r in members],
                       [r[f"I({contact})"] for r in members], {}))
    fig = iv_figure(f"{sweep['name']}: I({contact}) against V({swept})", swept, contact, series)
    return contact, save_figure(fig, plots_dir, f"iv_{safe_stem(sweep['name'])}")


# --------------------------------------------------------------------------
# Mesh cross-section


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
    when it is much thinner than the cut (a gate oxide), else None."""
    import numpy as np

    lo_all, hi_all = poly2d.reshape(-1, 2).min(0), poly2d.reshape(-1, 2).max(0)
    span = hi_all - lo_all
    best = None
    for r in range(len(names)):
        sel = region_of == r
        if not sel.any():
            continue
        pts = poly2d[sel].reshape(-1, 2)
        lo, hi = pts.min(0), pts.max(0)
        ext = hi - lo
        axis = int(np.argmin(ext / np.maximum(span, 1e-30)))
        ratio = ext[axis] / max(span[axis], 1e-30)
        if ratio < 0.05 and (best is None or ratio < best[0]):
            best = (ratio, axis, lo, hi)
    if best is None:
        return None
    _, axis, lo, hi = best
    t = hi[axis] - lo[axis]
    window = [0.0, 0.0, 0.0, 0.0]
    window[2 * axis] = max(lo[axis] - 5 * t, lo_all[axis])
    window[2 * axis + 1] = min(hi[axis] + 5 * t, hi_all[axis])
    thin = window[2 * axis + 1] - window[2 * axis]
    other = 1 - axis
    middle = 0.5 * (lo[other] + hi[other])
    half = min(1.5 * thin, 0.5 * span[other])
    window[2 * other] = middle - half
    window[2 * other + 1] = middle + half
    return tuple(window)


def draw_cut(ax, polys, region_of, colours, window=None):
    from matplotlib.collections import PolyCollection

    faces = [colours[r] for r in region_of]
    ax.add_collection(PolyCollection(polys, facecolors=faces, edgecolors="0.15",
                                     linewidths=0.25 if window is None else 0.5))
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
    palette = plt.get_cmap("tab10").colors
    colours = [palette[k % len(palette)] for k in range(len(names))]
    window = thin_region_window(poly2d, region_of, names)
    if window:
        fig, (ax, zoom) = plt.subplots(2, 1, figsize=(10, 9.5),
                                       gridspec_kw={"height_ratios": [1.25, 1]})
    else:
        fig, ax = plt.subplots(figsize=(10, 5.5))
    draw_cut(ax, poly2d, region_of, colours)
    where = f"{normal} = {offset:.4g} µm" if normal in "xyz" else f"n = ({normal}), n.x = {offset:.4g} µm"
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


# --------------------------------------------------------------------------
# HTML


def esc(x):
    return html.escape(str(x))


def fmt(x):
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return f"{x:.6g}"
    return str(x)


def table(header, rows, bad=None):
    """An HTML table; cells of rows where `bad(row)` holds are marked."""
    out = ["<table>"]
    if any(header):
        out.append("<tr>" + "".join(f"<th>{esc(h)}</th>" for h in header) + "</tr>")
    for row in rows:
        mark = ' class="bad"' if bad and bad(row) else ""
        out.append(f"<tr{mark}>" + "".join(f"<td>{esc(fmt(c))}</td>" for c in row) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def image(png, caption):
    svg = png[:-4] + ".svg"
    return (f'<figure><a href="{esc(svg)}"><img src="{esc(png)}" alt="{esc(caption)}"></a>'
            f"<figcaption>{esc(caption)} (<a href=\"{esc(svg)}\">SVG</a>)</figcaption></figure>")


STYLE = """body{font-family:sans-serif;max-width:1100px;margin:1em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1em}td,th{border:1px solid #bbb;padding:2px 8px;
text-align:left;font-size:0.9em}th{background:#eee}tr.bad td{background:#fdd}
img{max-width:100%}figure{margin:1em 0}figcaption{font-size:0.85em;color:#555}
.note{color:#a33}code{background:#f4f4f4}"""


def page(title, sections):
    body = "\n".join(sections)
    return (f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{esc(title)}</title>"
            f"<style>{STYLE}</style></head><body>\n<h1>{esc(title)}</h1>\n{body}\n</body></html>\n")


def mesh_sections(mesh):
    """Counts, checks, layers and mesher times of a mesh report."""
    if not mesh:
        return ["<p class=\"note\">no mesh_report.json</p>"]
    out = [f"<p>{mesh.get('nodes', '?')} nodes, {mesh.get('tetrahedra', '?')} tetrahedra, "
           f"{mesh.get('boundary_triangles', '?')} boundary triangles</p>"]
    regions = mesh.get("regions", {})
    if regions:
        out.append(table(["region", "nodes", "tetrahedra", "volume [µm³]"],
                         [[k, r.get("nodes"), r.get("tetrahedra"), r.get("volume_um3")]
                          for k, r in regions.items()]))
    checks = [[k, v] for k, v in mesh.get("quality", {}).items()]
    checks += [[k, v] for k, v in mesh.get("topology", {}).items() if k != "problems"]
    scores = ("min_dihedral_deg", "max_radius_edge_ratio")
    out.append("<h3>Mesh checks</h3>")
    out.append(table(["check", "value"], checks,
                     bad=lambda r: r[0] not in scores and isinstance(r[1], int) and r[1] != 0))
    problems = mesh.get("topology", {}).get("problems", [])
    if problems:
        out.append("<ul>" + "".join(f"<li>{esc(p)}</li>" for p in problems) + "</ul>")
    layers = mesh.get("layers", {})
    if layers:
        out.append("<h3>Layers</h3>")
        rows = []
        for name, l in layers.items():
            first = l.get("first_layer_um", {})
            rows.append([name, l.get("side"), l.get("requested"), l.get("achieved_min"),
                         l.get("achieved_max"), l.get("interface_triangles"),
                         l.get("interface_triangles_cut_short"), first.get("min"), first.get("max")])
        out.append(table(["interface", "side", "requested", "achieved min", "achieved max",
                          "interface triangles", "cut short", "first layer min [µm]",
                          "first layer max [µm]"], rows))
    timings = mesh.get("timings_s", {})
    if timings:
        out.append("<h3>Mesh times [s]</h3>")
        out.append(table(["stage", "seconds"], [[k, v] for k, v in timings.items()]))
    return out


def scalar_parameters(report):
    params = (report or {}).get("parameters", {})
    return [[k, v] for k, v in params.items() if not isinstance(v, (dict, list))]


# --------------------------------------------------------------------------
# `run`


def run_report(folder, args):
    """Plots and report.html for one `tessera run` folder; the report's path."""
    if not os.path.isdir(folder):
        raise PlotError(f"{folder}: no such folder")
    report = read_json(os.path.join(folder, "run_report.json"))
    if not isinstance(report, dict) or "sweeps" not in report:
        raise PlotError(f"{folder}/run_report.json: not a tessera run report (no \"sweeps\")")
    mesh = read_json(os.path.join(folder, "mesh_report.json"), required=False) or report.get("mesh")
    plots_dir = os.path.join(folder, "plots")
    os.makedirs(plots_dir, exist_ok=True)
    sections = [run_header(report)]
    sections.append("<h2>Sweeps</h2>")
    for sweep in report["sweeps"]:
        sections += sweep_section(folder, sweep, plots_dir, args)
    sections.append("<h2>Mesh cross-section</h2>")
    png, note = cross_section(os.path.join(folder, "results.h5"), plots_dir, "mesh_cut",
                              report.get("device", {}).get("name", "device"), args.normal, args.at)
    sections.append(image(png, note) if png else f"<p class=\"note\">{esc(note)}</p>")
    sections.append("<h2>Mesh</h2>")
    sections += mesh_sections(mesh)
    path = os.path.join(folder, "report.html")
    name = report.get("device", {}).get("name", os.path.basename(os.path.abspath(folder)))
    write_text(path, page(f"tessera run: {name}", sections))
    return path


def run_header(report):
    t = report.get("tessera", {})
    device = report.get("device", {})
    rows = [["deck", report.get("deck", "?")],
            ["tessera", f"{t.get('version', '?')} (commit {t.get('commit', '?')}, "
                        f"{t.get('build_type', '?')}; {t.get('libraries', '')})"],
            ["device", f"{device.get('name', '?')} at {device.get('temperature_K', '?')} K"],
            ["physics", ", ".join(f"{k} = {fmt(v)}" for k, v in report.get("physics", {}).items())]]
    out = table(["", ""], rows)
    params = scalar_parameters(report)
    if params:
        out += ("\n<h2>Parameters</h2>\n<p>"
                + ", ".join(f"<code>{esc(k)} = {esc(fmt(v))}</code>" for k, v in params) + "</p>")
    return out


def figures_table(figures):
    """Extracted figures, a row per figure and a column per condition
    (`vth_max_gm_V@V(drain)=0.05`: the column `V(drain)=0.05`)."""
    names, conditions, cells = [], [], {}
    for key, value in figures.items():
        name, _, condition = key.partition("@")
        names += [name] if name not in names else []
        conditions += [condition] if condition not in conditions else []
        cells[(name, condition)] = value
    return table(["extracted figure"] + [c or "value" for c in conditions],
                 [[n] + [cells.get((n, c), "") for c in conditions] for n in names])


def sweep_section(folder, sweep, plots_dir, args):
    name = sweep.get("name", "?")
    out = [f"<h3>{esc(name)}</h3>"]
    facts = [["swept contact", sweep.get("contact")],
             ["from, to, step [V]", f"{sweep.get('start_V')}, {sweep.get('stop_V')}, "
                                    f"{sweep.get('step_V')}"],
             ["points done / requested", f"{sweep.get('points_done')} / "
                                         f"{sweep.get('points_requested')}"],
             ["points failed", sweep.get("points_failed")],
             ["completed", sweep.get("completed")],
             ["Newton iterations", sweep.get("newton_iterations_total")],
             ["seconds", sweep.get("seconds")]]
    out.append(table(["", ""], facts, bad=lambda r: r[0] == "completed" and r[1] is False))
    figures = sweep.get("figures", {})
    if figures:
        out.append(figures_table(figures))
    csv_path = os.path.join(folder, f"{name}.csv")
    if not os.path.isfile(csv_path):
        out.append(f"<p class=\"note\">no curve: {esc(csv_path)} is missing</p>")
        return out
    header, body = read_csv(csv_path)
    volts, amps = curve_columns(header)
    if not body or sweep.get("contact") not in volts:
        out.append(f"<p class=\"note\">no curve: {esc(csv_path)} has no points"
                   f"{'' if body else ''} or no V({esc(sweep.get('contact'))}) column</p>")
        return out
    contact, png = run_iv_plot(parse_rows(header, body), sweep, amps, plots_dir, args.contact)
    out.append(image(png, f"{name}: I({contact}) against V({sweep['contact']}), "
                          "linear and log axes"))
    return out


# --------------------------------------------------------------------------
# `study`


class StudyTables:
    """study.csv, figures.csv and, when present, the mesh-error files."""

    def __init__(self, folder):
        self.folder = folder
        header, body = read_csv(os.path.join(folder, "study.csv"))
        for needed in ("variant", "sweep"):
            if needed not in header:
                raise PlotError(f"{folder}/study.csv: no \"{needed}\" column")
        self.params = header[:header.index("variant")]
        self.curve_header = header
        self.curves = [dict(zip(header, row)) for row in body]
        fheader, fbody = read_csv(os.path.join(folder, "figures.csv"))
        for needed in ("variant", "status", "exit_status"):
            if needed not in fheader:
                raise PlotError(f"{folder}/figures.csv: no \"{needed}\" column")
        self.figures = [dict(zip(fheader, row)) for row in fbody]
        self.variants = [f["variant"] for f in self.figures]
        self.reports = {v: read_json(os.path.join(folder, v, "run_report.json"), required=False)
                        for v in self.variants}
        self.meshes = {v: read_json(os.path.join(folder, v, "mesh_report.json"), required=False)
                       for v in self.variants}
        self.sweeps = []
        for row in self.curves:
            if row["sweep"] not in self.sweeps:
                self.sweeps.append(row["sweep"])
        for r in self.reports.values():
            for s in (r or {}).get("sweeps", []):
                if s.get("name") not in self.sweeps:
                    self.sweeps.append(s.get("name"))
        self.quantity = self._quantity(fheader)
        self.refined = self.error = None
        if self.quantity:
            k = fheader.index(self.quantity)
            rest = fheader[k + 1:k + 3]
            if rest == [f"{self.quantity}_refined", f"{self.quantity}_mesh_error"]:
                self.refined, self.error = rest
        self.mesh_error = self._optional("mesh_error.csv")
        self.flags = self._optional("mesh_error_flags.csv")

    def _quantity(self, fheader):
        k = fheader.index("exit_status") + 1
        if k >= len(fheader):
            return None
        name = fheader[k]
        if any(name.startswith(f"{s}:") for s in self.sweeps):
            return None
        return name

    def _optional(self, name):
        path = os.path.join(self.folder, name)
        if not os.path.isfile(path):
            return None
        header, body = read_csv(path)
        return header, [dict(zip(header, row)) for row in body]

    def swept_contact(self, sweep, rows):
        for r in self.reports.values():
            for s in (r or {}).get("sweeps", []):
                if s.get("name") == sweep and s.get("contact"):
                    return s["contact"]
        volts, _ = curve_columns(self.curve_header)
        return max(volts, key=lambda c: len({row[f"V({c})"] for row in rows}))

    def varying(self):
        return [p for p in self.params if len({f[p] for f in self.figures}) > 1]


def colours_for(n):
    import matplotlib.pyplot as plt

    if n <= 10:
        return list(plt.get_cmap("tab10").colors)[:max(n, 1)]
    cmap = plt.get_cmap("viridis")
    return [cmap(k / max(n - 1, 1)) for k in range(n)]


LINESTYLES = ["-", "--", ":", "-."]


def study_iv_plot(tables, sweep, plots_dir, chosen=None):
    rows = [r for r in tables.curves if r["sweep"] == sweep]
    if not rows:
        return None, f"{sweep}: no converged point in study.csv"
    volts, amps = curve_columns(tables.curve_header)
    parsed = [dict({h: number(r[h]) for h in tables.curve_header if h.startswith(("V(", "I("))},
                   variant=r["variant"]) for r in rows]
    swept = tables.swept_contact(sweep, parsed)
    contact = main_current(parsed, swept, amps, chosen)
    held = [c for c in volts if c != swept]
    colours = colours_for(len(tables.variants))
    series, bands = [], []
    errors = error_rows(tables, sweep, contact)
    for k, variant in enumerate(tables.variants):
        mine = [r for r in parsed if r["variant"] == variant]
        if not mine:
            continue
        groups = split_curves(mine, swept, held)
        for g, (label, members) in enumerate(groups):
            style = {"color": colours[k % len(colours)], "linestyle": LINESTYLES[g % 4]}
            text = variant if len(groups) == 1 else f"{variant}, {label}"
            series.append((text, [r[f"V({swept})"] for r in members],
                           [r[f"I({contact})"] for r in members], style))
        for label, members in split_curves(errors.get(variant, []), swept, held):
            v = [r[f"V({swept})"] for r in members]
            i = [r["I"] for r in members]
            e = [r["err"] for r in members]
            bands.append((v, [a - b for a, b in zip(i, e)], [a + b for a, b in zip(i, e)],
                          colours[k % len(colours)]))
    title = f"study, {sweep}: I({contact}) against V({swept}), every variant"
    if bands:
        title += " (shaded: mesh error)"
    fig = iv_figure(title, swept, contact, series, bands)
    return save_figure(fig, plots_dir, f"study_iv_{safe_stem(sweep)}"), title


def error_rows(tables, sweep, contact):
    """mesh_error.csv's rows of `sweep` per variant: V columns, I, err."""
    if not tables.mesh_error:
        return {}
    header, rows = tables.mesh_error
    col_i, col_e = f"I({contact})", f"I({contact}) mesh_error"
    if col_i not in header or col_e not in header:
        return {}
    out = {}
    for r in rows:
        if r.get("sweep") != sweep:
            continue
        entry = {h: number(r[h]) for h in header if h.startswith("V(")}
        entry["I"], entry["err"] = number(r[col_i]), number(r[col_e])
        if not math.isnan(entry["err"]):
            out.setdefault(r["variant"], []).append(entry)
    return out


def numeric(values):
    try:
        return [float(v) for v in values]
    except ValueError:
        return None


def quantity_plot(tables, param, plots_dir):
    """The quantity against one parameter, a line per value of the others."""
    import matplotlib.pyplot as plt

    others = [p for p in tables.varying() if p != param]
    rows = [f for f in tables.figures if not math.isnan(number(f[tables.quantity]))]
    if not rows:
        return None
    all_values = list(dict.fromkeys(f[param] for f in tables.figures))
    xs_numeric = numeric(all_values)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    groups = {}
    for f in rows:
        groups.setdefault(tuple(f[p] for p in others), []).append(f)
    colours = colours_for(len(groups))
    ys = []
    for k, (key, members) in enumerate(groups.items()):
        x = ([float(f[param]) for f in members] if xs_numeric
             else [all_values.index(f[param]) for f in members])
        y = [number(f[tables.quantity]) for f in members]
        ys += y
        err = [number(f[tables.error]) for f in members] if tables.error else None
        if err and all(math.isnan(e) for e in err):
            err = None
        label = ", ".join(f"{p} = {v}" for p, v in zip(others, key)) or None
        order = sorted(range(len(x)), key=lambda i: x[i])
        ax.errorbar([x[i] for i in order], [y[i] for i in order],
                    yerr=[0 if math.isnan(err[i]) else err[i] for i in order] if err else None,
                    marker="o", capsize=4, color=colours[k % len(colours)], label=label,
                    linestyle="-" if xs_numeric else ":")
    if xs_numeric:
        positive = [x for x in xs_numeric if x > 0]
        if len(positive) == len(xs_numeric) and max(positive) / min(positive) >= 30:
            ax.set_xscale("log")
    else:
        ax.set_xticks(range(len(all_values)), all_values)
    if ys and all(y > 0 for y in ys) and max(ys) / min(ys) > 30:
        ax.set_yscale("log")
    ax.set_xlabel(param)
    ax.set_ylabel(tables.quantity)
    ax.grid(True, which="both", alpha=0.3)
    if len(groups) > 1:
        ax.legend(fontsize=7)
    ax.set_title(f"{tables.quantity} against {param}"
                 + (" (error bars: mesh error)" if tables.error else ""), fontsize=10)
    fig.tight_layout()
    return save_figure(fig, plots_dir, f"quantity_vs_{safe_stem(param)}")


def variant_rows(tables):
    rows = []
    for f in tables.figures:
        v = f["variant"]
        mesh, report = tables.meshes.get(v) or {}, tables.reports.get(v) or {}
        timings = mesh.get("timings_s", {})
        mesh_s = next((timings[k] for k in ("mesh", "tensor_mesh", "read_mesh") if k in timings),
                      "")
        solve_s = sum(s.get("seconds", 0) for s in report.get("sweeps", [])) if report else ""
        row = [f[p] for p in tables.params]
        row += [v, f["status"], f["exit_status"], mesh.get("nodes", ""), mesh.get("tetrahedra", ""),
                mesh_s, solve_s]
        if tables.quantity:
            q = f[tables.quantity]
            if tables.error:
                e = f[tables.error]
                row += [f"{number(q):.4g} ± {number(e):.2g}" if q and e else q,
                        f[tables.refined], f[tables.error]]
            else:
                row.append(q)
        rows.append(row)
    header = tables.params + ["variant", "status", "exit", "nodes", "tetrahedra", "mesh [s]",
                              "sweeps [s]"]
    if tables.quantity:
        header += ([f"{tables.quantity} ± mesh error", "refined", "mesh error"] if tables.error
                   else [tables.quantity])
    return header, rows


def study_report(folder, args):
    """Plots and report.html for a `tessera study` folder; the report's path."""
    if not os.path.isdir(folder):
        raise PlotError(f"{folder}: no such folder")
    tables = StudyTables(folder)
    plots_dir = os.path.join(folder, "plots")
    os.makedirs(plots_dir, exist_ok=True)
    first = next((r for r in tables.reports.values() if r), {})
    sections = [table(["", ""], [
        ["deck", first.get("deck", "? (no variant has a run_report.json yet)")],
        ["tessera", f"{first.get('tessera', {}).get('version', '?')} (commit "
                    f"{first.get('tessera', {}).get('commit', '?')})"],
        ["variants", len(tables.variants)],
        ["finished", sum(f["status"] == "finished" for f in tables.figures)],
        ["quantity", tables.quantity or "none (the deck's [study] has no quantity)"],
        ["mesh error", "estimated (mesh_error.csv)" if tables.mesh_error or tables.error
                       else "not estimated"]])]
    sections.append("<h2>Parameters varied</h2>")
    sections.append(table(["parameter", "values"], [
        [p, ", ".join(dict.fromkeys(f[p] for f in tables.figures))] for p in tables.params]))
    header, rows = variant_rows(tables)
    sections.append("<h2>Variants</h2>")
    sections.append(table(header, rows, bad=lambda r: r[len(tables.params) + 1] != "finished"))
    if tables.flags:
        fheader, frows = tables.flags
        sections.append("<h2>Trends smaller than the mesh error</h2>")
        if frows:
            sections.append("<p class=\"note\">Between these variants the quantity changes by "
                            "less than their combined mesh error: the trend may be the mesh's.</p>")
            sections.append(table(fheader, [[r[h] for h in fheader] for r in frows]))
        else:
            sections.append("<p>none: every trend is larger than the mesh error</p>")
    if tables.quantity:
        sections.append(f"<h2>{esc(tables.quantity)}</h2>")
        varying = tables.varying()
        if not varying:
            sections.append("<p>no parameter takes more than one value</p>")
        for p in varying:
            png = quantity_plot(tables, p, plots_dir)
            sections.append(image(png, f"{tables.quantity} against {p}") if png
                            else f"<p class=\"note\">no variant has {esc(tables.quantity)}</p>")
    sections.append("<h2>Curves</h2>")
    for sweep in tables.sweeps:
        png, caption = study_iv_plot(tables, sweep, plots_dir, args.contact)
        sections.append(image(png, caption) if png else f"<p class=\"note\">{esc(caption)}</p>")
    sections.append("<h2>Mesh cross-sections</h2>")
    for v in tables.variants:
        png, note = cross_section(os.path.join(folder, v, "results.h5"), plots_dir,
                                  f"mesh_cut_{safe_stem(v)}", v, args.normal, args.at)
        sections.append(f"<h3>{esc(v)}</h3>")
        sections.append(image(png, note) if png else f"<p class=\"note\">{esc(note)}</p>")
    path = os.path.join(folder, "report.html")
    write_text(path, page(f"tessera study: {os.path.basename(os.path.abspath(folder))}", sections))
    return path


# --------------------------------------------------------------------------


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Plots and report.html for a tessera run or study folder "
                    "(docs/results.md, \"Plots and report\").")
    parser.add_argument("mode", choices=["run", "study"], help="the kind of folder")
    parser.add_argument("dir", help="the output folder (tessera run/study -o DIR)")
    parser.add_argument("--normal", default="y",
                        help="the cross-section's plane normal: x, y, z or a,b,c (default y)")
    parser.add_argument("--at", type=float, default=None,
                        help="the plane's position along the normal in µm "
                             "(default: the middle of the mesh's bounding box)")
    parser.add_argument("--contact", default=None,
                        help="plot this contact's current (default: the one that matters)")
    args = parser.parse_args(argv)
    try:
        import matplotlib

        matplotlib.use("Agg")
        import h5py  # noqa: F401
        import numpy  # noqa: F401
    except ImportError as e:
        print(f"tessera-plots: {e.name or e} is not installed: install python3-matplotlib and "
              "python3-h5py (scripts/setup does)", file=sys.stderr)
        return EXIT_MISSING_MODULE
    try:
        path = (run_report if args.mode == "run" else study_report)(args.dir, args)
    except PlotError as e:
        print(f"tessera-plots: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"tessera-plots: report in {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
