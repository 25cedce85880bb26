"""Reads a tilth ParaView series with ParaView's own readers and compares it with what
tilth held (TRUTH.json, written by tests/post/paraview_test.cpp). Exit 0 when equal.

Usage: pvpython read_paraview_series.py SERIES_DIR TRUTH.json
"""
import json
import os
import sys

from paraview import servermanager
from paraview.simple import PVDReader
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

series, truth_path = sys.argv[1], sys.argv[2]  # the folder of the .pvd files
truth = json.load(open(truth_path))
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def strings(data, name):
    a = data.GetFieldData().GetAbstractArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfValues())] if a else None


for part in ('particles', 'machine'):
    if part not in truth:
        continue
    want = truth[part]
    reader = PVDReader(FileName=os.path.join(series, part + '.pvd'))
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues) if len(want['times']) > 1 else [0.0]
    check(len(times) == len(want['times']) and
          all(abs(a - b) < 1e-12 for a, b in zip(times, want['times'])),
          f'{part}: times {times} != {want["times"]}')
    # The last entry through the collection reader, as ParaView shows it.
    reader.UpdatePipeline(times[-1])
    shown = servermanager.Fetch(reader)
    check(shown.GetNumberOfPoints() == want['points'],
          f'{part}: {shown.GetNumberOfPoints()} points through the .pvd, want {want["points"]}')
    # And the file itself, array by array.
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(series, want['last_file']))
    r.Update()
    data = r.GetOutput()
    check(r.GetErrorCode() == 0, f'{part}: reader error {r.GetErrorCode()}')
    check(data.GetNumberOfPoints() == want['points'], f'{part}: point count')
    pd = data.GetPointData()
    names = sorted(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()))
    check(names == sorted(want.get('point_arrays', [])), f'{part}: arrays {names}')
    if want['points'] > 0 and 'xyz' in want:
        points = vtk_to_numpy(data.GetPoints().GetData())
        check(points.reshape(-1).tolist() == want['xyz'], f'{part}: positions differ from what tilth held')
    for name, values in want.get('values', {}).items():
        got = vtk_to_numpy(pd.GetArray(name)).reshape(-1).tolist()
        check(got == values, f'{part}: {name} differs from what tilth held')
    for name, values in want.get('field_strings', {}).items():
        check(strings(data, name) == values, f'{part}: field {name} = {strings(data, name)}')
    if part == 'machine':
        check(data.GetNumberOfPolys() == want['triangles'], 'machine: triangle count')
        if want['triangles'] > 0:
            link = vtk_to_numpy(data.GetCellData().GetArray('link')).tolist()
            check(link == want['link_of_triangle'], 'machine: link of each triangle')

for f in failures:
    print('FAIL', f)
print(f'{len(failures)} failed' if failures else 'series equals what tilth held')
sys.exit(1 if failures else 0)
