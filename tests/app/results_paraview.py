# SPDX-License-Identifier: GPL-3.0-or-later
"""docs/results.md's ParaView section followed in ParaView itself.

    xvfb-run -a pvpython tests/app/results_paraview.py DIR SWEEP_PVD CONTACT PNG

Needs ParaView: Debian 12's `paraview` (about 440 MB) removes
libvtk9-dev and python3-vtk9, which the build and the tests need, so it is
not in scripts/setup and not run by `scripts/test` (install it for this
check, then reinstall those two; tests/app/results_walkthrough.py runs the
same recipe with VTK's filters in CI). On a run folder DIR it opens
`fields/SWEEP_PVD` as the document says, walks its time steps (the swept
voltage), and at the last one: reads the bias from the field data, runs
Threshold on `region` to silicon, Slice normal x at three planes across the
channel and Integrate Variables, and compares the integral of J (times 1e-8,
um^2 to cm^2) with I(CONTACT) from the field data. Then it colours the
silicon by |J| with the document's Python Annotation of the bias and saves
a picture to PNG. Prints one line per check and `paraview: ok`, or exits 1.
"""
import sys

from paraview import servermanager
from paraview.simple import (PVDReader, Threshold, Slice, IntegrateVariables, PythonAnnotation,
                             GetActiveViewOrCreate, Show, ColorBy, ResetCamera, SaveScreenshot,
                             GetAnimationScene, UpdatePipeline)

FAILED = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        FAILED.append(what)


def field_value(source, name):
    data = servermanager.Fetch(source)
    return data.GetFieldData().GetAbstractArray(name)


def main():
    folder, pvd, contact, png = sys.argv[1:5]
    reader = PVDReader(FileName=f"{folder}/fields/{pvd}")
    times = list(reader.TimestepValues)
    check(len(times) >= 2 and times == sorted(times),
          f"{pvd}: {len(times)} time steps, the swept voltage, {times[0]} to {times[-1]} V")
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = times[-1]
    UpdatePipeline(time=times[-1], proxy=reader)
    regions = field_value(reader, "region_names")
    names = [regions.GetValue(k) for k in range(regions.GetNumberOfValues())]
    terminal = field_value(reader, f"I({contact})").GetValue(0)
    print(f"regions {names}; I({contact}) = {terminal:.6e} A at t = {times[-1]} V")
    silicon = names.index("silicon")
    threshold = Threshold(Input=reader, Scalars=["CELLS", "region"])
    threshold.LowerThreshold = silicon - 0.5
    threshold.UpperThreshold = silicon + 0.5
    bounds = servermanager.Fetch(threshold).GetBounds()
    for share in (0.4, 0.5, 0.6):
        x = bounds[0] + share * (bounds[1] - bounds[0])
        cut = Slice(Input=threshold)
        cut.SliceType = "Plane"
        cut.SliceType.Origin = [x, 0, 0]
        cut.SliceType.Normal = [1, 0, 0]
        integral = servermanager.Fetch(IntegrateVariables(Input=cut))
        through = integral.GetPointData().GetArray("J").GetTuple3(0)[0] * 1e-8
        rel = abs(abs(through) - abs(terminal)) / abs(terminal)
        check(rel <= 0.01, f"Integrate Variables on Slice x = {x:.4f} um: {through:.6e} A "
                           f"against I({contact}) {terminal:.6e} A, {100 * rel:.2f}% (within 1%)")
    annotation = PythonAnnotation(Input=threshold)
    annotation.ArrayAssociation = "Field Data"
    # ParaView names a field-data array V(drain) as the variable Vdrain.
    annotation.Expression = f'"V(drain) = %.2f V, I({contact}) = %.3e A" % (Vdrain[0], I{contact}[0])'
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [1000, 600]
    display = Show(threshold, view)
    ColorBy(display, ("POINTS", "J", "Magnitude"))
    display.RescaleTransferFunctionToDataRange(True)
    display.SetScalarBarVisibility(view, True)
    Show(annotation, view)
    view.CameraPosition = [bounds[0] - 1, bounds[2] - 1.5, bounds[5] + 1]
    view.CameraFocalPoint = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                             (bounds[4] + bounds[5]) / 2]
    view.CameraViewUp = [0, 0, 1]
    ResetCamera(view)
    SaveScreenshot(png, view, ImageResolution=[1000, 600])
    print(f"picture: {png}")
    if FAILED:
        print(f"paraview: {len(FAILED)} checks failed")
        return 1
    print("paraview: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
