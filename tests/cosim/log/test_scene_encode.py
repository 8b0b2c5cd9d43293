"""The fast /scene and /tf path (SceneBuilder.encode) gives the SDK's bytes, and the
batch writer logs what it did before (issue 17)."""

from __future__ import annotations

import math
import pathlib

import numpy as np
import pytest

from cosim.log.scene import TRAIL_POINTS, SceneBuilder, _field, _timestamp, _varint, _xyz
from cosim.observers import RunContext
from cosim.scenario import parse_scenario

SCENARIOS = pathlib.Path(__file__).resolve().parents[3] / "scenarios"


def _ctx(n_targets: int) -> RunContext:
    path = SCENARIOS / ("two_targets.yaml" if n_targets > 1 else "pairwise.yaml")
    scn = parse_scenario(path.read_text(), path=path)
    names = tuple(t.name for t in scn.targets)
    axes = np.array([t.semi_axes for t in scn.targets], float)
    return RunContext(
        scenario=scn,
        gains=None,
        margin=1.05,
        target_names=names,
        semi_axes=axes,
        predicted_entry_s=np.full(len(names), np.nan),
        provenance={},
    )


def _both(ctx, frames):
    """(encode's bytes, the SDK's encoding of update's objects) of every frame."""
    fast, ref = SceneBuilder(ctx), SceneBuilder(ctx)
    for args in frames:
        scene, tf = fast.encode(*args)
        s_obj, tf_obj = ref.update(*args)
        yield (scene, tf), (s_obj.encode(), tf_obj.encode())


@pytest.mark.parametrize("n_targets", [1, 2])
def test_encode_is_the_sdk_encoding_of_update(n_targets):
    ctx = _ctx(n_targets)
    rng = np.random.default_rng(17)
    n = len(ctx.target_names)
    frames = []
    # t = 0 (an empty time stamp), zeros in positions and angles (fields left out), a
    # straight-up direction, every state, then a long run: the trail is thinned twice
    for k in range(2 * TRAIL_POINTS + 300):
        t = 0.0 if k == 0 else k * 2.0 + rng.uniform(0, 1e-3)
        own = rng.normal(0, 3000, 10)
        if k % 7 == 0:
            own[[0, 6, 8]] = 0.0
        if k % 11 == 0:
            own[1] = -0.0
        targets = rng.normal(0, 3000, (n, 6))
        if k % 5 == 0:
            targets[0, :3] = 0.0
        known = rng.random(n) < 0.6
        conflicting = known & (rng.random(n) < 0.5)
        direction = (0.0, 0.0, 1.0) if k % 13 == 0 else rng.normal(size=3)
        direction = np.asarray(direction) / np.linalg.norm(direction)
        frames.append((t, own, targets, known, conflicting, direction))
    count = 0
    for got, want in _both(ctx, frames):
        assert got == want, f"frame {count}"
        count += 1
    assert count == len(frames)


@pytest.mark.parametrize("n_targets", [1, 2])
def test_encode_with_well_clear_cylinders(n_targets):
    # the DO-365 cylinders (cosim.daa): every alert level, zeros in positions
    ctx = _ctx(n_targets)
    rng = np.random.default_rng(27)
    n = len(ctx.target_names)
    frames = []
    for k in range(200):
        targets = rng.normal(0, 3000, (n, 6))
        if k % 5 == 0:
            targets[0, :3] = 0.0
        d = rng.normal(size=3)
        alert = rng.integers(0, 4, n)
        known = rng.random(n) < 0.6
        frames.append(
            (k * 0.2, rng.normal(0, 3000, 10), targets, known, known, d / np.linalg.norm(d), alert)
        )
    got_all = list(_both(ctx, frames))
    assert all(got == want for got, want in got_all)
    scene, _ = got_all[3][1]
    assert b"daa/" in scene and b"alert" in scene


def test_protobuf_helpers():
    assert _varint(0) == b"\x00"
    assert _varint(300) == b"\xac\x02"
    assert _varint(2**31) == b"\x80\x80\x80\x80\x08"
    with pytest.raises(ValueError):
        _varint(-1)
    assert _field(2, b"x" * 200)[:3] == b"\x12\xc8\x01"
    assert _xyz(0.0, -0.0, 0.0) == b""  # defaults are left out, -0.0 too (as prost)
    assert _xyz(math.nan, 0.0, 1.0)[:1] == b"\x09"
    assert _timestamp(0) == b""
    assert _timestamp(1_500_000_000) == b"\x08\x01\x10\x80\xca\xb5\xee\x01"


def test_log_rows_hands_over_each_row_whole():
    """The per-step fast path: every row's bytes, trailing zero bytes kept (a message
    ending in false flags and a 0.0), each with its own time."""
    from cosim.log.layouts import TARGET
    from cosim.log.topics import _log_rows

    rows = TARGET.empty(4)
    rows["x"] = [1.5, 0.0, -2.0, 0.0]
    rows["known"] = [1, 0, 1, 0]
    got = []
    _log_rows(lambda body, ns: got.append((body, ns)), rows, [10, 20, 30, 40])
    raw, size = rows.tobytes(), rows.itemsize
    assert got == [(raw[j * size : (j + 1) * size], (j + 1) * 10) for j in range(4)]
    assert all(type(body) is bytes and len(body) == size for body, _ in got)
