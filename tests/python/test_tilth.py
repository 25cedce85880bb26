"""`import tilth` (src/python): the module against the tilth program, drives changed from
Python, NumPy views of the engine's memory, and errors with their locations."""
import gc
import json
import math
import os
import subprocess

import numpy as np
import pytest

import tilth

SOURCE = os.environ["TILTH_SOURCE_DIR"]
TILTH = os.environ["TILTH_BIN"]
TINE = os.path.join(SOURCE, "tests/python/tine_small.yaml")
FOURBAR = os.path.join(SOURCE, "scenes/m1_fourbar.yaml")


@pytest.fixture(scope="module")
def bed_file(tmp_path_factory):
    """One settled bed for every tine run (the depth moves the tine, not the bed)."""
    path = str(tmp_path_factory.mktemp("beds") / "tine.tbed")
    info = tilth.Scene(TINE, set={"bed.file": path}).prepare_bed()
    assert info["particles"] > 1000 and not info["reused"]
    return path


def test_depth_sweep_gives_the_drafts_of_tilth_run(bed_file, tmp_path):
    """A scripted sweep: the same mean drafts as `tilth run --set depth=...`, to the bit."""
    drafts = {}
    for depth in ("30 mm", "60 mm"):
        settings = {"depth": depth, "bed.file": bed_file}
        sim = tilth.Scene(TINE, set=settings).simulation()
        sim.advance(sim.end_time)
        sim.finish()
        from_python = sim.summary()["signals"]["hitch.draft"]["mean"]
        out = tmp_path / depth.replace(" ", "")
        args = [TILTH, "run", TINE, "--out", str(out)]
        for k, v in settings.items():
            args += ["--set", f"{k}={v}"]
        subprocess.run(args, check=True, capture_output=True)
        with open(out / "summary.json") as f:
            from_program = json.load(f)["signals"]["hitch.draft"]["mean"]
        assert from_python == from_program
        drafts[depth] = from_python
    # Deeper is harder pulling (the draft is negative along travel or positive: its size).
    assert abs(drafts["60 mm"]) > abs(drafts["30 mm"]) > 0.0


def test_drive_speed_changed_from_python_is_obeyed():
    sim = tilth.Scene(FOURBAR, set={"time.end": "0.4 s"}).simulation()
    sim.advance(0.1)
    assert sim.machine.joint("crank").velocity == pytest.approx(180 * math.pi / 30, rel=1e-3)
    slower = 100 * math.pi / 30
    sim.set_drive_speed("crank", slower)
    sim.advance(0.3)
    crank = sim.machine.joint("crank")
    assert crank.velocity == pytest.approx(slower, rel=1e-3)
    assert crank.driven and crank.torque != 0.0
    assert any("set to" in w for w in sim.summary()["warnings"])


def test_numpy_views_see_the_particles_move_without_a_copy(bed_file):
    sim = tilth.Scene(TINE, set={"bed.file": bed_file}).simulation()
    x, y, z = sim.bed.positions
    assert len(x) == len(sim.bed) > 1000
    assert not z.flags.writeable and not z.flags.owndata
    ids = sim.bed.id.copy()
    before = x.copy()
    sim.advance(0.3)  # the tine is in the bed: soil ahead of it is pushed
    assert np.shares_memory(x, sim.bed.x)
    moved = np.abs(x - before) > 1e-4
    # Either the pushed particles moved, or the engine re-sorted them (ids changed place):
    # the view shows the engine's array as it is now, either way not the copy.
    assert moved.any()
    assert not np.array_equal(x, before) or not np.array_equal(ids, sim.bed.id)
    assert sim.bed.radius.min() == pytest.approx(0.01)
    assert sim.bed.material.dtype == np.uint16


def test_views_keep_their_simulation_alive(bed_file):
    sim = tilth.Scene(TINE, set={"bed.file": bed_file}).simulation()
    z = sim.bed.z
    expected = z.copy()
    del sim
    gc.collect()
    assert isinstance(z.base, tilth.Simulation)  # the view holds the engine's memory alive
    assert np.array_equal(z, expected)


def test_errors_carry_the_programs_messages_and_locations(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("tilth: 1\nname: bad\ntime: {end: -1 s}\n")
    with pytest.raises(tilth.InputError) as e:
        tilth.Scene(str(bad))
    assert e.value.file == str(bad) and e.value.line == 3 and e.value.column > 0
    assert str(e.value).startswith(f"{bad}:3:")
    assert isinstance(e.value, ValueError) and isinstance(e.value, tilth.Error)
    program = subprocess.run([TILTH, "check", str(bad)], capture_output=True, text=True)
    assert program.returncode == 2
    assert str(e.value) in program.stderr
    with pytest.raises(tilth.InputError):
        tilth.Scene(FOURBAR).simulation().machine.joint("no_such_joint")
    with pytest.raises(tilth.InputError):
        tilth.Scene(FOURBAR).simulation().bed
