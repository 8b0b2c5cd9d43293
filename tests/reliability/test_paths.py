"""File names derived from input stay inside their folder (cosim.paths).

A scenario's ``name`` becomes the log's file name, a sweep's name the plots' stem, a
log's stem the figure folder: whatever they hold (``..``, a leading ``/``, a slash, a
newline), the file lands inside the folder it was meant for, and nothing is written
anywhere else.
"""

from __future__ import annotations

import pathlib

import pytest
import yaml

from cosim.paths import safe_name

SCENARIO = """\
name: {name}
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation:
  step_s: 0.05
  duration_s: 0.5
"""

NAMES = {
    "traversal": "../../escaped_log",
    "absolute": "/abs/path",
    "subfolder": "sub/dir",
    "newline": '"two\\nlines"',
    "backslash": '"..\\\\..\\\\win"',
    "dots": "'..'",
}


def _files(root: pathlib.Path) -> list[str]:
    return sorted(str(p.relative_to(root)) for p in root.rglob("*") if p.is_file())


@pytest.mark.parametrize("name", NAMES.values(), ids=NAMES.keys())
def test_scenario_name_never_leaves_the_log_folder(name, tmp_path, cli):
    scn = tmp_path / "s.yaml"
    scn.write_text(SCENARIO.format(name=name))
    logs = tmp_path / "x" / "a" / "b" / "logs"
    code, _, err = cli(["run", scn, "--log-dir", logs])
    assert code == 0, err
    files = _files(tmp_path)
    assert len(files) == 2, files  # the scenario and one log, nothing else anywhere
    log = pathlib.Path(files[0] if files[1] == "s.yaml" else files[1])
    assert log.parent == pathlib.Path("x/a/b/logs"), files
    assert log.suffix == ".mcap" and "\n" not in log.name and "/" not in log.name
    assert log.name.startswith(safe_name(yaml.safe_load(name)))


@pytest.mark.parametrize(
    ("raw", "safe"),
    [
        ("../../escaped_log", "escaped_log"),
        ("/abs/path", "abs_path"),
        ("sub/dir", "sub_dir"),
        ("two\nlines", "two_lines"),
        ("..", "run"),
        ("", "run"),
        ("a..b", "a_b"),
        ("x" * 400, "x" * 120),
    ],
)
def test_safe_name(raw, safe):
    assert safe_name(raw) == safe


def test_inside_refuses_a_path_outside_its_folder(tmp_path):
    from cosim.errors import InputError
    from cosim.paths import check_inside, inside

    assert inside(tmp_path, "../up", "--out").parent == tmp_path
    with pytest.raises(InputError, match="outside its folder"):
        check_inside(tmp_path / "logs", tmp_path / "logs" / ".." / "x.mcap", "--log-dir")
    (tmp_path / "logs").mkdir()
    (tmp_path / "logs" / "link").symlink_to(tmp_path)
    with pytest.raises(InputError, match="outside its folder"):
        check_inside(tmp_path / "logs", tmp_path / "logs" / "link" / "x", "--log-dir")


def test_sweep_plots_and_analyze_figures_stay_inside(tmp_path):
    from cosim.cli.analyze import default_out_dir
    from cosim.studies.keys import Axis
    from cosim.studies.plots import plot_sweep

    rows = [
        {"case": i, "status": "ok", "tau": v, "min_miss_m": 10.0 * i} for i, v in enumerate((1, 2))
    ]
    axis = Axis(name="../../tau", keys=("ownship.tau_phi_s",), values=(1, 2))
    out = tmp_path / "a" / "plots"
    paths = plot_sweep(rows, [axis], out, "../../escaped")
    assert paths and all(p.parent == out for p in paths)
    assert _files(tmp_path) == sorted(str(p.relative_to(tmp_path)) for p in paths)
    assert default_out_dir(tmp_path / "logs" / "...mcap").parent == tmp_path / "logs"
    assert default_out_dir(tmp_path / "logs" / "run.mcap") == tmp_path / "logs" / "run"
