"""Loads tilth.pvsm in ParaView (headless, under an Xvfb of its own), renders it at the last
time and saves a screenshot; exit 0 when the state loaded both series and the picture shows
them (enough pixels differ from the background).

Usage: tests/post/run_in_xvfb.sh pvpython view_paraview_state.py STATE.pvsm SHOT.png \
         MIN_MACHINE_POINTS
"""
import os
import sys

from paraview import servermanager
from paraview.simple import GetActiveViewOrCreate, GetSources, LoadState, SaveScreenshot
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

state, shot, min_machine_points = sys.argv[1], sys.argv[2], int(sys.argv[3])
LoadState(state)
view = GetActiveViewOrCreate('RenderView')
failures = []
# By what they read (ParaView may rename readers after their files on loading).
sources = list(GetSources().values())
def reading(name):
    found = [s for s in sources if hasattr(s, 'FileName') and str(s.FileName).endswith(name)]
    return found[0] if found else None
for name in ('particles.pvd', 'machine.pvd'):
    if reading(name) is None:
        failures.append(f'the state reads no {name}')
if not any(s.GetXMLName() == 'Glyph' for s in sources):
    failures.append('the state has no sphere glyphs')
machine = reading('machine.pvd')
if machine is not None:
    times = list(machine.TimestepValues) or [0.0]
    view.ViewTime = times[-1]
    machine.UpdatePipeline(times[-1])
    n = servermanager.Fetch(machine).GetNumberOfPoints()
    if n < min_machine_points:
        failures.append(f'machine series has {n} points, want >= {min_machine_points}')
SaveScreenshot(shot, view, ImageResolution=[640, 360])
png = vtkPNGReader()
png.SetFileName(shot)
png.Update()
img = vtk_to_numpy(png.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
background = img[0]
differs = (abs(img - background).sum(axis=1) > 30).mean()
if differs < 0.01:
    failures.append(f'only {differs:.2%} of the screenshot differs from the background')
for f in failures:
    print('FAIL', f)
print(f'state loaded; {differs:.1%} of the picture shows data' if not failures else 'failed')
sys.stdout.flush()
# Why _exit: ParaView's render window under Xvfb fails its GLX teardown (X error, exit 1)
# after everything above has been checked and written.
os._exit(1 if failures else 0)
