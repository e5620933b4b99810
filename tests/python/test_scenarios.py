"""Scenario files: the built-ins load and round-trip; bad files give a clear error naming the key; the CLI writes
the JSON, CSV and figures for every built-in."""

from __future__ import annotations

import json
import math
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest

import landguide as lg
from landguide import cli, scenarios
from landguide.scenarios import ScenarioError


def test_builtins_are_the_papers_twelve_and_their_landings() -> None:
    names = scenarios.builtin_names()
    assert len(names) == 17
    for kind in ("stationary", "straight", "circle", "sinusoid"):
        for table in ("1phase", "2phase", "sitl"):
            assert f"paper-{table}-{kind}" in names
            assert scenarios.builtin(f"paper-{table}-{kind}").model == "point-mass"  # the paper's figures' model
        # the whole landing in the autopilot model, from the software-in-the-loop start
        landing = scenarios.builtin(f"landing-{kind}")
        assert landing.model == "autopilot"
        assert landing.data["initial"] == scenarios.builtin(f"paper-sitl-{kind}").data["initial"]


def test_paper_numbers_are_read_as_the_paper_writes_them() -> None:
    c = scenarios.builtin("paper-1phase-stationary").config
    assert c.initial.r_z0_m == -100 * math.sqrt(3) and c.initial.psi0_rad == -math.pi / 3
    assert c.guidance.zeta_des == math.pi and c.guidance.gains.k_1 == 0.1395
    sinus = scenarios.builtin("paper-sitl-sinusoid").config
    assert sinus.target.amplitude_rads == math.pi / 6 and sinus.target.omega_rads == math.pi / 4
    assert sinus.guidance.zeta_des == -3 * math.pi / 4 and sinus.guidance.tuning == lg.Tuning.MultiStage


def test_round_trip_through_to_toml(tmp_path: pathlib.Path) -> None:
    base = scenarios.builtin("paper-2phase-circle")
    path = tmp_path / "copy.toml"
    path.write_text(scenarios.to_toml(base.data))
    again = scenarios.load(path)
    assert again.config.guidance.gains_phase2.k_3 == base.config.guidance.gains_phase2.k_3
    assert again.config.target.turn_rate_rads == base.config.target.turn_rate_rads


@pytest.mark.parametrize("text, key", [
    ('[guidance]\ntheta_des_deg = 45', "guidance.theta_des_deg"),                       # wrong unit
    ('[initial]\nr_xy0_ft = 60', "initial.r_xy0_ft"),                                   # wrong unit
    ('[initial]\nr_xy0_m = nan', "initial.r_xy0_m"),                                    # non-finite
    ('[target]\nkind = "straight"\nspeed_mps = inf', "target.speed_mps"),               # non-finite
    ('[guidance]\ntheta_des = "pi/2"', "guidance.theta_des"),                           # impossible
    ('[guidance.limits]\nv_p_dot_max = -1.0', "guidance.limits.v_p_dot_max"),          # impossible limit
    ('[guidance]\nm = 4', "guidance.m"),
    ('[guidance]\nscheme = "three-phase"', "guidance.scheme"),
    ('[guidance]\ntuning = "fixed"', "guidance.gains.k_a"),                            # fixed without gains
    ('[simulation]\ncontrol_period_s = 0', "simulation.control_period_s"),
    ('[simulation]\ncontrol_period_s = 1e-300', "simulation.control_period_s"),       # issue 11, row 7: ran forever
    ('[simulation]\ncontrol_period_s = 1e-4\nt_max_s = 1e5', "simulation.t_max_s"),  # 1e9 control periods
    ('[simulation]\nsubsteps = 2.5', "simulation.substeps"),
    ('[target]\nkind = "schedule"', "target.segments"),
    ('[target]\nkind = "schedule"\nsegments = [{duration_s = -1}]', "target.segments[0].duration_s"),
    ('[target]\nkind = "schedule"\nsegments = [{duration_s = 1}, {duration_s = 2, accel_mps2 = "1e400"}]',
     "target.segments[1].accel_mps2"),
    # Issue 11, row 8: each of these gave a traceback
    ('[target]\nkind = [1]', "target.kind"),
    ('[target]\nkind = {a = 1}', "target.kind"),
    ('[guidance]\nscheme = ["two-phase"]', "guidance.scheme"),
    ('[guidance]\ntheta_des = "(-8)**(1/3)"', "guidance.theta_des"),                    # complex
    ('[guidance]\ntheta_des = ' + "1" * 400, "guidance.theta_des"),                      # 400 digits
    ('[simulation]\nsubsteps = ' + "9" * 30, "simulation.substeps"),                     # past a C++ int
    ('[guidance]\nn = ' + "3" * 25, "guidance.n"),
    ('[guidance]\ntheta_des = "' + "+".join(["1"] * 200000) + '"', "guidance.theta_des"),  # RecursionError
    ('[guidance]\ntheta_des = "' + "-" * 100000 + '1"', "guidance.theta_des"),            # MemoryError
    ('[guidance]\ntheta_des = "' + "(" * 150 + "0.5" + ")" * 150 + '"', "guidance.theta_des"),
    ('[target]\nsegments = [{duration_s = 1, speed = 2}]', "target.segments[0].speed"),
    ('[initial]\npsi0_rad = "import os"', "initial.psi0_rad"),                           # not an expression
    ('[initial]\npsi0_rad = true', "initial.psi0_rad"),
    ('wind_mps = 3', "wind_mps"),
    ('[initial]\ngamma0_rad = 2.0', "initial.gamma0_rad"),
])
def test_bad_scenario_files_name_the_key(tmp_path: pathlib.Path, text: str, key: str) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(text + "\n")
    with pytest.raises(ScenarioError) as info:
        scenarios.load(path)
    assert info.value.field == key
    assert key in str(info.value) and str(path) in str(info.value)


def test_not_toml_at_all(tmp_path: pathlib.Path) -> None:
    path = tmp_path / "bad.toml"
    path.write_text("[initial\n")
    with pytest.raises(ScenarioError, match="not valid TOML"):
        scenarios.load(path)
    path.write_bytes(bytes(range(256)) * 8)  # a binary file (issue 11, row 8)
    with pytest.raises(ScenarioError, match="not a text file") as info:
        scenarios.load(path)
    assert info.value.field == "file"
    path.write_text("a = " + "[" * 100000 + "]" * 100000 + "\n")  # nested past the TOML parser's recursion
    with pytest.raises(ScenarioError, match="not valid TOML"):
        scenarios.load(path)
    with pytest.raises(ScenarioError, match="cannot read it"):
        scenarios.load(tmp_path)  # a directory
    with pytest.raises(ScenarioError, match="cannot read it"):
        scenarios.load(tmp_path / "missing.toml")


def test_cli_lists_and_shows_the_builtins(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["scenarios"]) == 0
    assert "paper-sitl-circle" in capsys.readouterr().out
    assert cli.main(["scenarios", "--show", "paper-sitl-circle"]) == 0
    assert 'turn_rate_rads = "pi/12"' in capsys.readouterr().out


def test_cli_reports_a_bad_file_by_key(tmp_path: pathlib.Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "bad.toml"
    path.write_text("[guidance]\ntheta_des_deg = 45\n")
    assert cli.main(["simulate", "--scenario-file", str(path)]) == 2
    assert "guidance.theta_des_deg" in capsys.readouterr().err


def test_a_record_too_long_to_keep_is_refused_before_the_run(tmp_path: pathlib.Path,
                                                                 capsys: pytest.CaptureFixture[str]) -> None:
    """Issue 11, row 7: --csv on 1e-4 s periods over 1e5 s reserved every sample up front (bad_alloc traceback).
    Unrecorded, 1e7 periods run; recorded, at most 1e6, refused in one line before anything runs or is written."""
    path = tmp_path / "long.toml"
    path.write_text("[simulation]\ncontrol_period_s = 1e-4\nt_max_s = 1e3\n")
    assert scenarios.load(path).config.t_max_s == 1e3
    csv = tmp_path / "out" / "t.csv"
    assert cli.main(["simulate", "--scenario-file", str(path), "--csv", str(csv)]) == 2
    err = capsys.readouterr().err
    assert "simulation.t_max_s" in err and "--csv/--plot" in err and "1e6 control periods" in err, err
    assert not csv.exists()


def _cpu_s(pid: int) -> float:
    """A process's user + system CPU time so far (Linux /proc; 0 when it has gone)."""
    try:
        fields = pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return 0.0
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def test_ctrl_c_stops_a_long_simulation(tmp_path: pathlib.Path) -> None:
    """Issue 11, row 7: the run (in C++, without the GIL) ignored Ctrl-C; it now stops within a chunk of 20,000
    control periods, exit 130 and a one-line message. 1e5 m at 1e-4 s periods: minutes of work."""
    path = tmp_path / "far.toml"
    path.write_text("[initial]\nr_xy0_m = 1e5\nr_z0_m = -1e5\n[simulation]\ncontrol_period_s = 1e-4\n"
                    "t_max_s = 1e4\n")
    # SIGINT's default disposition in the child, whatever the runner's: a job started in the background by a
    # non-interactive shell has it ignored, and Python then installs no KeyboardInterrupt handler.
    proc = subprocess.Popen([sys.executable, "-m", "landguide", "simulate", "--scenario-file", str(path)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    # The run under way: the child has spent 2 s of CPU (its imports take about 0.6 s), however loaded the machine.
    deadline = time.monotonic() + 120.0
    while _cpu_s(proc.pid) < 2.0 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    assert proc.poll() is None, proc.communicate()
    started = time.monotonic()
    proc.send_signal(signal.SIGINT)
    try:
        out, err = proc.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise AssertionError(f"still running 30 s after SIGINT: {proc.communicate()}") from None
    assert proc.returncode == 130, (out, err)
    assert "interrupted (Ctrl-C)" in err and "Traceback" not in err, err
    assert time.monotonic() - started < 10.0


@pytest.mark.full
@pytest.mark.parametrize("name", scenarios.builtin_names())
def test_simulate_writes_json_csv_and_figures_for_every_builtin(tmp_path: pathlib.Path, name: str) -> None:
    code = cli.main(["simulate", "--scenario", name, "--json", str(tmp_path / "s.json"), "--csv",
                     str(tmp_path / "t.csv"), "--plot", str(tmp_path / "fig")])
    summary = json.loads((tmp_path / "s.json").read_text())
    assert code == (0 if summary["landed"] else 1)
    assert (tmp_path / "t.csv").stat().st_size > 1000
    figures = ("landing_path", "landing_states") if summary.get("model") == "autopilot" else \
        ("trajectory", "ranges", "commands", "uav_state", "sliding", "gains")
    for figure in figures:
        assert (tmp_path / "fig" / f"{figure}.png").stat().st_size > 10_000, figure


@pytest.mark.parametrize("argv, text", [
    (["simulate", "--scenario", "paper-sitl-circle", "--json", "/proc/nope/x.json"], "--json /proc/nope/x.json"),
    (["simulate", "--scenario", "paper-sitl-circle", "--csv", "/proc/nope/x.csv"], "--csv /proc/nope/x.csv"),
    (["simulate", "--scenario", "paper-sitl-circle", "--plot", "/proc/nope"], "--plot /proc/nope"),
    (["simulate", "--scenario-file", "/nonexistent/s.toml"], "cannot read it"),
    (["montecarlo", "--scenario", "paper-sitl-circle", "--runs", "2", "--out", "/proc/nope"], "--out /proc/nope"),
    (["montecarlo", "--scenario", "paper-sitl-circle", "--runs", "2", "--envelope", "/nonexistent.toml"],
     "cannot read it"),
    (["fly", "--connect", "tcp:127.0.0.1:1", "--takeoff", "5", "--record", "/proc/nope"], "--record /proc/nope"),
    (["fly", "--connect", "tcp:127.0.0.1:1", "--takeoff", "5", "--scenario", "/nonexistent.toml"], "cannot read it"),
    (["fly", "--connect", "tcp:127.0.0.1:1", "--takeoff", "5", "--target", "udp:203.0.113.5:0"], "cannot listen"),
])
def test_cli_names_a_bad_path_in_one_line(argv: list[str], text: str, tmp_path: pathlib.Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    """Issue 11, row 9: each of these was a traceback; now one line naming the problem, exit 2, nothing written."""
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert text in err and "Traceback" not in err and len(err.strip().splitlines()) == 1, err


@pytest.mark.parametrize("scenario", ["paper-sitl-circle", "landing-circle"])  # the point mass, the autopilot model
@pytest.mark.parametrize("flag", ["--json", "--csv"])
def test_cli_names_an_output_that_fails_as_it_is_written(scenario: str, flag: str,
                                                          capsys: pytest.CaptureFixture[str]) -> None:
    """Issue 23, row 11: /dev/full passes the check before the run and fails on the write: a traceback and rc 1.
    Now one line naming the flag and the path, exit 2, and no result printed."""
    assert cli.main(["simulate", "--scenario", scenario, flag, "/dev/full"]) == 2
    out = capsys.readouterr()
    assert f"{flag} /dev/full: cannot be written (No space left on device)" in out.err, out.err
    assert "Traceback" not in out.err and len(out.err.strip().splitlines()) == 1 and not out.out, out


@pytest.mark.parametrize("flag, value", [("--runs", "0"), ("--runs", "-5"), ("--runs", "1000000000000"),
                                         ("--jobs", "-1"), ("--jobs", "0"), ("--seed", "-1")])
def test_montecarlo_counts_are_checked(flag: str, value: str, capsys: pytest.CaptureFixture[str]) -> None:
    """Issue 11, rows 9 and 10: a count out of range is refused by name (an absurd --runs drew every scenario up
    front and grew toward out-of-memory)."""
    with pytest.raises(SystemExit) as info:
        cli.main(["montecarlo", "--scenario", "paper-sitl-circle", flag, value])
    assert info.value.code == 2 and flag in capsys.readouterr().err
