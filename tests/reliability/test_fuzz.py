"""Property tests (hypothesis): only documented errors come out of the loader and guidance.

Scenario loader: whatever mapping or text it is given, ``parse_scenario`` returns a
Scenario or raises a CosimError (InputError), never anything else, and never warns
(numpy overflow warnings are errors under this project's pytest settings).

Guidance: for any finite geometry, degenerate ones included (zero relative position or
velocity, a start on the surface or inside, needle-thin or pancake-flat ellipsoids, a
target flying with the own UAV, coinciding targets), ``conflict``, ``conflicts``,
``miss_distance``, ``grazing_direction``, ``grazing_direction_at_speed`` and ``resolve``
return finite results where their docs promise them (a nan only where documented, such
as the entry time of a line that never meets the ellipsoid) or raise the ValueError their
docs name, never another exception.

The examples are drawn from a fixed seed, so CI runs the same ones each time; set
COSIM_FUZZ_EXAMPLES (say 5000) and COSIM_FUZZ_RANDOM=1 to search wider locally.
"""

from __future__ import annotations

import copy
import math
import os

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import guidance
from cosim.errors import CosimError
from cosim.scenario import Scenario, parse_scenario

EXAMPLES = int(os.environ.get("COSIM_FUZZ_EXAMPLES", "300"))
FUZZ = settings(
    max_examples=EXAMPLES,
    deadline=None,
    derandomize=not os.environ.get("COSIM_FUZZ_RANDOM"),
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
SLOW_FUZZ = settings(FUZZ, max_examples=max(20, EXAMPLES // 3))

VALID = {
    "name": "fuzz",
    "ownship": {"position_m": [0, 0, 1000], "velocity_mps": [60, 0, 0], "goal_m": [9000, 0, 1000]},
    "targets": [
        {"name": "a", "position_m": [3000, 0, 1000], "velocity_mps": [-20, 0, 0],
         "semi_axes_m": [300, 300, 150]},
        {"position_m": [3000, -2500, 1000], "velocity_mps": [0, 50, 0],
         "semi_axes_m": [300, 300, 150], "appear_s": 5},
    ],
    "guidance": {"mode": "exact", "rate_hz": 10, "look_ahead_s": 60, "margin": 1.1},
    "datalink": {"rate_hz": 5, "latency_s": 0.2, "extrapolate": True},
    "simulation": {"step_s": 0.01, "duration_s": 100},
    "log": {"dir": "logs", "mcap": False},
    "seed": 3,
}  # fmt: skip

# ------------------------------------------------------------------ scenario loader

numbers = st.one_of(
    st.integers(min_value=-(10**20), max_value=10**20),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, 0.0, -0.0, 1e-320, 5e-324, 1e308, -1e308, 0.01, 1, 2, 3, 16, 17]),
)
scalars = st.one_of(st.none(), st.booleans(), numbers, st.text(max_size=12))
keys = st.one_of(
    st.text(max_size=12),
    st.sampled_from(
        ["ownship", "simulation", "targets", "position_m", "velocity_mps", "semi_axes_m",
         "duration_s", "step_s", "mode", "rate_hz", "margin", "name", "<<"]
    ),
    st.integers(-3, 3),
    st.none(),
    st.booleans(),
)  # fmt: skip
values = st.recursive(
    scalars,
    lambda children: st.one_of(
        st.lists(children, max_size=5), st.dictionaries(keys, children, max_size=5)
    ),
    max_leaves=20,
)


def _paths(data, prefix=()):
    """Every key path into a nested mapping/list."""
    yield prefix
    if isinstance(data, dict):
        for k, v in data.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from _paths(v, (*prefix, i))


ALL_PATHS = [p for p in _paths(VALID) if p]


@st.composite
def mutated(draw):
    """A valid scenario with a few values replaced, keys removed or keys added."""
    data = copy.deepcopy(VALID)
    for _ in range(draw(st.integers(1, 4))):
        path = draw(st.sampled_from(ALL_PATHS))
        parent = data
        try:
            for part in path[:-1]:
                parent = parent[part]
        except (KeyError, IndexError, TypeError):
            continue
        action = draw(st.sampled_from(["replace", "delete", "add", "scale"]))
        last = path[-1]
        try:
            if action == "replace":
                parent[last] = draw(values)
            elif action == "delete":
                del parent[last]
            elif action == "add" and isinstance(parent, dict):
                parent[draw(keys)] = draw(values)
            elif action == "scale" and isinstance(parent[last], int | float):
                parent[last] = parent[last] * draw(numbers)
        except (KeyError, IndexError, TypeError, OverflowError):
            continue
    return data


def _only_documented_errors(data_or_text) -> None:
    try:
        scn = parse_scenario(data_or_text, origin="fuzz.yaml")
    except CosimError as exc:
        text = str(exc)
        assert text.startswith("fuzz.yaml"), text
        assert "Traceback" not in text
        return
    assert isinstance(scn, Scenario)
    assert scn.n_steps >= 1 and scn.guidance_every >= 1 and scn.datalink_every >= 1
    assert scn.speed > 0 and math.isfinite(scn.speed)
    assert np.isfinite(scn.nominal_direction).all()
    assert math.isclose(float(np.linalg.norm(scn.nominal_direction)), 1.0, rel_tol=1e-9)


@FUZZ
@given(mutated())
def test_loader_on_mutated_scenarios(data):
    _only_documented_errors(data)


@FUZZ
@given(st.dictionaries(keys, values, max_size=6))
def test_loader_on_arbitrary_mappings(data):
    _only_documented_errors(data)


@FUZZ
@given(values)
def test_loader_on_arbitrary_values(data):
    _only_documented_errors(data)


def _dump(data) -> str:
    try:
        return yaml.safe_dump(data, sort_keys=False)
    except yaml.YAMLError:
        return "{}"


@FUZZ
@given(mutated().map(_dump))
def test_loader_on_mutated_yaml_text(text):
    _only_documented_errors(text)


YAML_PIECES = st.sampled_from(
    ["ownship:", "simulation:", "  position_m: [0, 0, 1000]", "  velocity_mps: [60, 0, 0]",
     "  duration_s: 10", "targets:", "  - position_m: [1, 2, 3]", "    semi_axes_m: [1, 1, 1]",
     "&a", "*a", "<<: *a", "!!python/object:os.system", "!!binary AAAA", "---", "...", "[",
     "]", "{", "}", ":", "- ", "? ", "|", ">", "'", '"', "\t", "#", "%YAML 1.1", "~",
     ".inf", ".nan", "0x1F", "1e400", "2001-12-14", "yes", "off", "null"]
)  # fmt: skip


@FUZZ
@given(st.lists(st.one_of(YAML_PIECES, st.text(max_size=10)), max_size=12).map("\n".join))
def test_loader_on_yaml_like_text(text):
    _only_documented_errors(text)


@FUZZ
@given(st.text(max_size=200))
def test_loader_on_arbitrary_text(text):
    _only_documented_errors(text)


def test_loader_on_recursive_and_deep_yaml():
    deep_block = "a:\n" + "".join(" " * i + "b:\n" for i in range(1, 400))
    for text in (
        "a: &x [*x]\n",
        "ownship: &o {p: *o}\nsimulation: {duration_s: 1}\n",
        "[" * 5000 + "]" * 5000,
        deep_block,
    ):
        _only_documented_errors(text)


def test_loader_on_a_file_of_random_bytes(tmp_path):
    from cosim.scenario import load_scenario

    rng = np.random.default_rng(0)
    for i in range(50):
        path = tmp_path / f"s{i}.yaml"
        path.write_bytes(
            rng.integers(0, 256, size=int(rng.integers(0, 400))).astype(np.uint8).tobytes()
        )
        try:
            load_scenario(path)
        except CosimError:
            pass


# ------------------------------------------------------------------ guidance

special = st.sampled_from([0.0, -0.0, 1e-12, -1e-12, 1e-6, 1.0, -1.0, 300.0, -300.0])
# Subnormal components are left out: see test_grazing_at_speed_with_a_subnormal_nominal.
finite = {"allow_nan": False, "allow_infinity": False, "allow_subnormal": False}
coords = st.one_of(special, st.floats(-1e5, 1e5, **finite))
speeds = st.one_of(special, st.floats(-500.0, 500.0, **finite))
vec = st.tuples(coords, coords, coords).map(np.array)
vel = st.tuples(speeds, speeds, speeds).map(np.array)
axis = st.one_of(
    st.sampled_from([1e-3, 1.0, 150.0, 300.0, 1e4, 1e5]),
    st.floats(1e-3, 1e5, **finite),
)
axes = st.tuples(axis, axis, axis).map(np.array)
look = st.one_of(st.just(math.inf), st.floats(1e-3, 1e4))


def _zero(x) -> bool:
    """Zero as guidance sees it: |x| rounds to 0 (a 1e-200 vector's square underflows)."""
    return x is not None and math.sqrt(float(np.dot(x, x))) == 0.0


def _not_outside(r, s) -> bool:
    """Inside, or on the surface within rounding: where "r must lie outside" may be raised."""
    q = r / s
    return float(q @ q) - 1.0 < 1e-12


def _unit_finite(u, what="direction"):
    u = np.asarray(u, float)
    assert u.shape == (3,), what
    assert np.isfinite(u).all(), f"{what} {u}"
    assert math.isclose(float(np.linalg.norm(u)), 1.0, rel_tol=1e-6), f"{what} {u}"


@st.composite
def on_surface(draw):
    """r exactly on (up to rounding) the ellipsoid: the degenerate start."""
    s = draw(axes)
    d = draw(vec)
    n = float(np.linalg.norm(d / s))
    if n == 0.0:
        d, n = np.array([1.0, 0.0, 0.0]), 1.0 / s[0]
    return d / n, s


geometry = st.one_of(st.tuples(vec, axes), on_surface())


@FUZZ
@given(geometry, vel, look)
def test_conflict_is_finite_and_consistent(rs, v, look_ahead):
    r, s = rs
    cd = guidance.conflict(r, v, s, look_ahead_s=look_ahead)
    for name in ("A", "B", "C", "discriminant"):
        assert math.isfinite(getattr(cd, name)), name
    if cd.conflict:
        assert not math.isnan(cd.t_entry) and not math.isnan(cd.t_exit)
        assert cd.t_exit > 0 and cd.t_entry <= look_ahead
    if not (math.isnan(cd.t_entry) or math.isnan(cd.t_exit)):
        assert cd.t_entry <= cd.t_exit
    assert math.isnan(cd.t_closest) == (cd.A == 0.0)
    many = guidance.conflicts(r[None, :], v[None, :], s, look_ahead_s=look_ahead)
    assert bool(many.conflict[0]) == cd.conflict
    assert bool(many.inside[0]) == cd.inside


@FUZZ
@given(geometry, vec)
def test_miss_distance_is_finite_and_signed(rs, centre):
    r, s = rs
    d = guidance.miss_distance(centre + r, centre, s)
    assert math.isfinite(d)
    c = float(np.sum((r / s) ** 2)) - 1.0
    if c < -1e-6:
        assert d <= 0.0
    elif c > 1e-6:
        assert d >= 0.0
    # never farther than the centre plus the largest semi-axis, never deeper than the
    # smallest semi-axis
    assert d <= float(np.linalg.norm(r)) + 1e-9 * max(1.0, float(np.linalg.norm(r)))
    assert d >= -float(s.min()) * (1 + 1e-9)


@FUZZ
@given(geometry, vel, st.sampled_from(["global"]))
def test_grazing_direction_is_a_unit_vector_or_a_documented_error(rs, v, method):
    r, s = rs
    try:
        u = guidance.grazing_direction(r, v, s, method=method)
    except ValueError as exc:
        assert _not_outside(r, s) or _zero(v), f"unexpected ValueError: {exc}"
        return
    _unit_finite(u)


@SLOW_FUZZ
@given(geometry, vel, st.floats(1e-3, 500.0), vel)
def test_grazing_direction_at_speed_is_finite(rs, v_target, speed, nominal):
    r, s = rs
    try:
        res = guidance.grazing_direction_at_speed(r, v_target, speed, s, nominal)
    except ValueError as exc:
        assert _not_outside(r, s) or _zero(nominal), f"unexpected ValueError: {exc}"
        return
    _unit_finite(res.direction)
    assert res.reason in ("grazing", "never_conflicts", "always_conflicts")
    assert res.exists == (res.reason == "grazing")


@st.composite
def encounter(draw):
    """Own state and 0-4 targets, with degenerate placements mixed in."""
    p = draw(vec)
    speed = draw(st.one_of(st.sampled_from([1e-3, 1.0, 60.0, 500.0]), st.floats(1e-3, 500.0)))
    nominal = draw(vel)
    n = draw(st.integers(0, 4))
    P, VT, S = [], [], []
    for _ in range(n):
        kind = draw(st.sampled_from(["free", "free", "at_own", "on_surface", "escort", "same"]))
        s = draw(axes)
        if kind == "at_own":
            P.append(p.copy())
        elif kind == "on_surface":
            d = draw(vec)
            k = float(np.linalg.norm(d / s))
            d = np.array([s[0], 0.0, 0.0]) if k == 0 else d / k
            P.append(p - d)
        elif kind == "same" and P:
            P.append(P[-1].copy())
            s = S[-1].copy()
        else:
            P.append(draw(vec))
        if kind == "escort" and not _zero(nominal):
            VT.append(speed * nominal / np.linalg.norm(nominal))  # flies with the own UAV
        else:
            VT.append(draw(vel))
        S.append(s)
    return (
        p,
        speed,
        nominal,
        np.array(P).reshape(-1, 3),
        np.array(VT).reshape(-1, 3),
        np.array(S).reshape(-1, 3),
    )


@SLOW_FUZZ
@given(
    encounter(),
    st.sampled_from(["exact", "paper"]),
    look,
    st.floats(1.0, 3.0),
    st.one_of(st.none(), vel),
    st.integers(0, 2**32 - 1),
)
def test_resolve_never_gives_nan(enc, mode, look_ahead, margin, current, seed):
    p, speed, nominal, P, VT, S = enc
    try:
        dec = guidance.resolve(
            p, speed, nominal, P, VT, S, mode=mode, look_ahead_s=look_ahead,
            margin=margin, current=current, seed=seed,
        )  # fmt: skip
    except ValueError as exc:
        assert _zero(nominal) or _zero(current), f"unexpected ValueError: {exc}"
        return
    _unit_finite(dec.direction)
    assert math.isfinite(dec.turn_rad) and 0.0 <= dec.turn_rad <= math.pi + 1e-12
    assert dec.status in ("clear", "avoiding", "recovering", "infeasible")
    assert dec.t_entry_s.shape == (P.shape[0],)
    assert not np.isinf(dec.t_entry_s[~np.isnan(dec.t_entry_s)]).any() or dec.inside


@pytest.mark.parametrize("mode", ["exact", "paper"])
def test_resolve_degenerate_cases(mode):
    """Hand-picked degenerate geometries: each gives a finite unit direction."""
    s = np.array([[300.0, 300.0, 150.0]])
    cases = [
        # own UAV at the target's centre
        (np.zeros(3), 60.0, [1, 0, 0], [[0, 0, 0]], [[0, 0, 0]], s),
        # target flying with the own UAV, just ahead
        (np.zeros(3), 60.0, [1, 0, 0], [[400, 0, 0]], [[60, 0, 0]], s),
        # target faster, overtaking from behind
        (np.zeros(3), 60.0, [1, 0, 0], [[-1000, 0, 0]], [[120, 0, 0]], s),
        # exactly on the surface, heading in
        (np.zeros(3), 60.0, [1, 0, 0], [[300, 0, 0]], [[0, 0, 0]], s),
        # two coinciding targets head-on
        (np.zeros(3), 60.0, [1, 0, 0], [[3000, 0, 0]] * 2, [[-40, 0, 0]] * 2, np.repeat(s, 2, 0)),
        # a needle and a pancake
        (np.zeros(3), 60.0, [1, 0, 0], [[3000, 0, 0], [3000, 1, 0]], [[-40, 0, 0], [0, 0, 0]],
         [[1e5, 1e-3, 1e-3], [1e-3, 1e5, 1e5]]),
        # nominal straight up, target straight above
        (np.zeros(3), 60.0, [0, 0, 1], [[0, 0, 3000]], [[0, 0, -30]], s),
    ]  # fmt: skip
    for p, V, n, P, VT, S in cases:
        dec = guidance.resolve(p, V, n, P, VT, S, mode=mode, look_ahead_s=120.0, margin=1.05)
        _unit_finite(dec.direction)
        assert math.isfinite(dec.turn_rad)


def test_grazing_at_speed_with_a_subnormal_nominal():
    """Found by test_grazing_direction_at_speed_is_finite."""
    r = np.array([0.0, 0.001, 0.0])
    s = np.array([0.001, 0.001, 0.001])
    nominal = np.array([0.0, 1e-12, 2.2250738585e-313])
    res = guidance.grazing_direction_at_speed(r, np.zeros(3), 1.0, s, nominal)
    _unit_finite(res.direction)


# Failures the property tests found with COSIM_FUZZ_RANDOM=1, fixed in guidance/ and
# kept as regression examples.
NEEDLE = np.array([1e5, 1e-3, 1e-3])  # a needle: aspect ratio 1e8


@pytest.mark.parametrize(
    ("r", "v"),
    [
        ([99936.0, 0.001, 0.001], [0.0, 1e-12, -1e-12]),
        ([99931.0, 0.001, 0.001], [0.0, 0.0, 1e-12]),
        ([34398.0, 0.001, 0.001], [0.0, 0.0, 1e-12]),
    ],
)
def test_grazing_direction_near_a_needle_tip(r, v):
    _unit_finite(guidance.grazing_direction(np.array(r), np.array(v), NEEDLE))


@pytest.mark.parametrize("which", ["resolve", "grazing_direction_at_speed"])
def test_tiny_nominal_gives_a_unit_direction(which):
    if which == "resolve":
        nominal = np.array([0.0, 0.0, 1.507563026687759e-161])
        u = guidance.resolve(np.zeros(3), 1e-3, nominal, np.zeros((0, 3)), np.zeros((0, 3)),
                             np.zeros((0, 3))).direction  # fmt: skip
    else:
        nominal = np.array([0.0, 0.0, 5.123334100972478e-162])
        u = guidance.grazing_direction_at_speed(
            np.array([0.0, 0.0, 1.0]), np.array([0.0, 2.0, 0.0]), 1.0, np.full(3, 1e-3), nominal
        ).direction
    _unit_finite(u)
