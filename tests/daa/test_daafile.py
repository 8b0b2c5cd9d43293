""".daa files: parsing, writing, `cosim export-daa` and `cosim run F.daa`."""

from __future__ import annotations

import math
import pathlib

import numpy as np
import pytest

from cosim.cli import main as cosim_main
from cosim.daafile import (
    EARTH_RADIUS_M,
    format_daa,
    parse_daa,
    read_daa,
    relative_states,
    scenario_data,
)
from cosim.errors import InputError
from cosim.log.reader import read_log
from guidance.daa import FPM, FT, KNOT, NMI

ROOT = pathlib.Path(__file__).resolve().parents[2]


def cli(argv, capsys):
    capsys.readouterr()
    try:
        code = cosim_main([str(a) for a in argv])
    except SystemExit as exc:
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


def test_parse_units_comments_parameters_and_extra_columns():
    text = """# a comment
filetype = state
NAME sx sy sz trk gs vs time alerter
[none] [nmi] [km] [ft] [deg] [knot] [fpm] [min] [none]

own  1 2 1000 90 100 600 0 1
intr 0 0 2000 180 200 -600 0 1
own  1 2 1000 90 100 600 0.5 1
intr 0 0 2000 180 200 -600 0.5 1
"""
    d = parse_daa(text, "x.daa")
    assert d.names == ("own", "intr") and d.ownship == "own"
    assert d.times.tolist() == [0.0, 30.0]
    assert d.position[0, 0] == pytest.approx([NMI, 2000.0, 1000 * FT])
    # track 90 deg: east; 180 deg: south
    assert d.velocity[0, 0] == pytest.approx([100 * KNOT, 0.0, 600 * FPM], abs=1e-12)
    assert d.velocity[0, 1] == pytest.approx([0.0, -200 * KNOT, -600 * FPM], abs=1e-12)
    s, _ = relative_states(d)
    assert s.shape == (2, 1, 3) and s[0, 0] == pytest.approx([NMI, 2000.0, -1000 * FT])


def test_geodetic_projection():
    # the traffic 0.1 deg north of the ownship on the same meridian, flying east at 100 kn
    text = """NAME, lat, lon, alt, vx, vy, vz, time
[none], [deg], [deg], [ft], [knot], [knot], [fpm], [s]
own, 10.0, 20.0, 5000, 0, 100, 0, 0
intr, 10.1, 20.0, 6000, 100, 0, 0, 0
own, 10.0, 20.1, 5000, 0, 100, 0, 1
intr, 10.1, 20.1, 6000, 100, 0, 0, 1
"""
    d = parse_daa(text, "g.daa")
    assert d.geodetic
    north = EARTH_RADIUS_M * math.sin(math.radians(0.1))  # orthographic: R sin(angle)
    assert d.position[0, 1, :2] == pytest.approx([0.0, north], abs=1e-6)
    assert d.velocity[0, 1] == pytest.approx([100 * KNOT, 0.0, 0.0], abs=1e-9)
    s, _ = relative_states(d)
    # projected at the ownship of each time: the same relative geometry both times
    assert s[1, 0] == pytest.approx(s[0, 0], abs=1e-6)
    assert s[0, 0] == pytest.approx([0.0, -north, -1000 * FT], abs=1e-6)


@pytest.mark.parametrize(
    ("text", "fragments"),
    [
        ("NAME, sx, sy, vx, vy, vz, time\n", ["line 1", "lacks column(s) sz"]),
        (
            "NAME, sx, sy, sz, vx, vy, vz, time\n[none], [m], [m], [m], [m/s], [m/s], [s]\n",
            ["line 2", "7 units for 8 columns"],
        ),
        (
            "NAME, sx, sy, sz, vx, vy, vz, time\n[none], [m], [m], [m], [m/s], [m/s], [m/s], [s]\n"
            "own, 0, 0, 0, 1, 0, 0, 0\nown, 0, 0, 0, 1, 0, 0, 0\n",
            ["line 4", "second row of 'own'", "line 3"],
        ),
        (
            "NAME, sx, sy, sz, vx, vy, vz, time\n[none], [m], [m], [m], [m/s], [m/s], [m/s], [s]\n"
            "own, 0, 0, 0, 1, 0, 0, 0\nb, 0, 0, 0, 1, 0, 0, 0\nb, 0, 0, 0, 1, 0, 0, 1\n",
            ["no ownship ('own'", "time 1 s", "line 5"],
        ),
        (
            "NAME, sx, sy, sz, vx, vy, vz, time\n[none], [m], [m], [m], [m/s], [m/s], [m/s], [s]\n"
            "own, 0, 0, inf, 1, 0, 0, 0\n",
            ["line 3", "'inf' is not finite"],
        ),
        ("", ["no header line"]),
    ],
)
def test_malformed(text, fragments):
    with pytest.raises(InputError) as err:
        parse_daa(text, "bad.daa")
    msg = str(err.value)
    assert msg.startswith("bad.daa: ")
    for f in fragments:
        assert f in msg


def test_format_parse_round_trip():
    rng = np.random.default_rng(3)
    t = np.arange(5) * 0.5
    p = rng.normal(0, 5000, (5, 3, 3))
    v = rng.normal(0, 50, (5, 3, 3))
    p[2, 2] = np.nan  # not present at 1 s
    d = parse_daa(format_daa(["own", "a", "b"], t, p, v), "rt.daa")
    ok = ~np.isnan(p)
    assert np.allclose(d.position[ok], p[ok], atol=1e-6)
    assert np.isnan(d.position[2, 2]).all()
    with pytest.raises(ValueError, match="without commas or spaces"):
        format_daa(["own", "a b"], t, p[:, :2], v[:, :2])


def test_scenario_data_extrapolates_late_traffic():
    text = """NAME, sx, sy, sz, vx, vy, vz, time
[none], [m], [m], [m], [m/s], [m/s], [m/s], [s]
own, 0, 0, 1000, 50, 0, 0, 10
own, 50, 0, 1000, 50, 0, 0, 11
late, 4000, 0, 1000, -40, 0, 0, 11
"""
    data = scenario_data(parse_daa(text, "late.daa"))
    (tg,) = data["targets"]
    assert tg["appear_s"] == 1.0
    assert tg["position_m"] == pytest.approx([4040.0, 0.0, 1000.0])
    assert tg["semi_axes_m"] == pytest.approx([0.66 * NMI, 0.66 * NMI, 450 * FT])
    assert data["simulation"]["duration_s"] == pytest.approx(1.0)


def test_export_and_fly_again_reproduces_the_targets(tmp_path, capsys):
    # a run with four targets and manoeuvring guidance, exported at 1 Hz and flown again
    code, out, _ = cli(
        [
            "run",
            ROOT / "scenarios" / "multi_intruder.yaml",
            "--log-dir",
            tmp_path / "a",
            "--no-progress",
        ],
        capsys,
    )
    assert code == 0, out
    (log_a,) = (tmp_path / "a").glob("*.mcap")
    f = tmp_path / "mi.daa"
    code, out, err = cli(["export-daa", log_a, "--out", f], capsys)
    assert code == 0, err
    d = read_daa(f)
    run_a = read_log(log_a)
    assert d.names[0] == "ownship" and list(d.names[1:]) == list(run_a.target_names)
    assert d.times.tolist() == list(np.arange(101.0))
    assert run_a.own["psi"].std() > 0.01  # the own UAV did manoeuvre
    code, out, err = cli(
        ["run", f, "--log-dir", tmp_path / "b", "--no-progress", "--semi-axes", "300,300,150"],
        capsys,
    )
    assert code == 0, err
    (log_b,) = (tmp_path / "b").glob("*.mcap")
    run_b = read_log(log_b)
    idx = np.searchsorted(run_b.t, d.times - d.times[0])
    assert np.allclose(run_b.t[idx], d.times - d.times[0], atol=1e-9)
    err_m = np.abs(run_b.target_pos[idx] - d.position[:, 1:]).max()
    assert err_m < 1.0, err_m
    # the ownship starts where the file's does, at the file's speed
    assert np.allclose(run_b.own_pos[0], d.position[0, 0], atol=1e-6)


def test_cli_errors(tmp_path, capsys):
    bad = tmp_path / "x.daa"
    bad.write_text("NAME, sx, sy, sz, vx, vy, vz, time\n[none], [m], [m], [m], [m/s]\n")
    code, _, err = cli(["run", bad, "--no-log"], capsys)
    assert code == 2 and "x.daa: line 2" in err and "Traceback" not in err
    code, _, err = cli(
        ["run", ROOT / "scenarios" / "pairwise.yaml", "--no-log", "--semi-axes", "1,1,1"],
        capsys,
    )
    assert code == 2 and "--semi-axes applies to a .daa file" in err
    code, _, err = cli(["export-daa", tmp_path / "none.mcap"], capsys)
    assert code == 2 and "not found" in err
