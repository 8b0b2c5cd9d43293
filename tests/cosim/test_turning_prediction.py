"""guidance.prediction: turning in runs (the data link's turn-rate estimate, guidance and
the plant-verified fly-ahead along the arcs), and the resolvability verdict and
predicted_conflict_s against a manoeuvring target's true track."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim import traffic
from cosim.errors import InputError
from cosim.kernel.track import install, plant_flight
from cosim.log.reader import read_log
from cosim.lookahead.resolvability import assess, assess_targets, manoeuvre_known
from cosim.master import DataLink
from cosim.run import run_scenario
from cosim.scenario import parse_scenario, predicted_entries
from cosim.traffic import TRUE_TRACK_S, true_positions
from guidance.prediction import predict
from plant.constants import MAX_MANOEUVRES
from plant.model import Manoeuvre, TargetMotion

# A head-on target passing 30 m outside its 300 m region turns towards the own track
# late (TURN_AT, a few seconds before the closest approach, about 30 s).
LATE = """
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
  tau_phi_s: 0.5
  tau_theta_s: 0.5
  bank_limit_deg: 30
  pitch_limit_deg: 10
targets:
  - name: turner
    position_m: [3000, 330, 1000]
    velocity_mps: [-40, 0, 0]
    semi_axes_m: [300, 300, 150]
    manoeuvres: [{at_s: TURN_AT, turn_rate_dps: RATE}]
guidance: {mode: exact, rate_hz: 10, look_ahead_s: 60, margin: 1.0}
simulation: {step_s: 0.01, duration_s: 50}
"""


def _late(turn_at=24, rate=6, **overrides):
    text = LATE.replace("TURN_AT", str(turn_at)).replace("RATE", str(rate))
    return parse_scenario(text, overrides=overrides or None)


def test_the_key_defaults_to_constant_velocity_and_is_checked():
    assert _late().prediction == "constant_velocity"
    assert _late(**{"guidance.prediction": "turning"}).prediction == "turning"
    with pytest.raises(InputError, match=r"guidance.prediction") as err:
        _late(**{"guidance.prediction": "arc"})
    assert "turning" in str(err.value) and "constant_velocity" in str(err.value)


def test_a_controller_fmu_cannot_take_the_turning_prediction():
    text = LATE.replace("TURN_AT", "24").replace("RATE", "6")
    text = text.replace("margin: 1.0}", "margin: 1.0, prediction: turning}")
    text += "controller: {fmu: ctrl.fmu}\nplant: {targets: builtin}\n"
    with pytest.raises(InputError, match=r"guidance.prediction: turning is the built-in"):
        parse_scenario(text.replace("plant: {targets: builtin}\n", ""))


@pytest.mark.parametrize("link", [{}, {"datalink.rate_hz": 5.0, "datalink.latency_s": 0.3}])
def test_the_link_estimates_a_constant_turn_exactly(link):
    scn = _late(**{"guidance.prediction": "turning", **link})
    dl = DataLink(scn)
    w = math.radians(6.0)
    own = np.zeros(10)
    for k in range(0, 200):
        t = scn.time(k)
        p, v = predict([3000, 330, 1000], [-40, 0, 0], t, w)
        dl.update(k, t, own, np.concatenate([p, v])[None, :].copy())
    assert dl.turn_estimates[0] == pytest.approx(w, rel=1e-9)
    # dead-reckoned along the arc: the state at the current time, not the report's
    t = scn.time(199)
    p, v = predict([3000, 330, 1000], [-40, 0, 0], t, w)
    np.testing.assert_allclose(dl.out[0, :3], p, atol=1e-6)
    np.testing.assert_allclose(dl.out[0, 3:], v, atol=1e-9)
    assert DataLink(_late(**link)).turn_estimates is None  # constant velocity: no estimate


@pytest.mark.parametrize("verify", ["off", "plant"])
def test_the_turning_prediction_keeps_out_where_constant_velocity_intrudes(verify):
    cv = run_scenario(_late(**{"guidance.verify": verify}), log=False)
    turning = run_scenario(
        _late(**{"guidance.verify": verify, "guidance.prediction": "turning"}), log=False
    )
    (a,), (b,) = cv.targets, turning.targets
    if verify == "off":
        assert a.intruded  # re-planning on straight-line predictions comes too late
    assert not b.intruded
    assert b.min_miss_distance_m >= a.min_miss_distance_m
    assert b.resolvable


def test_turning_prediction_leaves_a_straight_target_run_as_it_was(tmp_path):
    text = LATE.replace("    manoeuvres: [{at_s: TURN_AT, turn_rate_dps: RATE}]\n", "")
    a = run_scenario(parse_scenario(text), log_dir=tmp_path / "a")
    b = run_scenario(
        parse_scenario(text, overrides={"guidance.prediction": "turning"}), log_dir=tmp_path / "b"
    )
    la, lb = read_log(a.log), read_log(b.log)
    assert la.own.keys() == lb.own.keys()
    for key in la.own:
        assert np.array_equal(la.own[key], lb.own[key]), key


def _random_motions(seed: int, count: int):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        n = int(rng.integers(1, MAX_MANOEUVRES + 1))
        at = np.sort(rng.uniform(0.0, 60.0, n))
        at[: n // 2] = np.round(at[: n // 2] / TRUE_TRACK_S) * TRUE_TRACK_S  # on the grid
        ms = tuple(Manoeuvre(float(a), *map(float, rng.normal(0.0, (0.05, 3.0, 0.5)))) for a in at)
        start = float(rng.choice([0.0, 2.5, 1e-3]))
        yield rng.normal(0.0, 3000.0, 3), rng.normal(0.0, 40.0, 3), ms, start


def test_a_true_track_flown_by_the_plant_fmu_has_the_python_models_bits():
    """The true track of a manoeuvring target comes from the built-in plant FMU flown in
    the kernel's loop (sub-steps of at most TRUE_TRACK_S, the own UAV inactive): the same
    doubles as plant.model.TargetMotion, the Python model, on random manoeuvres, half of
    them starting on a grid time."""
    for p0, v, ms, start in _random_motions(11, 40):
        n = 1200
        got = plant_flight(tuple(p0), tuple(v), ms, start, TRUE_TRACK_S, n)
        assert got is not None, "the kernel and the plant FMU are built in the tests"
        motion = TargetMotion(p0, v, ms, start_s=start, max_substep=TRUE_TRACK_S)
        want = motion.fly_grid(start + np.arange(n + 1) * TRUE_TRACK_S, TRUE_TRACK_S)
        assert np.array_equal(got, want)


def test_true_positions_without_the_kernel_are_the_same(monkeypatch):
    """Without the plant's flight (no kernel library) the true track is TargetMotion's
    flight: the same arrays."""
    flown = []
    fly_grid = TargetMotion.fly_grid

    def counted(motion, *args):
        flown.append(1)
        return fly_grid(motion, *args)

    assert install(), "the kernel is built in the tests"
    for p0, v, ms, start in _random_motions(12, 4):
        key = ("motion", tuple(p0.tolist()), tuple(v.tolist()), ms)
        with_kernel = traffic._sampled_track.__wrapped__(key, start, 90.0)
        monkeypatch.setattr(traffic, "_PLANT_FLIGHT", None)
        monkeypatch.setattr(TargetMotion, "fly_grid", counted)
        python = traffic._sampled_track.__wrapped__(key, start, 90.0)
        monkeypatch.undo()
        for a, b in zip(with_kernel, python, strict=True):
            assert np.array_equal(a, b)
    assert len(flown) == 4


def test_true_positions_are_the_plants_targets(tmp_path):
    scn = _late()
    res = run_scenario(scn, log_dir=tmp_path)
    log = read_log(res.log)
    got = true_positions(scn, 0, log.t)
    np.testing.assert_allclose(got, log.target_pos[:, 0], rtol=0, atol=1e-6)


def test_the_verdict_and_the_predicted_conflict_follow_the_true_track():
    scn = _late(turn_at=24, rate=12)
    # at its initial velocity the target passes outside its region: no predicted conflict,
    # resolvable; along its true track the own straight path enters it, too late to escape
    (a,) = assess_targets(scn, 1.0)
    assert a.straight_resolvable is True
    assert not a.resolvable and a.reason == "late-detection"
    assert a.escape_rho < 1.1
    ((j, t_known),) = manoeuvre_known(scn, 0)
    assert j == 0 and t_known == pytest.approx(24.1, abs=1e-9)  # 2nd report, 10 Hz guidance
    assert a.judged_from_s == t_known
    (t_entry,) = predicted_entries(scn)
    assert 24.0 < t_entry < 32.0
    assess_all = assess(scn, 1.0)
    assert assess_all.straight_resolvable is True and not assess_all.resolvable
    # the straight flight of the same target: no conflict, and no second verdict
    straight = parse_scenario(
        LATE.replace("    manoeuvres: [{at_s: TURN_AT, turn_rate_dps: RATE}]\n", "")
    )
    (s,) = assess_targets(straight, 1.0)
    assert s.resolvable and s.straight_resolvable is None
    assert np.isnan(predicted_entries(straight)[0])


def test_the_summary_warns_when_a_manoeuvre_changes_the_verdict():
    res = run_scenario(_late(turn_at=24, rate=12), log=False)
    (tr,) = res.targets
    assert tr.resolvable is False
    assert tr.predicted_conflict_s is not None
    (w,) = [w for w in res.warnings if "manoeuvres change the resolvability verdict" in w]
    assert "'turner'" in w and "resolvable at its initial velocity" in w
    assert "unresolvable along its true track" in w
    quiet = run_scenario(_late(turn_at=24, rate=3), log=False)
    assert not [w for w in quiet.warnings if "resolvability verdict" in w]
