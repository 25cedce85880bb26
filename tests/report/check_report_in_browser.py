"""report.html in a real browser: headless Chromium opens the page from the file system,
the page's script reports no error, every chart is drawn and every image loaded, and each
drawn region of a screenshot is not blank. For a 20 s run of scenes/m1_fourbar.yaml (with
the crank-angle plots and frames) and for a two-run study of it.

Usage: python3 check_report_in_browser.py TILTH SOURCE_DIR WORK_DIR CHROMIUM
"""
import json
import os
import re
import shutil
import subprocess
import sys

from PIL import Image

tilth, source, work, chromium = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def check(ok, what):
    print(('ok   ' if ok else 'FAIL ') + what)
    if not ok:
        failures.append(what)


def browser(args, page):
    cmd = [chromium, '--headless=new', '--no-sandbox', '--disable-gpu', '--hide-scrollbars',
           '--enable-logging=stderr', '--v=0', '--virtual-time-budget=15000',
           '--user-data-dir=' + os.path.join(work, 'profile')] + args + ['file://' + page]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120)


def look_at(page, expected_charts, label):
    dom = browser(['--dump-dom', '--window-size=1200,900'], page)
    check(dom.returncode == 0, f'{label}: chromium opened the page (exit {dom.returncode})')
    console = [l for l in dom.stderr.splitlines() if 'CONSOLE' in l or 'Uncaught' in l]
    check(not console, f'{label}: no console messages {console[:3]}')
    errors = re.search(r'<pre id="tilth-errors" class="errors">(.*?)</pre>', dom.stdout, re.S)
    check(errors is not None and errors.group(1).strip() == '',
          f'{label}: the page script reported no error ({errors.group(1)[:200] if errors else "no element"})')
    charts = re.search(r'<body[^>]*data-charts="(\d+)"', dom.stdout)
    check(charts is not None and int(charts.group(1)) == expected_charts,
          f'{label}: {charts.group(1) if charts else "no"} charts drawn, {expected_charts} expected')
    layout_text = re.search(r'<pre id="tilth-layout" hidden="">(.*?)</pre>', dom.stdout, re.S)
    layout = json.loads(layout_text.group(1).replace('&quot;', '"')) if layout_text else []
    canvases = [r for r in layout if r['kind'] == 'canvas']
    images = [r for r in layout if r['kind'] == 'img']
    check(len(canvases) >= expected_charts, f'{label}: {len(canvases)} chart canvases on the page')
    check(all(r['loaded'] for r in images), f'{label}: all {len(images)} images loaded')
    # The screenshot, as tall as the page, and each drawn region in it.
    height = int(max([r['y'] + r['h'] for r in layout] + [900])) + 50
    shot = os.path.join(work, label + '.png')
    browser([f'--screenshot={shot}', f'--window-size=1200,{height}'], page)
    img = Image.open(shot).convert('L')
    blank = []
    for r in layout:
        if r['w'] < 10 or r['h'] < 10:
            continue
        box = (int(r['x']), int(r['y']), int(r['x'] + r['w']), int(r['y'] + r['h']))
        px = list(img.crop(box).getdata())
        # Drawn: at least 0.3 % of the region's pixels differ from its most common shade
        # (a chart of two points with its axes inks about 1 %; an undrawn canvas none).
        common = max(set(px), key=px.count)
        ink = sum(1 for p in px if abs(p - common) > 40) / len(px)
        if ink < 0.003:
            blank.append(dict(r, ink=ink))
    check(not blank, f'{label}: no blank chart or image region in the screenshot ({len(blank)} blank: {blank[:2]}, image {img.size})')


# A 20 s run: every signal, the crank-angle plots, 41 frames.
run = os.path.join(work, 'run')
subprocess.run([tilth, 'run', os.path.join(source, 'scenes/m1_fourbar.yaml'), '--end', '20',
                '--set', 'output.report=true', '--out', run], check=True, capture_output=True)
page = os.path.join(run, 'report.html')
size = os.path.getsize(page)
check(size < 3e6, f'run: report.html is {size / 1e6:.2f} MB (under 3 MB for a 20 s run)')
columns = open(os.path.join(run, 'log.csv')).readline().strip().split(',')
# One chart per signal; crank.torque, hitch.draft and hitch.vertical against the crank angle.
look_at(page, len(columns) - 1 + 3, 'run')

# A bed prepared in the run: its settling curve (log scale) and the density of each cube.
bed_scene = os.path.join(work, 'bed.yaml')
with open(bed_scene, 'w') as f:
    f.write("""tilth: 1
time: {end: 0.02 s}
bed:
  dt: 1.25e-4 s
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
  bin: {size: [0.16 m, 0.12 m, 0.2 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.08 m, cube: 40 mm, bulk_density: 1353 kg/m^3,
         settle: {max_time: 0.05 s}}
  file: bed.tbed
output: {log_every: 1 ms}
""")
bed_run = os.path.join(work, 'bed_run')
subprocess.run([tilth, 'run', bed_scene, '--set', 'output.report=true', '--out', bed_run],
               check=True, capture_output=True)
bed_columns = open(os.path.join(bed_run, 'log.csv')).readline().strip().split(',')
# One chart per signal, the settling curve, the cubes' densities.
look_at(os.path.join(bed_run, 'report.html'), len(bed_columns) - 1 + 2, 'bed')

# A study of two runs: its table, error-against-cost and response plots.
study = os.path.join(work, 'study.yaml')
with open(study, 'w') as f:
    f.write(f"""tilth_study: 1
name: fourbar_step
scene: {os.path.join(source, 'scenes/m1_fourbar.yaml')}
vary:
  time.mbd_dt: [1 ms, 2.5 ms]
reference: {{time.mbd_dt: 1 ms}}
responses:
  torque: signals.crank.torque.rms
  draft: signals.hitch.draft.rms
set: {{time.end: 1 s, output.frames.every: 1 s}}
""")
subprocess.run([tilth, 'study', study, '--out', os.path.join(work, 'study')], check=True,
               capture_output=True)
# Two responses: error against cost, and the response against time.mbd_dt.
look_at(os.path.join(work, 'study', 'report.html'), 4, 'study')

print(f'{len(failures)} failed' if failures else 'the reports load and show everything')
sys.exit(1 if failures else 0)
