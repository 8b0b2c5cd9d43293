"""The default gains design is cached on disk and reads back to the same gains."""

from __future__ import annotations

import pytest

import guidance.design
from cosim.gains import design_key as _design_key
from cosim.gains import designed_gains
from plant.build import cache_dir


def _cached_files():
    return sorted((cache_dir() / "gains").glob("*.yaml"))


def test_cache_returns_the_designed_gains_exactly(monkeypatch):
    args = (0.7, 0.4, 0.02, 160.0)
    fresh = guidance.design.design_gains(*args)
    first = designed_gains(*args)
    assert first == fresh
    assert _cached_files(), "the design was not written to the cache"

    def no_design(*a, **k):
        raise AssertionError("designed again although the gains are cached")

    monkeypatch.setattr(guidance.design, "design_gains", no_design)
    again = designed_gains(*args)
    assert again == fresh
    assert again.to_dict() == fresh.to_dict()


def test_other_inputs_are_other_entries():
    a = designed_gains(0.3, 0.3, 0.01, 150.0)
    b = designed_gains(0.6, 0.3, 0.01, 150.0)
    assert a != b
    assert a.tau_phi_s == pytest.approx(0.3) and b.tau_phi_s == pytest.approx(0.6)


def test_a_damaged_entry_is_designed_again():
    args = (0.9, 0.9, 0.05, 140.0)
    good = designed_gains(*args)
    entry = cache_dir() / "gains" / f"{_design_key(*args)}.yaml"
    assert entry.is_file()
    entry.write_text("k_psi: [not, a, number\n")
    assert designed_gains(*args) == good
    assert "[not, a, number" not in entry.read_text()  # replaced by the new design


def test_a_design_that_meets_no_floor_is_an_input_error(tmp_path, monkeypatch, capsys):
    """Since the margins come from the frequency response, every lag and step of the
    loader's range designs (a 1 us step included, which used to fail on round-off);
    the error path stays: the message names the keys and the way out."""
    import cosim.gains
    from cosim.cli import main

    def no_design(*args):
        raise ValueError("heading loop: no LQR weight meets the floors")

    cosim.gains.memo_designed_gains.cache_clear()
    monkeypatch.setattr(cosim.gains, "memo_designed_gains", no_design)
    scn = tmp_path / "s.yaml"
    scn.write_text(
        "name: s\nownship: {position_m: [0, 0, 1000], velocity_mps: [60, 0, 0]}\n"
        "simulation: {step_s: 0.01, duration_s: 1}\n"
    )
    assert main(["run", str(scn), "--no-log"]) == 2
    err = capsys.readouterr().err
    assert "cannot design tracker gains" in err and "simulation.step_s = 0.01 s" in err
    assert "tracker.gains" in err and "Traceback" not in err
