"""Reads a reference-DEM run's VTK output back with VTK's own XML reader (Debian's python3-vtk9).

    /usr/bin/python3 examples/dem/tests/vtk_read_back.py OUTPUT_DIR

For particles.pvd and bonds.pvd: every frame listed exists and is read by vtkXMLPolyDataReader;
its FieldData TimeValue and Step match the .pvd entry; times increase; every frame has one point
per sphere (summary.json 'particles'), one vertex per sphere, and no line (before hydrate formed) or one per bond
formed ('bonds_initial'); radii are positive and finite, bond states are codes 0-3, and the broken
fraction of the last frame is summary.json's 'breakage_end'. Exit 1 with the reason otherwise.
"""
import json
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import vtk
from vtk.util.numpy_support import vtk_to_numpy


def fail(message):
    print(f"vtk_read_back: {message}", file=sys.stderr)
    sys.exit(1)


def read(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    if reader.GetErrorCode() != 0 or reader.GetOutput().GetNumberOfPoints() == 0:
        fail(f"{path}: VTK could not read it")
    return reader.GetOutput()


def frames(out, series):
    pvd = out / f"{series}.pvd"
    if not pvd.exists():
        fail(f"{pvd} missing")
    entries = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
    if len(entries) < 2:
        fail(f"{pvd}: {len(entries)} frames, expected several")
    times = [float(e.get("timestep")) for e in entries]
    if any(b <= a for a, b in zip(times, times[1:])):
        fail(f"{pvd}: times do not increase: {times}")
    for e in entries:
        data = read(out / e.get("file"))
        field = data.GetFieldData()
        if field.GetArray("TimeValue").GetValue(0) != float(e.get("timestep")):
            fail(f"{e.get('file')}: TimeValue differs from the .pvd's timestep")
        if field.GetArray("Step").GetValue(0) != int(e.get("step")):
            fail(f"{e.get('file')}: Step differs from the .pvd's step")
        yield e.get("file"), data


def main():
    out = Path(sys.argv[1])
    summary = json.loads((out / "summary.json").read_text())
    n, bonds = summary["particles"], summary["bonds_initial"]
    count = 0
    for name, data in frames(out, "particles"):
        if data.GetNumberOfPoints() != n or data.GetNumberOfVerts() != n:
            fail(f"{name}: {data.GetNumberOfPoints()} points, {data.GetNumberOfVerts()} vertices; {n} spheres")
        radius = vtk_to_numpy(data.GetPointData().GetArray("radius"))
        velocity = vtk_to_numpy(data.GetPointData().GetArray("velocity"))
        if velocity.shape != (n, 3) or not (radius > 0).all() or not all(map(math.isfinite, radius)):
            fail(f"{name}: radius or velocity arrays wrong")
        count += 1
    last = None
    for name, data in frames(out, "bonds"):
        if data.GetNumberOfPoints() != n or data.GetNumberOfLines() not in (0, bonds):
            fail(f"{name}: {data.GetNumberOfLines()} lines; {bonds} bonds formed")
        if data.GetNumberOfLines() == 0:  # a frame of the sample's preparation, before hydrate formed
            continue
        state = vtk_to_numpy(data.GetCellData().GetArray("state"))
        if not ((state >= 0) & (state <= 3)).all():
            fail(f"{name}: bond state outside 0-3")
        last = state
    broken = float((last != 0).mean())
    if abs(broken - summary["breakage_end"]) > 1e-6:
        fail(f"last frame: broken fraction {broken}, summary.json breakage_end {summary['breakage_end']}")
    print(f"vtk_read_back: {count} frames of {n} spheres and {bonds} bonds read by VTK "
          f"{vtk.vtkVersion.GetVTKVersion()}; last frame broken fraction {broken:.4f} = breakage_end")


if __name__ == "__main__":
    main()
