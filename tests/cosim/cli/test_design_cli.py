"""``cosim design`` and the gains YAML it writes."""

from __future__ import annotations

import subprocess
import sys

import pytest
import yaml

from cosim.cli import main
from cosim.errors import InputError
from cosim.gains import read_gains_yaml, write_gains_yaml
from guidance.design import DesignSpec, analyze_gains, design_gains

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def test_design_prints_a_table_and_writes_gains_and_plots(tmp_path, capsys):
    out = tmp_path / "g" / "gains.yaml"
    plots = tmp_path / "plots"
    rc = main(
        [
            "design",
            "--tau-phi",
            "0.5",
            "--tau-theta",
            "0.3",
            "--step",
            "0.05",
            "--speed",
            "150",
            "--out",
            str(out),
            "--plots",
            str(plots),
        ]
    )
    assert rc == 0
    text = capsys.readouterr().out
    assert "heading" in text and "flight_path" in text
    assert "PM [deg]" in text and "GM [dB]" in text

    expected = design_gains(0.5, 0.3, 0.05, 150.0)
    assert read_gains_yaml(out) == expected
    report = analyze_gains(expected, 0.5, 0.3, 0.05, 150.0)
    assert f"{report.heading.phase_margin_deg:.3g}" in text
    raw = yaml.safe_load(out.read_text())
    assert raw["report"]["heading"]["phase_margin_deg"] == pytest.approx(
        report.heading.phase_margin_deg
    )
    for name in ("step.png", "bode.png"):
        data = (plots / name).read_bytes()
        assert data.startswith(PNG_MAGIC) and len(data) > 10_000


def test_design_specs_and_delay_reach_the_gains(tmp_path, capsys):
    out = tmp_path / "gains.yaml"
    rc = main(
        [
            "design",
            "--tau-phi",
            "1",
            "--tau-theta",
            "1",
            "--step",
            "0.02",
            "--delay-steps",
            "2",
            "--heading-time-constant",
            "3",
            "--flight-path-integral",
            "5",
            "--out",
            str(out),
        ]
    )
    assert rc == 0
    gains = read_gains_yaml(out)
    spec = DesignSpec(heading_time_constant_s=3.0, flight_path_integral_time_s=5.0)
    assert gains == design_gains(1.0, 1.0, 0.02, 187.1, spec=spec, delay_steps=2)
    assert len(gains.k_bank_delay) == 2 and gains.k_gamma_int > 0
    assert "k_bank_delay" in capsys.readouterr().out


def test_an_unreachable_spec_is_reported_as_a_note(capsys):
    rc = main(
        [
            "design",
            "--tau-phi",
            "2",
            "--tau-theta",
            "2",
            "--step",
            "0.05",
            "--delay-steps",
            "4",
            "--heading-time-constant",
            "0.2",
        ]
    )
    assert rc == 0
    assert "note: heading loop" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("args", "flag"),
    [
        (["--tau-phi", "0", "--tau-theta", "0.5", "--step", "0.05"], "--tau-phi"),
        (["--tau-phi", "0.5", "--tau-theta", "-1", "--step", "0.05"], "--tau-theta"),
        (["--tau-phi", "0.5", "--tau-theta", "0.5", "--step", "0"], "--step"),
        (["--tau-phi", "0.5", "--tau-theta", "0.5", "--step", "nan"], "--step"),
        (["--tau-phi", "0.5", "--tau-theta", "0.5", "--step", "0.05", "--speed", "0"], "--speed"),
        (
            ["--tau-phi", "0.5", "--tau-theta", "0.5", "--step", "0.05", "--delay-steps", "-1"],
            "--delay-steps",
        ),
        (
            ["--tau-phi", "0.5", "--tau-theta", "0.5", "--step", "0.05", "--damping", "1.2"],
            "--damping",
        ),
    ],
)
def test_bad_values_are_one_clear_input_error(args, flag, capsys):
    rc = main(["design", *args])
    assert rc == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and flag in err
    assert "Traceback" not in err


def test_design_help_runs_as_a_subprocess():
    res = subprocess.run(
        [sys.executable, "-m", "cosim.cli", "design", "--help"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert res.returncode == 0, res.stderr
    assert "--tau-phi" in res.stdout and "--plots" in res.stdout
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "cosim.cli",
            "design",
            "--tau-phi",
            "0",
            "--tau-theta",
            "1",
            "--step",
            "0.1",
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    assert res.returncode == 2
    assert res.stderr.strip().startswith("cosim: error: --tau-phi")


# -------------------------------------------------------------------------------------
# read_gains_yaml


@pytest.fixture
def gains_file(tmp_path):
    g = design_gains(0.5, 0.5, 0.05, 187.1)
    return write_gains_yaml(tmp_path / "gains.yaml", g, analyze_gains(g, 0.5, 0.5, 0.05, 187.1))


def _edit(path, **changes):
    data = yaml.safe_load(path.read_text())
    for key, value in changes.items():
        if value is ...:
            del data[key]
        else:
            data[key] = value
    path.write_text(yaml.safe_dump(data))
    return path


def test_round_trip_is_exact(tmp_path):
    g = design_gains(0.8, 0.2, 0.01, 60.0, delay_steps=1)
    path = write_gains_yaml(tmp_path / "a.yaml", g)
    assert read_gains_yaml(path) == g
    assert "report" not in yaml.safe_load(path.read_text())


@pytest.mark.parametrize(
    ("changes", "key"),
    [
        ({"k_psi": ...}, "k_psi"),
        ({"k_bank": "high"}, "k_bank"),
        ({"step_s": 0.0}, "step_s"),
        ({"delay_steps": -2}, "delay_steps"),
        ({"k_pitch_delay": [0.1]}, "k_bank_delay"),
        ({"bank_gain": 1.0}, "bank_gain"),
        ({"k_psi": -3.0}, "k_psi"),
        ({"report": [1, 2]}, "report"),
        ({"design_spec": {"damping_min": 0.8, "foo": 1}}, "design_spec.foo"),
    ],
)
def test_bad_content_names_the_file_and_the_key(gains_file, changes, key):
    path = _edit(gains_file, **changes)
    with pytest.raises(InputError) as info:
        read_gains_yaml(path)
    msg = str(info.value)
    assert str(path) in msg
    assert f"'{key}'" in msg


def test_missing_file_and_bad_yaml_are_input_errors(tmp_path):
    with pytest.raises(InputError, match="gains file not found"):
        read_gains_yaml(tmp_path / "nope.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("k_psi: [1, 2\nk_bank: 3\n")
    with pytest.raises(InputError, match=r"bad\.yaml: line \d+, column \d+: YAML syntax error"):
        read_gains_yaml(bad)
    scalar = tmp_path / "scalar.yaml"
    scalar.write_text("3.5\n")
    with pytest.raises(InputError, match="is a mapping"):
        read_gains_yaml(scalar)


def test_design_plots_the_fmu_step_next_to_the_linear_one(tmp_path, capsys):
    from cosim.cli import main

    code = main(
        [
            "design",
            "--tau-phi",
            "0.5",
            "--tau-theta",
            "0.5",
            "--step",
            "0.05",
            "--plots",
            str(tmp_path),
            "--fmu",
        ]
    )
    assert code == 0
    assert (tmp_path / "step.png").stat().st_size > 10_000


def test_design_fmu_needs_plots(capsys):
    from cosim.cli import main

    code = main(["design", "--tau-phi", "0.5", "--tau-theta", "0.5", "--step", "0.05", "--fmu"])
    assert code == 2
    assert "--plots" in capsys.readouterr().err


def test_fmu_step_matches_the_linear_loops():
    """The tracker on the real plant FMU flies the step the linear loops predict."""
    import math

    import numpy as np

    from cosim.stepresponse import fmu_step_response, linear_step_response
    from guidance.design import design_gains

    gains = design_gains(0.5, 0.5, 0.02, 150.0)
    step = math.radians(1.0)
    lin = linear_step_response(gains, step_rad=step, duration_s=15.0)
    fmu = fmu_step_response(gains, step_rad=step, duration_s=15.0)
    assert np.max(np.abs(lin.psi - fmu.psi)) < 0.01 * step
    assert np.max(np.abs(lin.theta - fmu.theta)) < 0.01 * step
