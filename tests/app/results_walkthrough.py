# SPDX-License-Identifier: GPL-3.0-or-later
"""docs/results.md followed step by step on a fresh nMOS run folder.

    python3 tests/app/results_walkthrough.py DIR SWEEP

Every snippet of the document is run as it is written there (pandas for the
CSV, h5py for results.h5, VTK's reader for the VTU), and its ParaView recipe
for the current through a cross section (Threshold on `region` to the
semiconductor, Slice normal x, Integrate Variables) is run with the VTK
filters ParaView's are made of: vtkThreshold, vtkCutter, vtkIntegrateAttributes.
Prints one line per check and `walkthrough: ok` when all pass; exits 1 with
the failing check otherwise, 3 when pandas, h5py or vtk is missing.
"""
import glob
import os
import sys

try:
    import h5py
    import numpy as np
    import pandas as pd
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError as e:
    print(f"walkthrough: {e} (install python3-pandas, python3-h5py and python3-vtk9)")
    sys.exit(3)

FAILED = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        FAILED.append(what)


def csv_steps(folder, sweep):
    """`<sweep>.csv`: read with pandas; V(...) and I(...) for every contact."""
    iv = pd.read_csv(os.path.join(folder, f"{sweep}.csv"))
    contacts = [c[2:-1] for c in iv.columns if c.startswith("V(")]
    check(all(f"I({c})" in iv.columns for c in contacts) and "newton_iterations" in iv.columns,
          f"{sweep}.csv: V and I columns for {contacts} and newton_iterations")
    return iv, contacts


def h5_steps(folder, sweep, iv, contacts):
    """`results.h5`: the layout the document lists, in bias order, with units."""
    f = h5py.File(os.path.join(folder, "results.h5"), "r")
    xyz = f["mesh/points"][:]
    check(f["mesh/points"].attrs["units"] in ("um", b"um"), "mesh/points in um")
    names = list(f[f"fields/{sweep}"].keys())
    check(names == sorted(names) and all(len(n) == 5 and n.isdigit() for n in names),
          f"fields/{sweep}: {len(names)} groups named 00000, 00001, ... in order")
    check(len(names) == len(iv), f"one group per CSV row ({len(iv)})")
    for k, (name, point) in enumerate(f[f"fields/{sweep}"].items()):
        E = point["E"][:]
        units = point["E"].attrs["units"]
        check(E.shape == (len(xyz), 3) and units in ("V/cm", b"V/cm"),
              f"point {name}: E is n x 3 in V/cm")
        for c in contacts:
            same_v = abs(point.attrs[f"V({c})"] - iv[f"V({c})"][k]) <= 1e-12
            same_i = abs(point.attrs[f"I({c})"] - iv[f"I({c})"][k]) <= 1e-9 * max(
                abs(iv[f"I({c})"][k]), 1e-30)
            check(same_v and same_i, f"point {name}: V({c}), I({c}) as the CSV's row {k}")
    check(all(f"mesh/contacts/{c}" in f for c in contacts), "mesh/contacts/<contact> for each")
    regions = [r.decode() if isinstance(r, bytes) else r for r in f["mesh/region_names"][:]]
    check(all(f"mesh/regions/{r}" in f for r in regions), f"mesh/regions/<region> for {regions}")
    last = f[f"fields/{sweep}/{names[-1]}"]
    df = pd.DataFrame({"x": xyz[:, 0], "y": xyz[:, 1], "z": xyz[:, 2],
                       "psi": last["psi"][:], "Jx": last["J"][:, 0]})
    check(len(df) == len(xyz) and np.isfinite(df["psi"]).all(), "a field as a pandas table")
    return f, regions


def vtu_steps(folder, sweep, iv, contacts):
    """`fields/*.vtu`: the reader of the document's snippet, the field data."""
    last = len(iv) - 1
    path = os.path.join(folder, "fields", f"{sweep}_{last}.vtu")
    check(os.path.exists(path), f"fields/{sweep}_{last}.vtu exists")
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    E = vtk_to_numpy(g.GetPointData().GetArray("E"))
    check(E.shape[1] == 3, "VTU point data E has 3 components")
    for c in contacts:
        v = g.GetFieldData().GetArray(f"V({c})").GetValue(0)
        check(abs(v - iv[f"V({c})"][last]) <= 1e-12, f"VTU field data V({c}) = the CSV's")
    check(len(glob.glob(os.path.join(folder, "fields", f"{sweep}*.pvd"))) >= 1, "a .pvd")
    return g


def cross_section_current(g, semiconductor_indices, x):
    """The document's ParaView recipe: Threshold region, Slice normal x,
    Integrate Variables; the integral of J_x times 1e-8 (um^2 to cm^2), A."""
    threshold = vtk.vtkThreshold()
    threshold.SetInputData(g)
    threshold.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_CELLS,
                                     "region")
    threshold.SetLowerThreshold(min(semiconductor_indices) - 0.5)
    threshold.SetUpperThreshold(max(semiconductor_indices) + 0.5)
    threshold.SetThresholdFunction(vtk.vtkThreshold.THRESHOLD_BETWEEN)
    plane = vtk.vtkPlane()
    plane.SetOrigin(x, 0, 0)
    plane.SetNormal(1, 0, 0)
    cutter = vtk.vtkCutter()
    cutter.SetInputConnection(threshold.GetOutputPort())
    cutter.SetCutFunction(plane)
    integrate = vtk.vtkIntegrateAttributes()
    integrate.SetInputConnection(cutter.GetOutputPort())
    integrate.Update()
    J = integrate.GetOutput().GetPointData().GetArray("J")
    return J.GetTuple3(0)[0] * 1e-8


def main():
    folder, sweep, contact = sys.argv[1], sys.argv[2], sys.argv[3]
    iv, contacts = csv_steps(folder, sweep)
    f, regions = h5_steps(folder, sweep, iv, contacts)
    g = vtu_steps(folder, sweep, iv, contacts)
    materials = [m.decode() if isinstance(m, bytes) else m for m in f["mesh/region_materials"][:]]
    semiconductor = [k for k, m in enumerate(materials) if m == "Si"]
    check(len(semiconductor) == 1, f"one silicon region among {regions}")
    xyz = f["mesh/points"][:]
    terminal = iv[f"I({contact})"].iloc[-1]
    # Planes across the channel, away from the contacts: the current into
    # the contact at x_max flows towards -x, so the integral of J_x is
    # minus I(contact) when the contact is at the far end.
    lo, hi = xyz[:, 0].min(), xyz[:, 0].max()
    for share in (0.4, 0.5, 0.6):
        x = lo + share * (hi - lo)
        through = cross_section_current(g, semiconductor, x)
        rel = abs(abs(through) - abs(terminal)) / abs(terminal)
        check(rel <= 0.01, f"current through x = {x:.4f} um: {through:.6e} A against "
                           f"I({contact}) = {terminal:.6e} A, {100 * rel:.2f}% (within 1%)")
    if FAILED:
        print(f"walkthrough: {len(FAILED)} checks failed")
        return 1
    print("walkthrough: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
