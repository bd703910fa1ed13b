# SPDX-License-Identifier: GPL-3.0-or-later
"""`tessera_plots.py study DIR`: a study folder's curves, quantity and meshes."""

import math
import os

from plots_common import (PlotError, curve_columns, esc, image, iv_figure, main_current, number,
                          page, plots_folder, read_csv, read_json, safe_stem, save_figure,
                          split_curves, table, write_text)
from plots_mesh import cross_section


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
        if k < len(fheader) and fheader[k] == "refined_status":  # [study.mesh_error]'s twins
            k += 1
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

    def parsed_rows(self, sweep):
        """study.csv's rows of `sweep`: the V(...) and I(...) cells as
        numbers, and `variant`."""
        return [dict({h: number(r[h]) for h in self.curve_header if h.startswith(("V(", "I("))},
                     variant=r["variant"]) for r in self.curves if r["sweep"] == sweep]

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
    parsed = tables.parsed_rows(sweep)
    if not parsed:
        return None, f"{sweep}: no converged point in study.csv"
    volts, amps = curve_columns(tables.curve_header)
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
    plots_dir = plots_folder(folder)
    first = next((r for r in tables.reports.values() if r), {})
    sections = [table(["", ""], [
        ["deck", first.get("deck", "? (no variant has a run_report.json yet)")],
        ["tessera", f"{first.get('tessera', {}).get('version', '?')} (commit "
                    f"{first.get('tessera', {}).get('commit', '?')})"],
        ["variants", len(tables.variants)],
        ["finished", sum(f["status"] == "finished" for f in tables.figures)],
        ["quantity", tables.quantity or "none (the deck's [study] has no quantity)"],
        ["mesh error", "estimated (mesh_error.csv)" if tables.mesh_error or tables.error
                       else "against the reference below" if getattr(args, "reference", None)
                       else "not estimated"]])]
    sections.append("<h2>Parameters varied</h2>")
    sections.append(table(["parameter", "values"], [
        [p, ", ".join(dict.fromkeys(f[p] for f in tables.figures))] for p in tables.params]))
    header, rows = variant_rows(tables)
    sections.append("<h2>Variants</h2>")
    sections.append(table(header, rows, bad=lambda r: r[len(tables.params) + 1] != "finished"))
    if getattr(args, "reference", None):
        from plots_reference import reference_sections

        sections += reference_sections(tables, args, plots_dir)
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
            caption = f"{tables.quantity} against {p}"
            caption += " (error bars: mesh error)" if tables.error else ""
            sections.append(image(png, caption) if png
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
