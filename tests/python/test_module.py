"""The Python module against the program (docs/python.md): polycrack.run writes the same series.csv,
breaks.csv and summary.json as `polycrack run` of the same config; a stepped Test gives the same
series; the numpy views alias the state; bad input raises ConfigError with the program's message;
Ctrl-C (SIGINT) leaves a usable test. Run by ctest (tests/CMakeLists.txt) with PYTHONPATH on the
build tree's module and POLYCRACK_BIN on the program."""
import csv
import json
import os
import signal
import subprocess
import threading

import numpy as np
import pytest

import polycrack

SOURCE = os.environ.get("POLYCRACK_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ["POLYCRACK_BIN"]
QUICK = os.path.join(SOURCE, "examples", "quick.toml")
# A 4 cm square of the quick example, loaded fast to a small displacement: about a second.
SMALL = ["specimen.width=0.04", "specimen.height=0.04", "loading.velocity=1.0", "run.max_displacement=0.0002",
         "output.vtk_every=0"]
# Figures of the run's own wall clock and memory, which differ between any two runs.
TIMING_KEYS = {"wall_s", "particle_steps_per_s", "peak_memory_mib"}


def program_run(out, sets):
    argv = [BINARY, "run", QUICK, "--out", str(out), "--threads", "1", "--quiet", "--no-plots"]
    for s in sets:
        argv += ["--set", s]
    return subprocess.run(argv, capture_output=True, text=True)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def without_timing(summary):
    return {k: v for k, v in summary.items() if k not in TIMING_KEYS}


def test_run_writes_what_the_program_writes(tmp_path):
    cli = program_run(tmp_path / "cli", SMALL)
    assert cli.returncode == 0, cli.stderr
    summary = polycrack.run(QUICK, out=str(tmp_path / "py"), set=SMALL, threads=1)
    # The plots too: the module finds the plotting scripts from its own place.
    assert (tmp_path / "py" / "pictures" / "stress_strain.png").is_file()
    assert (tmp_path / "py" / "pictures" / "crack_peak.png").is_file()
    for name in ("series.csv", "breaks.csv", "config.toml"):
        assert read(tmp_path / "py" / name) == read(tmp_path / "cli" / name), name
    with open(tmp_path / "py" / "summary.json") as f:
        written = json.load(f)
    with open(tmp_path / "cli" / "summary.json") as f:
        program = json.load(f)
    assert summary == written
    assert without_timing(written) == without_timing(program)
    assert summary["end_reason"] == "max_displacement"


def test_bad_input_raises_the_programs_message(tmp_path):
    cli = program_run(tmp_path / "cli", SMALL + ["specimen.width=-1"])
    assert cli.returncode == 2
    message = cli.stderr.splitlines()[0].removeprefix("polycrack: ")
    with pytest.raises(polycrack.ConfigError) as error:
        polycrack.run(QUICK, out=str(tmp_path / "py"), set=SMALL + ["specimen.width=-1"])
    assert str(error.value) == message
    assert isinstance(error.value, ValueError)
    assert not (tmp_path / "py" / "summary.json").exists()
    with pytest.raises(ValueError, match="specimen.width"):
        polycrack.Test.from_toml("[specimen]\nwidth = -1\n")
    with pytest.raises(polycrack.ConfigError, match="material.densty"):
        polycrack.Test.from_toml("[material]\ndensty = 2400\n")


def test_stepped_test_gives_the_series_of_the_run(tmp_path):
    polycrack.run(QUICK, out=str(tmp_path / "py"), set=SMALL, threads=1, plots=False)
    with open(tmp_path / "py" / "series.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    test = polycrack.Test.from_file(QUICK, set=SMALL, threads=1)
    rows_seen = []
    assert test.run_to_end(on_row=lambda: rows_seen.append(test.step)) is False
    assert test.end_reason == "max_displacement"
    series = test.series
    assert rows_seen == [int(float(r["step"])) for r in rows]  # on_row after every row
    for name, values in series.items():
        assert np.array_equal(values, np.array([float(r[name]) for r in rows]), equal_nan=True), name
    assert test.summary()["peak_load_N"] == pytest.approx(series["load_N"][test.peak_row], rel=0, abs=0)


def test_views_alias_the_state():
    test = polycrack.Test.from_file(QUICK, set=SMALL, threads=1)
    positions, broken = test.positions, test.broken
    assert positions.shape == (test.particle_count, 2) and broken.shape == (test.bond_count,)
    before = positions.copy()
    assert test.advance(3) is True
    assert not np.array_equal(positions, before), "a step moves the particles the view shows"
    assert np.shares_memory(positions, test.positions), "no copy"
    assert not positions.flags.writeable
    with pytest.raises(ValueError):
        positions[0, 0] = 1.0
    vertices, offsets = test.polygons
    assert offsets[-1] == len(vertices) and len(offsets) == test.particle_count + 1


def test_keyboard_interrupt_leaves_a_usable_test():
    test = polycrack.Test.from_file(QUICK, threads=1)  # the whole quick example: some 20 s to its end
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        test.run_to_end()
    timer.join()
    assert test.end_reason == "running"
    step = test.step
    assert test.advance(1) is True
    assert test.step > step


@pytest.mark.parametrize("script", ["friction_sweep.py", "strain_ratio.py"])
def test_example_scripts_run(tmp_path, script):
    out = str(tmp_path / ("out.png" if script == "strain_ratio.py" else "sweep"))
    done = subprocess.run(["/usr/bin/python3", os.path.join(SOURCE, "examples", "python", script), out, "--quick"],
                          capture_output=True, text=True, env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    assert os.path.isfile(out if script == "strain_ratio.py" else os.path.join(out, "strength_vs_friction.png"))
