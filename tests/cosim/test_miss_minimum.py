"""The summary's miss distances are solved only where they could be the smallest
(`guidance.miss_near_minimum`): the minimum and its first sample are the full
series', bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

import guidance
from guidance import miss_near_minimum
from guidance.orientation import velocity_frames


def _track(rng, k: int, inside: bool) -> tuple[np.ndarray, np.ndarray]:
    """An own track and a target track passing each other, K samples."""
    t = np.linspace(-60.0, 60.0, k)[:, None]
    own = np.array([0.0, 0.0, 100.0]) + t * rng.normal(0.0, 30.0, 3)
    miss = rng.normal(0.0, 40.0 if inside else 400.0, 3)
    tgt = miss + np.array([0.0, 0.0, 100.0]) + t * rng.normal(0.0, 30.0, 3)
    return own, tgt


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("oriented", [False, True])
def test_the_minimum_and_its_first_sample_are_the_full_series(seed, oriented):
    rng = np.random.default_rng(seed)
    own, tgt = _track(rng, 3001, inside=seed % 2 == 0)
    axes = rng.uniform(20.0, 600.0, 3)
    rot = velocity_frames(np.gradient(tgt, axis=0)) if oriented else None
    full = np.asarray(guidance.miss_distance(own, tgt, axes, rot), float)
    got = miss_near_minimum(own, tgt, axes, rot)
    j = int(np.argmin(full))
    assert int(np.argmin(got)) == j
    assert got[j] == full[j]
    solved = np.isfinite(got)
    assert np.array_equal(got[solved], full[solved])  # to the bit where solved
    assert (full[~solved] > full[j]).all()  # what was not solved could not be the minimum
    assert solved.sum() < len(full) // 2  # and the bound prunes


@pytest.mark.parametrize("seed", range(6))
def test_one_rotation_for_every_sample(seed):
    """A region held at one orientation (the resolvability check's escapes): one (3, 3)
    rotation serves every sample, and the answer is the full series' to the bit."""
    rng = np.random.default_rng(100 + seed)
    own, tgt = _track(rng, 2001, inside=seed % 2 == 0)
    axes = rng.uniform(20.0, 600.0, 3)
    rot = velocity_frames(rng.normal(0.0, 30.0, 3))
    assert rot.shape == (3, 3)
    full = np.asarray(guidance.miss_distance(own, tgt, axes, rot), float)
    got = miss_near_minimum(own, tgt, axes, rot)
    j = int(np.argmin(full))
    assert int(np.argmin(got)) == j and got[j] == full[j]
    solved = np.isfinite(got)
    assert np.array_equal(got[solved], full[solved])
    assert solved.sum() < len(full) // 2


def test_ties_keep_the_first_sample():
    """A track that holds its closest distance for a while: the first of the equal
    samples is the one reported, as argmin of the full series gives it."""
    k = 400
    own = np.zeros((k, 3))
    own[:, 0] = np.concatenate(
        [np.linspace(-500.0, 0.0, 150), np.zeros(100), np.linspace(0, 500, 150)]
    )
    tgt = np.tile([0.0, 300.0, 0.0], (k, 1))
    axes = np.array([100.0, 100.0, 50.0])
    full = np.asarray(guidance.miss_distance(own, tgt, axes), float)
    got = miss_near_minimum(own, tgt, axes)
    assert int(np.argmin(got)) == int(np.argmin(full)) == 149
    assert got[149] == full[149] == pytest.approx(200.0)


def test_no_samples():
    assert miss_near_minimum(np.empty((0, 3)), np.empty((0, 3)), np.ones(3)).shape == (0,)
