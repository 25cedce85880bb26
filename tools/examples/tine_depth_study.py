#!/usr/bin/env python3
"""A small study scripted with `import tilth`: the tine's mean draft at several working
depths, with the draft's time series of each run, plotted with matplotlib.

    PYTHONPATH=build/python python3 tools/examples/tine_depth_study.py \
        [--scene scenes/tine_draft.yaml] [--depths 50,100,150] [--end 1.5] [-o tine_depths.png]

The scene's bed is prepared once (tilth prepare) and shared by every run: the depth moves
the tine, not the bed. The same numbers come from `tilth run SCENE --set depth=...`
(tests/python checks that they are equal to the bit).
"""
import argparse
import csv
import os
import tempfile

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt

import tilth


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default="scenes/tine_draft.yaml")
    ap.add_argument("--depths", default="50,100,150", help="mm, comma separated")
    ap.add_argument("--end", type=float, help="s, simulated time of each run (default: the scene's)")
    ap.add_argument("-o", "--output", default="tine_depths.png")
    args = ap.parse_args()
    depths = [float(d) for d in args.depths.split(",")]

    base = {} if args.end is None else {"time.end": f"{args.end} s"}
    bed = tilth.Scene(args.scene, set=base).prepare_bed()
    print(f"bed: {bed['particles']} particles, {'read from' if bed['reused'] else 'saved to'} "
          f"{bed['file']} ({bed['wall_time']:.1f} s)")

    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for depth in depths:
            scene = tilth.Scene(args.scene, set={**base, "depth": f"{depth} mm"})
            out = os.path.join(tmp, f"depth_{depth:g}")
            sim = scene.simulation(out=out)  # log.csv and summary.json, as tilth run --out
            sim.advance(scene.end_time)
            warnings = sim.finish()
            draft = sim.summary()["signals"]["hitch.draft"]
            with open(os.path.join(out, "log.csv")) as f:
                rows = list(csv.DictReader(f))
            t = [float(r["t"]) for r in rows]
            series = [float(r["hitch.draft"]) for r in rows]
            results.append((depth, draft["mean"], draft["rms"], t, series))
            print(f"depth {depth:g} mm: mean draft {draft['mean']:.1f} N "
                  f"(from {sim.summary()['signals_from_s']:g} s)"
                  + ("".join(f"\n  warning: {w}" for w in warnings)))

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    for depth, _, _, t, series in results:
        left.plot(t, series, label=f"{depth:g} mm")
    left.set_xlabel("t (s)")
    left.set_ylabel("hitch draft (N)")
    left.legend()
    right.plot([r[0] for r in results], [r[1] for r in results], "o-")
    right.set_xlabel("working depth (mm)")
    right.set_ylabel("mean draft (N)")
    fig.suptitle(f"{os.path.basename(args.scene)}: draft against depth (tilth {tilth.__version__})")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"plot: {args.output}")


if __name__ == "__main__":
    main()
