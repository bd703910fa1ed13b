# SPDX-License-Identifier: GPL-3.0-or-later
"""A study's variants against a reference curve (`study DIR --reference CSV`).

The reference is a tessera curve CSV of one of the study's sweeps, run on a
finer mesh (the main job's: the layered mesh at twice the refinement). Each
variant's current is compared point by point with it. A coarser run of the
same kind (`--reference-check CSV`, the layered mesh at mc = 1) gives the
Richardson estimate of how far the reference itself is from converged:
|I_ref − I_check| / (r^p − 1), with r the ratio of cell sizes, taken from
the node counts as (N_ref / N_check)^(1/3) when each CSV has its
run_report.json beside it (same name, `.json`), and p = 1, the
conservative order (docs/deck.md, "[study.mesh_error]"); without the node
counts, the plain difference. A variant's difference to the reference is
a mesh error only where it is larger than that.
"""

import json
import math
import os

from plots_common import (PlotError, curve_columns, esc, image, iv_figure, main_current,
                          parse_rows, read_csv, save_figure, table)


def read_curve(path):
    """Rows of a curve CSV as {column: float}, and its header."""
    header, body = read_csv(path)
    if not any(h.startswith("I(") for h in header):
        raise PlotError(f"{path}: no I(<contact>) column: not a tessera curve CSV")
    return header, parse_rows(header, body)


def bias_key(row, volts):
    return tuple(round(row[f"V({c})"], 9) for c in volts)


def relative(i, ref):
    return 100 * (i / ref - 1) if ref and not math.isnan(i) else math.nan


class Reference:
    """The reference curve (and its check) matched to the study's variants."""

    def __init__(self, tables, sweep, args):
        self.sweep = sweep
        self.label = args.reference_label or "reference"
        self.header, self.rows = read_curve(args.reference)
        volts, amps = curve_columns(self.header)
        self.volts = volts
        rows = tables.parsed_rows(sweep)
        if not rows:
            raise PlotError(f"--reference-sweep {sweep}: no such sweep in study.csv")
        self.swept = tables.swept_contact(sweep, rows)
        self.contact = main_current(self.rows, self.swept, amps, args.contact)
        self.ref = {bias_key(r, volts): r[f"I({self.contact})"] for r in self.rows}
        self.check = None
        self.richardson = 1.0  # 1 / (r^p - 1)
        if args.reference_check:
            _, check_rows = read_curve(args.reference_check)
            self.check = {bias_key(r, volts): r[f"I({self.contact})"] for r in check_rows}
            self.richardson = richardson_factor(args.reference, args.reference_check)
        self.variants = {}
        for v in tables.variants:
            self.variants[v] = {bias_key(r, volts): r[f"I({self.contact})"]
                                for r in rows if r["variant"] == v}

    def points(self):
        return sorted(self.ref, key=lambda k: k[self.volts.index(self.swept)])

    def swept_value(self, key):
        return key[self.volts.index(self.swept)]

    def reference_error(self, key):
        """The reference's Richardson error estimate in % of it, or NaN
        without a check run."""
        if not self.check or key not in self.check:
            return math.nan
        return abs(relative(self.check[key], self.ref[key])) * self.richardson


def nodes_beside(csv_path):
    """The node count in the run_report.json kept beside a curve CSV."""
    report = os.path.splitext(csv_path)[0] + ".json"
    try:
        with open(report, encoding="utf-8") as f:
            return float(json.load(f)["mesh"]["nodes"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def richardson_factor(reference, check, order=1.0):
    """1 / (r^p − 1), r the cell size ratio from the node counts; 1 (the
    plain difference) when they are not known or not finer."""
    fine, coarse = nodes_beside(reference), nodes_beside(check)
    if not fine or not coarse or fine <= coarse:
        return 1.0
    return 1.0 / ((fine / coarse) ** (order / 3.0) - 1.0)


def difference_plot(ref, plots_dir):
    """Each variant's difference to the reference (%) against the swept
    voltage, with the reference's own error band."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    keys = ref.points()
    x = [ref.swept_value(k) for k in keys]
    band = [ref.reference_error(k) for k in keys]
    if not all(math.isnan(b) for b in band):
        ax.fill_between(x, [-b for b in band], band, color="0.8",
                        label=f"{ref.label}'s own error (Richardson)")
    for v, curve in ref.variants.items():
        ax.plot(x, [relative(curve.get(k, math.nan), ref.ref[k]) for k in keys], marker="o",
                markersize=3, label=v)
    ax.axhline(0, color="k", linewidth=0.8)
    ax.set_xlabel(f"V({ref.swept}) [V]")
    ax.set_ylabel(f"I({ref.contact}) − reference [%]")
    ax.set_title(f"{ref.sweep}: difference to the {ref.label}")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return save_figure(fig, plots_dir, f"reference_difference_{ref.sweep}")


def overlay_plot(ref, plots_dir):
    series = [(f"{ref.label}", [ref.swept_value(k) for k in ref.points()],
               [ref.ref[k] for k in ref.points()], {"color": "k", "linewidth": 2.5})]
    for v, curve in ref.variants.items():
        keys = [k for k in ref.points() if k in curve]
        series.append((v, [ref.swept_value(k) for k in keys], [curve[k] for k in keys], {}))
    fig = iv_figure(f"{ref.sweep}: every variant and the {ref.label}", ref.swept, ref.contact,
                    series)
    return save_figure(fig, plots_dir, f"reference_iv_{ref.sweep}")


def difference_table(ref):
    header = [f"V({ref.swept}) [V]", f"{ref.label} I({ref.contact}) [A]", "reference error [%]"]
    header += [f"{v} [%]" for v in ref.variants] + ["closest"]
    rows = []
    for k in ref.points():
        diffs = {v: relative(c.get(k, math.nan), ref.ref[k]) for v, c in ref.variants.items()}
        known = {v: abs(d) for v, d in diffs.items() if not math.isnan(d)}
        closest = min(known, key=known.get) if known else ""
        err = ref.reference_error(k)
        if closest and not math.isnan(err) and len(known) > 1:
            spread = sorted(known.values())
            if spread[1] - spread[0] < err:  # the two best differ by less than the reference knows
                closest += " (within the reference's error)"
        rows.append([ref.swept_value(k), f"{ref.ref[k]:.5g}",
                     "" if math.isnan(err) else f"{err:.2f}"] +
                    ["" if math.isnan(d) else f"{d:+.2f}" for d in diffs.values()] + [closest])
    return header, rows


def findings(ref):
    """Sentences for the report: at the first and the last point, how the
    variants compare with each other and with the reference, and whether
    each difference to the reference exceeds the reference's own error."""
    keys = ref.points()
    out = []
    for key in dict.fromkeys([keys[0], keys[-1]]) if keys else []:
        v = ref.swept_value(key)
        err = ref.reference_error(key)
        have = {name: c[key] for name, c in ref.variants.items() if key in c}
        if len(have) >= 2:
            (a, ia), (b, ib) = sorted(have.items(), key=lambda kv: -abs(kv[1]))[:2]
            if ib != 0:
                out.append(f"At V({ref.swept}) = {v:g} V, {a} carries {abs(ia / ib):.3g}× the "
                           f"current of {b}.")
        for name, i in have.items():
            d = relative(i, ref.ref[key])
            if math.isnan(d):  # a reference current of 0 has no relative difference
                continue
            verdict = ("beyond the reference's own error, so a mesh error of that size"
                       if math.isnan(err) or abs(d) > err else
                       "within the reference's own error: not resolved by this reference")
            out.append(f"At V({ref.swept}) = {v:g} V, {name} is {d:+.1f}% off the {ref.label}"
                       + ("" if math.isnan(err) else f" (whose own error is ±{err:.1f}%)")
                       + f": {verdict}.")
    return out


def reference_sections(tables, args, plots_dir):
    """The report's "Against the reference" sections."""
    sweep = args.reference_sweep or (tables.sweeps[0] if tables.sweeps else None)
    ref = Reference(tables, sweep, args)
    sections = [f"<h2>Against the {esc(ref.label)}</h2>",
                f"<p>Reference: <code>{esc(args.reference)}</code>"
                + (f"; its own error is the Richardson estimate from the coarser run "
                   f"<code>{esc(args.reference_check)}</code>: their difference times "
                   f"{ref.richardson:.2f} (1/(r − 1), r the cell size ratio from the node "
                   "counts, first order)" if args.reference_check else "")
                + ". A variant's difference to the reference is its mesh error where it exceeds "
                  "the reference's own error.</p>"]
    sections.append("<ul>" + "".join(f"<li>{esc(line)}</li>" for line in findings(ref)) + "</ul>")
    header, rows = difference_table(ref)
    sections.append(table(header, rows))
    sections.append(image(overlay_plot(ref, plots_dir), f"{ref.sweep}: I({ref.contact}) of every "
                          f"variant and the {ref.label}, linear and log axes"))
    sections.append(image(difference_plot(ref, plots_dir),
                          f"{ref.sweep}: each variant's difference to the {ref.label}"))
    return sections
