#!/usr/bin/env pvpython
"""Makes src/post/paraview_state.pvsm.in, the template of the tilth.pvsm that runs write.

Builds the common view in ParaView itself (spheres glyphed by radius, coloured by start
layer; the machine's meshes coloured by link), saves the state, keeps only the proxies and
properties that view needs (a full state is 300 kB of defaults), and puts placeholders
where the run's paths and camera go (post/paraview_state.cpp fills them in).

Usage: tests/post/run_in_xvfb.sh pvpython tools/paraview/make_state_template.py \
         SERIES_DIR OUT.pvsm.in
SERIES_DIR: a run's paraview/ folder with both particles.pvd and machine.pvd (any scene
with a bed and a machine, e.g. m1_unit_soil with --set output.paraview.every=0.01s).
"""
import os
import re
import sys
import tempfile
import xml.etree.ElementTree as ET

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, Glyph,
                             PVDReader, SaveState, Show)

series, out = os.path.abspath(sys.argv[1]), sys.argv[2]
particles_pvd = os.path.join(series, 'particles.pvd')
machine_pvd = os.path.join(series, 'machine.pvd')

particles = PVDReader(registrationName='particles', FileName=particles_pvd)
machine = PVDReader(registrationName='machine', FileName=machine_pvd)
view = GetActiveViewOrCreate('RenderView')
spheres = Glyph(registrationName='spheres', Input=particles, GlyphType='Sphere')
spheres.ScaleArray = ['POINTS', 'radius']
spheres.ScaleFactor = 2.0  # the glyph sphere has radius 0.5
spheres.GlyphMode = 'All Points'
ColorBy(Show(spheres, view), ('POINTS', 'start_layer'))
layers = GetColorTransferFunction('start_layer')
layers.InterpretValuesAsCategories = 1
layers.Annotations = ['0', '0-50 mm', '1', '50-100 mm', '2', '100-150 mm', '3', 'deeper']
layers.IndexedColors = [0.89, 0.10, 0.11, 0.22, 0.49, 0.72, 0.30, 0.69, 0.29, 0.60, 0.31, 0.64]
ColorBy(Show(machine, view), ('CELLS', 'link'))
full = tempfile.NamedTemporaryFile(suffix='.pvsm', delete=False).name
SaveState(full)

# What the view needs; everything else takes ParaView's defaults on loading.
KEEP_PROPERTIES = {
    'AnimatedPropertyName', 'AnimatedProxy', 'AnimationTime', 'Annotations',
    'AutomaticRescaleRangeMode', 'CameraFocalPoint', 'CameraParallelScale', 'CameraPosition',
    'CameraViewUp', 'ColorArrayName', 'ColorSpace', 'Cues', 'FileName', 'GlyphMode', 'GlyphType',
    'IndexedColors', 'Input', 'InterpretValuesAsCategories', 'LookupTable', 'Points', 'RGBPoints',
    'Representation', 'Representations', 'ScalarOpacityFunction', 'ScalarRangeInitialized',
    'ScaleArray', 'ScaleFactor', 'Sources', 'TimeKeeper', 'UseSeparateColorMap', 'Views',
    'Visibility'}
KEEP_GROUPS = {'animation', 'filters', 'lookup_tables', 'piecewise_functions', 'representations',
               'sources', 'timekeeper', 'views'}

tree = ET.parse(full)
state = tree.getroot().find('ServerManagerState')
proxies = {p.get('id'): p for p in state.findall('Proxy')}
keep = {item.get('id') for c in state.findall('ProxyCollection') if c.get('name') in KEEP_GROUPS
        for item in c.findall('Item')}
grown = True
while grown:  # and the proxies those refer to through kept properties
    grown = False
    for pid in list(keep):
        for prop in proxies[pid].findall('Property') if pid in proxies else []:
            if prop.get('name') in KEEP_PROPERTIES:
                for ref in prop.findall('Proxy'):
                    if ref.get('value') not in keep:
                        keep.add(ref.get('value'))
                        grown = True
for pid, proxy in proxies.items():
    if pid not in keep:
        state.remove(proxy)
        continue
    for prop in list(proxy.findall('Property')):
        if prop.get('name') not in KEEP_PROPERTIES:
            proxy.remove(prop)
        else:
            for domain in prop.findall('Domain'):
                prop.remove(domain)
for collection in list(state.findall('ProxyCollection')):
    if collection.get('name') not in KEEP_GROUPS:
        state.remove(collection)
    else:
        for item in list(collection.findall('Item')):
            if item.get('id') not in keep:
                collection.remove(item)
links = state.find('Links')
if links is not None:
    for child in list(links):
        links.remove(child)
text = ET.tostring(tree.getroot(), encoding='unicode')
os.unlink(full)

text = text.replace(machine_pvd, '@MACHINE_PVD@').replace(particles_pvd, '@PARTICLES_PVD@')
view_id = [c for c in state.findall('ProxyCollection') if c.get('name') == 'views'][0][0].get('id')
for prop, tag in (('CameraFocalPoint', 'FOCUS'), ('CameraPosition', 'EYE'), ('CameraViewUp', 'UP')):
    pattern = r'(<Property name="%s" id="%s\.%s" number_of_elements="3">\s*)' % (prop, view_id, prop)
    pattern += r'\s*'.join([r'<Element index="%d" value="[^"]*" />' % i for i in range(3)])
    text, n = re.subn(pattern, lambda m: m.group(1) + ''.join(
        '<Element index="%d" value="@%s_%s@" />' % (i, tag, a) for i, a in enumerate('XYZ')), text)
    assert n == 1, prop
text, n = re.subn(r'(<Property name="CameraParallelScale" id="%s\.CameraParallelScale" '
                  r'number_of_elements="1">\s*)<Element index="0" value="[^"]*" />' % view_id,
                  lambda m: m.group(1) + '<Element index="0" value="@SCALE@" />', text)
assert n == 1
with open(out, 'w') as f:
    f.write('<!-- Made by tools/paraview/make_state_template.py; @NAMES@ are filled in by '
            'post/paraview_state.cpp -->\n' + text + '\n')
print('wrote', out, len(text), 'bytes')
