"""rebdyn.run and rebdyn.read_run: a dynamic run's summary and time series as NumPy arrays."""
import math
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import rebdyn
from conftest import ENGINE_CASE, cli

OUTPUT_INTERVAL = 2e-5  # [s]
REVS = 0.2  # 0.6 ms at 20 000 rpm


@pytest.fixture(scope="module")
def engine_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("engine_dae")
    return rebdyn.run(rebdyn.Case.from_file(ENGINE_CASE), formulation="dae", revs=REVS,
                      out=out, output_interval=OUTPUT_INTERVAL)


def test_summary_and_shapes(engine_run):
    s = engine_run.summary
    assert s["exit_status"] == "ok"
    assert s["formulation"] == "dae" and s["integrator"] == "ida"
    assert s["shaft_revolutions"] == pytest.approx(REVS, rel=1e-12)
    t_end = REVS * 60 / 20000
    assert s["simulated_time_s"] == pytest.approx(t_end, rel=1e-12)
    rows = round(t_end / OUTPUT_INTERVAL) + 1  # 31, t = 0 included
    assert engine_run.rows == rows
    np.testing.assert_allclose(engine_run.time, np.arange(rows) * OUTPUT_INTERVAL, rtol=0,
                               atol=1e-15)
    assert engine_run.series["ball/inner_load"].shape == (rows, 18)
    assert engine_run.columns["ball/inner_load"] == [str(i) for i in range(1, 19)]
    assert engine_run.units["ball/inner_load"] == "N"
    assert engine_run.series["cage/position_y"].shape == (rows,)
    assert engine_run.columns["cage/position_y"] == []
    assert engine_run.series["cage_land/normal_force"].shape == (rows, 2)
    assert engine_run.series["bearing/inner_ring_force"].shape == (rows, 3)
    for name, values in engine_run.series.items():
        assert values.shape[0] == rows, name
        assert np.all(np.isfinite(values)), name


def test_values_agree_with_the_summary(engine_run):
    s = engine_run.summary
    pocket = engine_run.series["ball_cage/normal_force"]
    assert np.max(pocket) == s["max_ball_cage_force_N"]
    assert np.max(engine_run.series["cage_land/normal_force"]) == s["max_cage_land_force_N"]
    cage_rpm = engine_run.series["cage/angular_velocity_x"] * 60 / (2 * math.pi)
    # Stored with 14 significand bits (output_digits 4): relative error <= 2^-15 + 2^-24.
    assert cage_rpm[0] == pytest.approx(s["details"]["quasistatic_cage_speed_rpm"],
                                        rel=2**-15 + 2**-24)
    assert np.mean(cage_rpm) == pytest.approx(s["mean_cage_speed_rpm"], rel=1e-3)
    # The run starts from the quasi-static solution: the thrust the balls carry at the inner
    # race (Σ Q sin α) is the quasi-static one at t = 0 and stays within 1 % of it.
    q = engine_run.series["ball/inner_load"]
    alpha = np.radians(engine_run.series["ball/inner_contact_angle"])
    thrust = np.sum(q * np.sin(alpha), axis=1)
    qs = rebdyn.quasistatic(ENGINE_CASE)["balls"]["inner"]
    qs_thrust = np.sum(qs["load_N"] * np.sin(np.radians(qs["contact_angle_deg"])))
    assert thrust[0] == pytest.approx(qs_thrust, rel=1e-4)
    np.testing.assert_allclose(thrust, qs_thrust, rtol=1e-2)


def test_read_run_is_the_same_folder(engine_run):
    again = rebdyn.read_run(engine_run.folder)
    assert again.summary == engine_run.summary
    np.testing.assert_array_equal(again.time, engine_run.time)
    assert again.series.keys() == engine_run.series.keys()
    for name in engine_run.series:
        np.testing.assert_array_equal(again.series[name], engine_run.series[name])
    assert again.attributes == engine_run.attributes
    with pytest.raises(FileNotFoundError, match="not a run folder"):
        rebdyn.read_run(os.path.dirname(engine_run.folder))


def test_the_cli_gives_the_same_run(engine_run, tmp_path):
    out = tmp_path / "cli_run"
    cli("run", ENGINE_CASE, "--formulation", "dae", "--revs", REVS, "--output-interval",
        OUTPUT_INTERVAL, "--out", out)
    ref = rebdyn.read_run(out)
    for key in ("steps", "rhs_evaluations", "mean_cage_speed_rpm", "max_ball_cage_force_N",
                "simulated_time_s"):
        assert ref.summary[key] == engine_run.summary[key], key
    for name in ref.series:
        np.testing.assert_array_equal(ref.series[name], engine_run.series[name], err_msg=name)


def test_edited_case_and_temporary_folder():
    case = rebdyn.Case.from_file(ENGINE_CASE)
    case["operating.inner_speed_rpm"] = 10000
    r = rebdyn.run(case, formulation="dae", revs=0.05)
    assert os.path.isdir(r.folder) and os.path.basename(r.folder).startswith("rebdyn-run-")
    assert r.summary["simulated_time_s"] == pytest.approx(0.05 * 60 / 10000, rel=1e-12)
    # It started from the edited case's quasi-static solution, and its cage keeps that speed.
    qs_rpm = rebdyn.quasistatic(case)["cage_speed_rpm"]
    assert r.summary["details"]["quasistatic_cage_speed_rpm"] == qs_rpm
    assert r.summary["mean_cage_speed_rpm"] == pytest.approx(qs_rpm, rel=1e-3)
    assert 0.45 * 8985 < qs_rpm < 0.5 * 8985  # about half the cage speed at 20 000 rpm
    shutil.rmtree(r.folder)


def test_bad_options_and_folders(tmp_path, engine_run):
    with pytest.raises(rebdyn.InputError, match="formulation"):
        rebdyn.run(ENGINE_CASE, formulation="sideways", revs=0.01, out=tmp_path / "x")
    # Without overwrite a folder holding a run is refused, as by the CLI.
    with pytest.raises(rebdyn.InputError):
        rebdyn.run(ENGINE_CASE, revs=0.01, out=engine_run.folder, overwrite=False)


def test_a_solver_failure_is_solver_error():
    # A minimum step of 5 T* at rtol 1e-10: IDA's error test fails at t = 0.
    case = rebdyn.Case.from_file(ENGINE_CASE)
    case["solver.min_step"] = 5.0
    case["solver.rtol"] = 1e-10
    with pytest.raises(rebdyn.SolverError, match="IDA_ERR_FAIL") as e:
        rebdyn.run(case, formulation="dae", revs=0.1)
    assert isinstance(e.value, RuntimeError)
    folder = str(e.value).rsplit("outputs so far in ", 1)[1]
    failed = rebdyn.read_run(folder)
    assert failed.summary["exit_status"] == "solver_failure"
    assert failed.summary["exit_code"] == 2
    shutil.rmtree(folder)


CHILD = """
import sys, rebdyn
try:
    rebdyn.run(sys.argv[1], formulation="dae", revs=30, out=sys.argv[2])
    print("finished")
except KeyboardInterrupt as e:
    print("KeyboardInterrupt:", e)
"""


def test_ctrl_c_interrupts_with_a_checkpoint_and_resume_continues(tmp_path):
    # A 30-revolution run in a child Python gets SIGINT once it writes its time series: the run
    # stops after the current row with a checkpoint and run() raises KeyboardInterrupt.
    out = tmp_path / "interrupted"
    child = subprocess.Popen([sys.executable, "-c", CHILD, ENGINE_CASE, str(out)],
                             stdout=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while not (out / "timeseries.h5").exists() and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(0.3)
    child.send_signal(signal.SIGINT)
    stdout, _ = child.communicate(timeout=60)
    assert "KeyboardInterrupt: run interrupted; the checkpoint is in " + str(out) in stdout
    assert rebdyn.read_run(out).summary["exit_status"] == "interrupted"
    assert (out / "checkpoint.json").exists()
    # resume=True continues it (to a shorter end here) bit-identically to an uninterrupted run.
    resumed = rebdyn.run(ENGINE_CASE, formulation="dae", revs=0.5, out=out, resume=True)
    fresh = rebdyn.run(ENGINE_CASE, formulation="dae", revs=0.5, out=tmp_path / "fresh")
    assert resumed.summary["exit_status"] == "ok"
    assert resumed.rows == fresh.rows
    for name in fresh.series:
        np.testing.assert_array_equal(resumed.series[name], fresh.series[name], err_msg=name)
