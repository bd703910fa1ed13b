#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Plots and an HTML report for tessera's output folders.

    tessera_plots.py run DIR    [--normal y] [--at POS] [--contact NAME]
    tessera_plots.py study DIR  [--normal y] [--at POS] [--contact NAME]
                                [--reference CSV [--reference-check CSV] [--reference-label L]]

`run` reads one `tessera run` folder (docs/results.md) and draws, per
sweep, the I-V curve of the current that matters (linear and log axes, one
curve per outer voltage of a nested sweep), and a cross-section of the
mesh: every tetrahedron cut by a plane, the polygons coloured by region
with their edges drawn thin, plus a zoomed panel around the thinnest
region of the cut (the gate oxide of a MOSFET), where the layered mesh at
the Si/SiO2 interface is. `study` reads a `tessera study` folder and
overlays every variant's curves, draws the study's quantity against each
parameter that varies (with the mesh error as error bars when the study
estimated it) and a cross-section per variant; with `--reference`, every
variant against a finer run of one sweep, point by point (the main job's
layered against plain comparison, plots_reference.py).

Why: a run leaves numbers (CSV, HDF5, JSON); a device engineer first wants
to see the curve, the mesh through the channel and the checks on one page.
The pictures go to DIR/plots/ (PNG and SVG), the page to DIR/report.html
(images referenced relatively, so the folder can be moved or shared).
Every file is written to a temporary file in its folder and renamed over
the target, so a reader never sees half a file and a failure leaves the
results untouched. Exit status: 0 done, 2 bad input (missing or malformed
file), 3 matplotlib, numpy or h5py missing, 1 anything else (a bug).

Beside this file: plots_common.py (reading, writing, I-V figures, HTML),
plots_mesh.py (the cross-section), plots_study.py (the study mode),
plots_reference.py (a study against a reference curve).
"""

import argparse
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ beside the script, in the source tree

from plots_common import (  # noqa: E402
    PlotError, curve_columns, esc, fmt, image, mesh_sections, page, parse_rows, plots_folder,
    read_csv, read_json, run_iv_plot, scalar_parameters, table, write_text)
from plots_mesh import cross_section  # noqa: E402
from plots_study import study_report  # noqa: E402

EXIT_BAD_INPUT = 2
EXIT_MISSING_MODULE = 3


# --------------------------------------------------------------------------
# `run`


def run_report(folder, args):
    """Plots and report.html for one `tessera run` folder; the report's path."""
    if not os.path.isdir(folder):
        raise PlotError(f"{folder}: no such folder")
    report = read_json(os.path.join(folder, "run_report.json"))
    if not isinstance(report, dict) or "sweeps" not in report:
        raise PlotError(f"{folder}/run_report.json: not a tessera run report (no \"sweeps\")")
    # The run report's copy of the mesh report adds the discretization's time.
    mesh = report.get("mesh") or read_json(os.path.join(folder, "mesh_report.json"), required=False)
    plots_dir = plots_folder(folder)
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
    linear = sweep.get("linear", {})
    if linear:
        facts.append(["linear solves", ", ".join(
            f"{k.replace('seconds_', '')} {fmt(v)}{' s' if k.startswith('seconds_') else ''}"
            for k, v in linear.items())])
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
    parser.add_argument("--reference", default=None,
                        help="study: a curve CSV (a finer run of one sweep) to compare every "
                             "variant with")
    parser.add_argument("--reference-check", default=None,
                        help="study: a coarser run of the reference's kind, for the Richardson "
                             "estimate of the reference's own error")
    parser.add_argument("--reference-label", default=None, help="study: the reference's name")
    parser.add_argument("--reference-sweep", default=None,
                        help="study: the sweep the reference is of (default: the first)")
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
    except OSError as e:  # an unwritable folder, a file where plots/ should be
        print(f"tessera-plots: {e.filename or args.dir}: {e.strerror or e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"tessera-plots: report in {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
