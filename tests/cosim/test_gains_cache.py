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
