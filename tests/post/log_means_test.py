"""tools/logs/log_means.py on a hand-made log: the means of the rows in the window, the
columns chosen by name and pattern, and a clear exit for an empty window or no column.

Usage: python3 log_means_test.py SOURCE_DIR WORK_DIR
"""
import os
import subprocess
import sys

source, work = sys.argv[1:3]
os.makedirs(work, exist_ok=True)
log = os.path.join(work, 'log.csv')
with open(log, 'w') as f:
    f.write('t,crank_1.torque,crank_2.torque,hitch.draft\n')
    for k in range(11):  # t = 0 .. 1 s; torques k and 2k, draft 100
        f.write(f'{k / 10},{k},{2 * k},100\n')
script = os.path.join(source, 'tools', 'logs', 'log_means.py')


def run(*args):
    return subprocess.run([sys.executable, script, log, *args], capture_output=True, text=True)


failed = []


def check(ok, what):
    print(('ok   ' if ok else 'FAIL ') + what)
    if not ok:
        failed.append(what)


# From 0.5 s: rows k = 5 .. 10, mean k = 7.5.
r = run('0.5', 'crank*.torque')
lines = {l.split()[0]: float(l.split()[1]) for l in r.stdout.splitlines()[1:]}
check(r.returncode == 0 and lines == {'crank_1.torque': 7.5, 'crank_2.torque': 15.0},
      f'window from 0.5 s, two torques by pattern: {r.stdout!r}')
check('6 rows, t = 0.5 .. 1.0 s' in r.stdout, 'the window is named')
r = run('0.2', '--to', '0.4', 'hitch.draft')
check(r.returncode == 0 and r.stdout.splitlines()[1].split() == ['hitch.draft', '100'],
      f'a closed window, one column: {r.stdout!r}')
r = run('2.0')
check(r.returncode != 0 and 'no rows between 2.0' in r.stderr, f'empty window: {r.stderr!r}')
r = run('0', 'roller.*')
check(r.returncode != 0 and 'no column matches roller.*' in r.stderr, f'no column: {r.stderr!r}')
sys.exit(1 if failed else 0)
