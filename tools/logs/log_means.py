#!/usr/bin/env python3
"""Means of a run's logged signals over a window, from its log.csv: what summary.json's
statistics would have been with another output.stats_from (or --to), without a rerun.

Usage: tools/logs/log_means.py LOG.csv FROM_S [--to TO_S] [COLUMN ...]
Columns default to every column but t; a column name may end in '*' to take all that start so.
"""
import argparse
import csv
import fnmatch
import statistics
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('log')
    ap.add_argument('start', type=float, help='s, first logged row counted')
    ap.add_argument('--to', type=float, default=float('inf'), help='s, last row counted')
    ap.add_argument('columns', nargs='*')
    a = ap.parse_intermixed_args()
    with open(a.log, newline='') as f:
        rows = csv.reader(f)
        head = next(rows)
        kept = [r for r in rows if r and a.start <= float(r[0]) <= a.to]
    if not kept:
        sys.exit(f'{a.log}: no rows between {a.start} and {a.to} s')
    wanted = [c for c in head[1:] if not a.columns or any(fnmatch.fnmatch(c, p) for p in a.columns)]
    if not wanted:
        sys.exit(f'{a.log}: no column matches {" ".join(a.columns)}')
    print(f'{a.log}: {len(kept)} rows, t = {kept[0][0]} .. {kept[-1][0]} s')
    for c in wanted:
        i = head.index(c)
        print(f'  {c:28s} {statistics.fmean(float(r[i]) for r in kept):.6g}')


if __name__ == '__main__':
    main()
