# SPDX-License-Identifier: GPL-3.0-or-later
"""Reading, writing, I-V figures and HTML shared by tessera_plots.py's modes."""

import csv
import html
import json
import math
import os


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


def plots_folder(folder):
    """DIR/plots, made if missing; refused when it is a symbolic link, which
    would put the pictures outside the folder."""
    path = os.path.join(folder, "plots")
    if os.path.islink(path):
        raise PlotError(f"{path}: a symbolic link; remove it (the plots stay inside the folder)")
    os.makedirs(path, exist_ok=True)
    return path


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
        # Down to 15 decades below the largest: a current at zero bias is
        # rounding noise (1e-30 A) that would squash the curve.
        log.set_ylim(max(min(positive) / 3, max(positive) * 1e-15), max(positive) * 3)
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
    groups = split_curves(rows, swept, held)
    for label, members in groups:
        series.append((label, [r[f"V({swept})"] for r in members],
                       [r[f"I({contact})"] for r in members], {}))
    fig = iv_figure(f"{sweep['name']}: I({contact}) against V({swept})", swept, contact, series)
    mark_thresholds(fig, sweep.get("figures", {}), groups)
    return contact, save_figure(fig, plots_dir, f"iv_{safe_stem(sweep['name'])}")


THRESHOLDS = [("vth_constant_current_V", "Vth (constant current)"),
              ("vth_max_gm_V", "Vth (max gm)"), ("vth_max_gm_saturation_V", "Vth (max gm, sat.)")]


def mark_thresholds(fig, figures, groups):
    """A dotted vertical line at each curve's threshold voltage (run_report's
    `vth_*@V(c)=v` figures), in the curve's colour: the constant-current one
    when the deck sets threshold_current, else the max-gm one."""
    marked = False
    for g, (_, members) in enumerate(groups):
        for name, text in THRESHOLDS:
            value = None
            for key, v in figures.items():
                base, _, condition = key.partition("@")
                c, _, at = condition.partition("=")
                if base != name or not c.startswith("V(") or not isinstance(v, (int, float)):
                    continue
                if len(groups) == 1 or abs(members[0].get(c, math.nan) - number(at)) < 1e-9:
                    value = v
            if value is None:
                continue
            for ax in fig.axes:
                colour = ax.get_lines()[g].get_color()
                ax.axvline(value, color=colour, linestyle=":", linewidth=1,
                           label=f"{text} = {value:.3g} V" if ax is fig.axes[0] else None)
            marked = True
            break
    if marked:
        fig.axes[0].legend(fontsize=7, loc="upper left")


# --------------------------------------------------------------------------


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
                         l.get("interface_triangles_cut_short"), first.get("min"),
                         first.get("max")])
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
