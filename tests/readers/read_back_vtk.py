#!/usr/bin/python3
"""Reads a `wallbench run` folder's particles.pvd and its .vtu frames back with VTK's own readers
(Debian python3-vtk9) and checks what a ParaView user relies on: the collection lists every frame
with its time as two parts (fluid 0, wall 1), each piece parses, has the run's fluid particle count (and a wall of its own count), the
point fields velocity (3 components), density, pressure, id and type, finite values, the time as
field data equal to the collection's, unique fluid ids, and a last frame at the run's end time.

usage: read_back_vtk.py RUN_DIR      exit 0 when every check holds, 1 otherwise, 77 without VTK
"""
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
except ImportError:
    print("read_back_vtk: VTK's Python modules are missing (apt-get install python3-vtk9)")
    sys.exit(77)

run = sys.argv[1]
summary = json.load(open(os.path.join(run, "summary.json")))
problems = []

datasets = ET.parse(os.path.join(run, "particles.pvd")).getroot().find("Collection").findall("DataSet")
frames = {}
for d in datasets:
    frames.setdefault(float(d.get("timestep")), {})[d.get("part")] = d.get("file")
if len(frames) != summary["frames"]:
    problems.append(f"particles.pvd lists {len(frames)} times, summary.json says {summary['frames']} frames")

# The fluid keeps its particles; a wall may regenerate its own every step (ghosts), so its count is
# the frame's, and must be positive and the same in every field.
fluid_count = summary["fluid_particles"]
for time, parts in sorted(frames.items()):
    if sorted(parts) != ["0", "1"]:
        problems.append(f"t = {time}: parts {sorted(parts)} instead of fluid 0 and wall 1")
        continue
    for part, name in parts.items():
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(run, name))
        reader.Update()
        grid = reader.GetOutput()
        where = f"{name} (t = {time})"
        count = fluid_count if part == "0" else grid.GetNumberOfPoints()
        if grid.GetNumberOfPoints() != count or grid.GetNumberOfCells() != count or count <= 0:
            problems.append(f"{where}: {grid.GetNumberOfPoints()} points, {grid.GetNumberOfCells()} cells, expected {count} > 0")
        points = grid.GetPointData()
        for field, components in (("velocity", 3), ("density", 1), ("pressure", 1), ("id", 1), ("type", 1)):
            array = points.GetArray(field)
            if array is None:
                problems.append(f"{where}: no point field '{field}'")
                continue
            if array.GetNumberOfComponents() != components or array.GetNumberOfTuples() != count:
                problems.append(f"{where}: '{field}' has {array.GetNumberOfComponents()} components x {array.GetNumberOfTuples()}")
            values = vtk_to_numpy(array)
            if not (values == values).all() or (abs(values) == math.inf).any():
                problems.append(f"{where}: '{field}' holds non-finite values")
        types = vtk_to_numpy(points.GetArray("type")) if points.GetArray("type") is not None else None
        if types is not None and (types != int(part)).any():
            problems.append(f"{where}: 'type' is not {part} everywhere")
        if part == "0" and points.GetArray("id") is not None:
            ids = vtk_to_numpy(points.GetArray("id"))
            if len(set(ids.tolist())) != len(ids):
                problems.append(f"{where}: fluid ids repeat")
        stamp = grid.GetFieldData().GetArray("TimeValue")
        if stamp is None or abs(stamp.GetValue(0) - time) > 1e-9 * max(1.0, abs(time)):
            problems.append(f"{where}: field TimeValue {None if stamp is None else stamp.GetValue(0)} differs from the collection's {time}")

if frames and abs(max(frames) - summary["sim_time"]) > 1e-9 * max(1.0, summary["sim_time"]):
    problems.append(f"the last frame is at t = {max(frames)}, the run ended at {summary['sim_time']}")
for p in problems:
    print("read_back_vtk:", p)
print(f"read_back_vtk: {len(frames)} frames x 2 parts read by VTK {'with ' + str(len(problems)) + ' problem(s)' if problems else 'clean'}")
sys.exit(1 if problems else 0)
