"""Numeric edges of every numeric scenario key: a run or a clear error, never a crash.

The smallest subnormal, a tiny, a huge and an enormous value for each key, through
``cosim run`` in this process: the answer is exit code 0, 1 or 2 with one message, and
never an internal error or a warning (warnings are errors under this project's pytest
settings, so an overflow in guidance or the gain design fails the case). The corpus
(tests/bad_inputs/cases.yaml) holds the three the probe found: log.scene_rate_hz 1e-310
(OverflowError) and 5e-324 (ZeroDivisionError), simulation.start_s 1e11 (log times
past uint64 after the file was created).
"""

from __future__ import annotations

import itertools

import pytest
import yaml

BASE = {
    "name": "edge",
    "ownship": {"position_m": [0, 0, 1000], "velocity_mps": [60, 0, 0]},
    "targets": [
        {
            "name": "ahead",
            "position_m": [3000, 0, 1000],
            "velocity_mps": [-20, 0, 0],
            "semi_axes_m": [300, 300, 150],
        }
    ],
    "simulation": {"step_s": 0.05, "duration_s": 1},
}
KEYS = [
    ("ownship", "tau_phi_s"),
    ("ownship", "tau_theta_s"),
    ("ownship", "bank_limit_deg"),
    ("ownship", "pitch_limit_deg"),
    ("guidance", "rate_hz"),
    ("guidance", "look_ahead_s"),
    ("guidance", "range_m"),
    ("guidance", "margin"),
    ("datalink", "rate_hz"),
    ("datalink", "latency_s"),
    ("simulation", "step_s"),
    ("simulation", "duration_s"),
    ("simulation", "start_s"),
    ("simulation", "step_timeout_s"),
    ("log", "scene_rate_hz"),
    ("plant", "max_substep_s"),
]
VALUES = [5e-324, 1e-310, 1e-9, 1e9, 1e300]
CASES = list(itertools.product(KEYS, VALUES))


@pytest.mark.parametrize(("where", "value"), CASES, ids=[f"{s}.{k}={v:g}" for (s, k), v in CASES])
def test_numeric_edge_is_a_run_or_a_clear_error(where, value, tmp_path, cli):
    section, key = where
    data = yaml.safe_load(yaml.safe_dump(BASE))
    data.setdefault(section, {})[key] = value
    path = tmp_path / "edge.yaml"
    path.write_text(yaml.safe_dump(data))
    code, _, err = cli(["run", path, "--no-log"])
    assert code in (0, 1, 2), err
    assert "internal error" not in err and "Traceback" not in err, err
    if code:
        assert err.count("cosim: error:") == 1, err
