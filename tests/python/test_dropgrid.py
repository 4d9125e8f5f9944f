"""The Python module against the program and itself (issue 17). Reference values: the command-line
run of the same model (the same library, so equal to the last digit), the model file itself, and
serial runs for the thread pool. Run by ctest (tests/python/CMakeLists.txt) with PYTHONPATH at the
build tree's module and DROPGRID_BINARY, DROPGRID_SOURCE_DIR set."""

import _thread
import concurrent.futures
import csv
import json
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import dropgrid

SOURCE = os.environ["DROPGRID_SOURCE_DIR"]
BINARY = os.environ["DROPGRID_BINARY"]
M37 = os.path.join(SOURCE, "examples", "m37", "m37.yaml")


def cli_run(model_path, out):
    subprocess.run([BINARY, "run", model_path, "--out", str(out), "-q"], check=True)


def without_times(s):
    """The summary less what the clock gives: the run's wall time, its start and (the command
    line's) phase times."""
    del s["stats"]["wall_time_s"]
    del s["dropgrid"]["started"]
    s["dropgrid"].pop("seconds", None)
    return s


def without_wall_time(summary_text):
    return without_times(json.loads(summary_text))


def test_m37_through_python_equals_the_command_line_to_the_last_digit(tmp_path):
    cli_run(M37, tmp_path / "cli")
    result = dropgrid.run(dropgrid.read_model(M37), out=str(tmp_path / "py"))
    for name in ("history.csv", "energy.csv", "events.csv"):
        assert (tmp_path / "py" / name).read_text() == (tmp_path / "cli" / name).read_text(), name
    cli_summary = without_wall_time((tmp_path / "cli" / "summary.json").read_text())
    assert without_wall_time((tmp_path / "py" / "summary.json").read_text()) == cli_summary
    assert without_times(result.summary) == cli_summary
    # The arrays are the history's numbers: history.csv has 10 significant digits.
    cli = np.genfromtxt(tmp_path / "cli" / "history.csv", delimiter=",", names=True)
    for column in ("t", "w_1", "a_2", "cushion_force_1"):
        np.testing.assert_allclose(result.history[column], cli[column], rtol=1e-9, atol=1e-300)


def test_arrays_have_the_rows_columns_and_units_of_the_history():
    model = dropgrid.read_model(M37)
    analysis = model.get("analysis")
    result = dropgrid.run(model)
    rows = int(np.floor(analysis["t_end"] / analysis["output_interval"] + 1e-9)) + 1
    assert result.table.shape == (rows, len(result.columns) + 1)
    assert all(result.history[c].shape == (rows,) for c in ["t"] + result.columns)
    np.testing.assert_allclose(np.diff(result.t), analysis["output_interval"], rtol=1e-9)
    assert result.history["w_1"].base is not None  # a view of the table, not a copy
    assert result.units["t"] == "s" and result.units["w_1"] == "in" and result.units["a_1"] == "in/s^2"
    assert result.units["cushion_force_1"] == "lbf"
    # peak g in summary.json is the largest deceleration in g of the continuous solution; the
    # rows sample it, so they reach it to within their sampling (0.1 ms rows on 15 ms pulses).
    peak_rows = np.max(result.history["a_2"]) / model.gravity
    assert peak_rows == pytest.approx(result.peak_g(2), rel=0.05)


def test_a_model_built_from_a_dict_equals_the_file():
    from_file = dropgrid.read_model(M37)
    from_dict = dropgrid.Model.from_dict(from_file.to_dict())
    assert from_dict.yaml() == from_file.yaml()
    a, b = dropgrid.run(from_file), dropgrid.run(from_dict)
    np.testing.assert_array_equal(a.table, b.table)


def test_a_model_built_piece_by_piece_runs_as_the_same_model_from_a_dict():
    m = dropgrid.Model.from_dict({"units": "ips", "nodes": {1: [0, 0]}, "masses": [{"node": 1, "weight": 20}],
                                  "drop": {"height": 18}, "analysis": {"t_end": 0.05, "output_interval": 1e-3}})
    m.add_node(2, 12, 0)
    m.set("sections", {"bar": {"EI": 1e6}})
    m.add_member(1, 2, "bar")
    m.add_mass(2, weight=30)
    m.add_pad(1, force=250)
    m.add_pad(2, force=370)
    whole = dropgrid.Model.from_dict({
        "units": "ips", "nodes": {1: [0, 0], 2: [12, 0]}, "sections": {"bar": {"EI": 1e6}},
        "members": [{"nodes": [1, 2], "section": "bar"}],
        "masses": [{"node": 1, "weight": 20}, {"node": 2, "weight": 30}],
        "cushions": [{"node": 1, "force": 250}, {"node": 2, "force": 370}],
        "drop": {"height": 18}, "analysis": {"t_end": 0.05, "output_interval": 1e-3}})
    np.testing.assert_array_equal(dropgrid.run(m).table, dropgrid.run(whole).table)


@pytest.mark.parametrize("path, value, key, problem", [
    ("materials.steel.E", -1.0, "materials.steel.E", "must be positive"),
    ("members[0].nodes", [1, 99], "members[0].nodes[1]", "node 99 does not exist"),
    ("analysis.integrator", "euler", "analysis.integrator", "not one of"),
    ("colour", "red", "colour", "unknown key 'colour'"),
    ("analysis.rtol", 0.5, "analysis.rtol", "cannot give a solution"),
])
def test_bad_data_raises_model_error_naming_the_key(path, value, key, problem):
    model = dropgrid.read_model(M37)
    before = model.yaml()
    with pytest.raises(dropgrid.ModelError) as info:
        model.set(path, value)
    assert info.value.key == key
    assert problem in info.value.problem
    assert info.value.line is None and info.value.file == M37
    assert "\n" not in str(info.value)
    assert model.yaml() == before  # a refused change leaves the model as it was


def test_a_bad_file_raises_model_error_with_file_line_and_key():
    with pytest.raises(dropgrid.ModelError) as info:
        dropgrid.read_model(os.path.join(SOURCE, "tests", "cli", "bad_unknown_key.yaml"))
    e = info.value
    assert (e.line, e.column, e.key) == (3, 1, "colour")
    assert e.file.endswith("bad_unknown_key.yaml")
    assert str(e).startswith(e.file + ":3:1: colour: unknown key 'colour'")


def drop_at(height):
    m = dropgrid.read_model(M37)
    m.set("drop.height", height)
    return dropgrid.run(m).table


def test_a_parameter_study_in_a_thread_pool_gives_the_serial_results():
    heights = [6.0, 12.0, 18.0, 24.0, 30.0, 9.0]
    serial = [drop_at(h) for h in heights]
    with concurrent.futures.ThreadPoolExecutor(max_workers=3) as pool:
        parallel = list(pool.map(drop_at, heights))
    for a, b in zip(serial, parallel):
        np.testing.assert_array_equal(a, b)
    assert not np.array_equal(serial[0], serial[1])  # the heights do change the drop


def test_the_gil_is_released_while_a_drop_runs():
    model = dropgrid.read_model(os.path.join(SOURCE, "tests", "cli", "stiff_m37.yaml"))
    model.set("analysis.max_steps", 300000)  # about 2 s
    ticks = []
    running = threading.Event()

    def count():
        while not running.is_set():
            time.sleep(0.001)
        while running.is_set():
            ticks.append(1)
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    running.set()
    start = time.perf_counter()
    result = dropgrid.run(model)
    seconds = time.perf_counter() - start
    running.clear()
    counter.join()
    assert not result.complete  # stopped by max_steps
    assert seconds > 0.2
    assert len(ticks) > 0.2 * seconds / 0.001 * 0.5  # the other thread ran (at least half its ticks of 1 ms)


def test_ctrl_c_stops_a_long_run_with_keyboard_interrupt():
    model = dropgrid.read_model(os.path.join(SOURCE, "tests", "cli", "stiff_m37.yaml"))  # 1e6 steps, seconds
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        dropgrid.run(model)
    assert time.perf_counter() - start < 2.0
    timer.join()


def test_modes_equal_the_command_line(tmp_path):
    subprocess.run([BINARY, "modes", M37, "-n", "6", "--out", str(tmp_path)], check=True, capture_output=True)
    cli = json.loads((tmp_path / "modes.json").read_text())
    modes = dropgrid.modes(dropgrid.read_model(M37), 6)
    cli_hz = cli["frequencies_hz"]
    np.testing.assert_allclose(modes.frequencies_hz, cli_hz, rtol=1e-12, atol=1e-12)
    assert modes.shapes.shape == (len(modes.dofs), 6)
    assert modes.rigid_modes == 2  # M37 is free: it rises and pitches as a rigid body


HONEYCOMB = {"paper": {"stress": 27.7778, "densification_strain": 0.7, "layer": 0.5}}


def test_design_equals_the_command_line(tmp_path):
    # The same library behind both: the stacks and the designed model equal to the last digit.
    subprocess.run([BINARY, "design", M37, "--g", "11", "--out", str(tmp_path), "-q", "--set",
                    "cushion_materials=" + json.dumps(HONEYCOMB)], check=True)
    model = dropgrid.read_model(M37)
    model.set("cushion_materials", HONEYCOMB)
    d = dropgrid.design(model, 11)
    assert d.met and not d.unmet and d.rule == "tributary"
    with open(tmp_path / "design.csv") as f:
        rows = list(csv.DictReader(f))
    assert [int(r["node"]) for r in rows] == [p["node"] for p in d.pads]
    for r, p in zip(rows, d.pads):
        assert float(r["area"]) == p["area"] and float(r["thickness"]) == p["thickness"]
    # The designed model runs, its stacks where the design put them, and peaks at most G.
    assert [c["node"] for c in d.model.get("cushions")] == [p["node"] for p in d.pads]
    result = dropgrid.run(d.model)
    assert max(result.peak_g(n) for n in (1, 2)) <= 11 * (1 + 1e-9)


def test_design_errors_are_model_errors():
    model = dropgrid.read_model(M37)
    model.set("cushion_materials", HONEYCOMB)
    with pytest.raises(dropgrid.ModelError, match="at least 9.53 g"):
        dropgrid.design(model, 5, max_thickness=3)
    with pytest.raises(ValueError, match="not in the model"):
        dropgrid.design(model, 11, stacks=[1, 999])
