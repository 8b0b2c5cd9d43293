"""Surveillance uncertainty (issue 26): report errors, the estimator, inflated regions."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

from cosim.errors import InputError
from cosim.estimation import STAY, TURN_RATE, TargetFilter
from cosim.log.reader import read_log
from cosim.master import DataLink
from cosim.run import run_scenario
from cosim.scenario import parse_scenario
from cosim.surveillance import PRESETS, ErrorSource, ReportErrors
from guidance.distance import miss_distance
from guidance.prediction import process_noise, transition

BASE = """\
name: surv
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 40, 1000]
    velocity_mps: [-30, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {{step_s: 0.05, duration_s: {duration}}}
guidance: {{mode: exact, rate_hz: 10, look_ahead_s: 60, margin: 1.1{guidance}}}
{datalink}
seed: {seed}
"""


def scenario(datalink: str = "", guidance: str = "", seed: int = 3, duration: float = 60):
    return parse_scenario(
        BASE.format(datalink=datalink, guidance=guidance, seed=seed, duration=duration)
    )


# -- configuration ------------------------------------------------------------------


def test_adsb_preset_gives_its_rate_latency_and_errors():
    scn = scenario("datalink: {preset: adsb}")
    assert scn.datalink_rate_hz == 1.0 and scn.datalink_latency_s == 0.5
    assert scn.datalink_every == 20 and scn.latency_steps == 10
    (err,) = scn.report_errors
    assert err == PRESETS["adsb"][2]
    assert (err.sigma_h_m, err.sigma_v_m, err.sigma_vel_h_mps) == (37.5, 30.48, 1.25)
    assert scn.noisy_link and scn.estimator == "off" and scn.inflation is None


def test_keys_given_win_over_the_preset_and_a_target_over_the_link():
    text = BASE.format(
        datalink="datalink: {preset: adsb, rate_hz: 2, errors: {p_miss: 0.2}, error_scale: 2}",
        guidance="",
        seed=1,
        duration=10,
    ).replace(
        "semi_axes_m: [300, 300, 150]",
        "semi_axes_m: [300, 300, 150]\n    report_errors: {sigma_v_m: 5}",
    )
    scn = parse_scenario(text)
    assert scn.datalink_rate_hz == 2.0 and scn.datalink_latency_s == 0.5
    (err,) = scn.report_errors
    assert err.p_miss == 0.2  # not scaled: a probability
    assert err.sigma_h_m == 75.0 and err.sigma_v_m == 10.0 and err.sigma_vel_h_mps == 2.5


def test_noise_free_is_todays_link():
    assert not scenario("datalink: {preset: noise_free}").noisy_link
    assert not scenario("datalink: {preset: adsb, error_scale: 0}").noisy_link
    assert not scenario().noisy_link


@pytest.mark.parametrize(
    ("datalink", "key"),
    [
        ("datalink: {errors: {sigma_h_m: -1}}", "datalink.errors.sigma_h_m"),
        ("datalink: {errors: {sigma_vel_v_mps: -0.1}}", "datalink.errors.sigma_vel_v_mps"),
        ("datalink: {errors: {p_miss: 1.01}}", "datalink.errors.p_miss"),
        ("datalink: {errors: {p_miss: -0.5}}", "datalink.errors.p_miss"),
        ("datalink: {errors: {correlation_s: -3}}", "datalink.errors.correlation_s"),
        ("datalink: {preset: radar}", "datalink.preset"),
        ("datalink: {estimator: ukf}", "datalink.estimator"),
        ("datalink: {error_scale: -1}", "datalink.error_scale"),
    ],
)
def test_bad_configuration_is_one_error_naming_the_key(datalink, key):
    with pytest.raises(InputError) as info:
        scenario(datalink)
    msg = str(info.value)
    assert key in msg and "problems" not in msg, msg


def test_inflation_needs_the_built_in_controller():
    text = BASE.format(
        datalink="datalink: {preset: adsb}\ncontroller: {fmu: c.fmu}",
        guidance=", inflation: on",
        seed=1,
        duration=10,
    )
    with pytest.raises(InputError, match=r"guidance\.inflation"):
        parse_scenario(text)


def test_report_errors_refuse_bad_values_directly():
    with pytest.raises(ValueError, match="sigma_h_m"):
        ReportErrors(sigma_h_m=-1.0)
    with pytest.raises(ValueError, match="p_miss"):
        ReportErrors(p_miss=2.0)


# -- the error source -----------------------------------------------------------------


def test_errors_have_their_sigmas_and_misses_their_probability():
    err = ReportErrors(37.5, 30.0, 1.25, 0.5, p_miss=0.2)
    src = ErrorSource((err,) * 3, 1.0, seed=11)
    n = 4000
    draws = [src.draw() for _ in range(n)]
    e = np.array([d[0] for d in draws])  # (n, 3, 6)
    missed = np.array([d[1] for d in draws])
    sd = e.reshape(-1, 6).std(axis=0)
    # the sample sd of 12,000 normal draws is within 3 % of sigma (more than 4 sigma)
    assert np.allclose(sd, err.sigmas, rtol=0.03)
    lo, hi = stats.binom.interval(0.999, missed.size, 0.2)
    assert lo <= missed.sum() <= hi


def test_gauss_markov_errors_are_correlated_at_their_time_constant():
    tau, period = 5.0, 1.0
    src = ErrorSource((ReportErrors(sigma_h_m=10.0, correlation_s=tau),), period, seed=2)
    x = np.array([src.draw()[0][0, 0] for _ in range(20000)])
    rho = np.corrcoef(x[:-1], x[1:])[0, 1]
    assert rho == pytest.approx(math.exp(-period / tau), abs=0.02)
    assert x.std() == pytest.approx(10.0, rel=0.05)  # stationary at the sigma given


def test_same_seed_same_errors_other_seed_others():
    err = (PRESETS["adsb"][2],)
    a = [ErrorSource(err, 1.0, 5).draw()[0] for _ in range(1)]
    b = [ErrorSource(err, 1.0, 5).draw()[0] for _ in range(1)]
    c = [ErrorSource(err, 1.0, 6).draw()[0] for _ in range(1)]
    assert np.array_equal(a[0], b[0]) and not np.array_equal(a[0], c[0])


# -- the estimator's consistency (normalised estimation error squared) ----------------


def _nees_runs(model: str, runs: int, seconds: int):
    """NEES of the data link's estimates on ``runs`` seeded targets whose truth follows
    the estimator's own model (a white-noise acceleration of the filter's intensities;
    for the IMM also its modes, switched at each report with its probabilities), sampled
    by the ADS-B-like link (1 Hz, 0.5 s latency) and checked at each delivery."""
    nees = np.zeros((runs, seconds))
    rates = (0.0,) if model == "kalman" else (0.0, TURN_RATE, -TURN_RATE)
    for r in range(runs):
        scn = scenario(
            f"datalink: {{preset: adsb, estimator: {model}}}", seed=r, duration=seconds + 1
        )
        link = DataLink(scn)
        rng = np.random.default_rng(10_000 + r)
        h = scn.step_s
        x = np.r_[rng.uniform(-3000, 3000, 3), rng.uniform(-40, 40, 2), rng.uniform(-3, 3)]
        L = np.linalg.cholesky(process_noise(h, *scn.estimator_noise))
        own = np.zeros(10)
        j, mode = 0, 0
        for k in range(scn.n_steps):
            link.update(k, scn.time(k), own, x[None, :])
            if link.delivered_k == k and j < seconds:
                d = link.out[0] - x
                nees[r, j] = d @ np.linalg.solve(link.cov[0], d)
                j += 1
            if k % scn.datalink_every == 0 and len(rates) > 1 and rng.random() < 1 - STAY:
                mode = (mode + 1 + int(rng.random() * 2)) % 3  # one of the other two
            x = transition(h, rates[mode]) @ x + L @ rng.standard_normal(6)
        assert j == seconds
    return nees


def test_kalman_estimator_is_consistent_on_100_seeded_runs():
    runs, seconds = 100, 60
    nees = _nees_runs("kalman", runs, seconds)
    lo, hi = stats.chi2.ppf([0.025, 0.975], 6 * runs) / runs
    mean = nees.mean(axis=0)  # the average over the runs at each report
    inside = np.mean((mean >= lo) & (mean <= hi))
    assert inside >= 0.9, (inside, mean.round(2))  # 95 % expected
    # and over every report of every run
    lo_all, hi_all = stats.chi2.ppf([0.025, 0.975], 6 * runs * seconds) / (runs * seconds)
    assert lo_all <= nees.mean() <= hi_all, nees.mean()


@pytest.mark.slow
def test_imm_estimator_is_consistent_on_100_seeded_runs():
    """The IMM is consistent only approximately (its mixture is not Gaussian): measured
    on main of issue 26, 90 % of the reports inside the 95 % bounds, mean NEES 5.7."""
    runs, seconds = 100, 30
    nees = _nees_runs("imm", runs, seconds)
    lo, hi = stats.chi2.ppf([0.025, 0.975], 6 * runs) / runs
    mean = nees.mean(axis=0)
    inside = np.mean((mean >= lo) & (mean <= hi))
    assert inside >= 0.8, (inside, mean.round(2))
    assert lo <= nees[:, 3:].mean() <= hi, nees.mean()  # after the first reports


def test_a_filter_that_ignores_the_report_errors_is_caught():
    """The NEES test can fail: a filter told the reports are 10x better is overconfident."""
    scn = scenario("datalink: {preset: adsb}", seed=0)
    err = scn.report_errors[0]
    f = TargetFilter("kalman", err.covariance / 100.0)
    src = ErrorSource((err,), 1.0, 0)
    x = np.array([0.0, 0.0, 1000.0, 30.0, 0.0, 0.0])
    nees = []
    for k in range(60):
        f.update(float(k), x + src.draw()[0][0])
        est = f.estimate(float(k))
        d = np.r_[est.position, est.velocity] - x
        nees.append(d @ np.linalg.solve(est.covariance, d))
        x = transition(1.0) @ x
    assert np.mean(nees) > stats.chi2.ppf(0.999, 6 * 60) / 60


# -- runs -----------------------------------------------------------------------------


def test_missed_reports_keep_a_target_unknown(tmp_path):
    scn = scenario("datalink: {errors: {p_miss: 1}}", duration=5)
    res = run_scenario(scn, log_dir=tmp_path)
    log = read_log(res.log)
    assert not log.targets["ahead"]["known"].any()
    assert {g["status"] for g in log.guidance} == {"blind"}


def test_inflated_regions_are_logged_and_the_miss_is_to_the_true_region(tmp_path):
    scn = scenario("datalink: {preset: adsb, estimator: imm}", guidance=", inflation: on")
    res = run_scenario(scn, log_dir=tmp_path / "a")
    log = read_log(res.log)
    est = log.estimates["ahead"]
    known = est["known"]
    assert known.sum() > 100
    # the region guidance avoided grew by the uncertainty, never below the true one
    assert np.all(est["a_m"][known] > 300.0) and np.all(est["c_m"][known] > 150.0)
    assert np.all(est["cov_x_x"][known] > 0)
    # the estimate is close to the truth at the same times (within 5 sigma)
    i = np.searchsorted(log.t, est["t"][known])
    err = est["x"][known] - log.targets["ahead"]["x"][i]
    assert np.all(np.abs(err) < 5 * np.sqrt(est["cov_x_x"][known]))
    # the miss distance logged and summarised is to the true region
    own = log.own_pos
    tg = log.target_pos[:, 0]
    true_miss = miss_distance(own, tg, np.array([300.0, 300.0, 150.0]))
    assert np.allclose(log.targets["ahead"]["miss_distance_m"], true_miss)
    assert res.targets[0].min_miss_distance_m == pytest.approx(float(np.min(true_miss)))
    # a legal ROS 2 schema: mcap-ros2-support's parser takes it and decodes every message
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    factory, n = DecoderFactory(), 0
    with open(res.log, "rb") as fh:
        for schema, _, msg in make_reader(fh).iter_messages(topics=["/estimates/ahead"]):
            decoded = factory.decoder_for("cdr", schema)(msg.data)
            assert decoded.a_m == pytest.approx(est["a_m"][n]) and decoded.known == est["known"][n]
            n += 1
    assert n == len(est["t"])
    # without inflation the same estimates leave the region at its true size
    plain = read_log(
        run_scenario(
            scenario("datalink: {preset: adsb, estimator: imm}"), log_dir=tmp_path / "b"
        ).log
    )
    assert np.all(plain.estimates["ahead"]["a_m"] == 300.0)


def test_a_noise_free_link_logs_no_estimates_and_flies_as_before(tmp_path):
    a = run_scenario(scenario("datalink: {rate_hz: 1, latency_s: 0.5}"), log_dir=tmp_path / "a")
    b = run_scenario(scenario("datalink: {preset: adsb, error_scale: 0}"), log_dir=tmp_path / "b")
    la, lb = read_log(a.log), read_log(b.log)
    assert la.estimates == {} and lb.estimates == {}
    assert np.array_equal(la.own_pos, lb.own_pos)


def test_scene_shows_the_estimated_and_inflated_regions(tmp_path):
    from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate

    from cosim.log.scene import SceneBuilder
    from cosim.observers import RunContext
    from guidance.prediction import TargetPicture

    scn = scenario("datalink: {preset: adsb, estimator: kalman}", guidance=", inflation: on")
    axes = np.array([[300.0, 300.0, 150.0]])
    ctx = RunContext(scn, None, 1.1, ("ahead",), axes, np.array([np.nan]), {})
    pic = TargetPicture(
        2.0,
        np.array([[2900.0, 60.0, 1001.0, -29.0, 0.5, 0.0]]),
        np.zeros((1, 6, 6)),
        np.zeros(1),
        np.array([True]),
        np.array([[360.0, 360.0, 190.0]]),
    )
    args = (2.0, np.zeros(10), np.zeros((1, 6)), np.array([True]), np.array([False]), (1, 0, 0))
    fast, ref = SceneBuilder(ctx), SceneBuilder(ctx)
    scene, _ = fast.encode(*args, estimate=pic)
    obj, _ = ref.update(*args, estimate=pic)
    assert scene == obj.encode()  # the fast path gives the SDK's bytes
    ent = [e for e in SceneUpdate.FromString(scene).entities if e.id == "estimate/ahead"]
    (est,) = ent
    true_size, grown = est.spheres
    assert est.spheres[0].pose.position.x == 2900.0
    assert (true_size.size.x, true_size.size.z) == (600.0, 300.0)
    assert grown.size.x == pytest.approx(2 * 360.0 * 1.1) and grown.size.z == pytest.approx(418.0)
    # an unknown target, or no picture, shows no estimate
    pic_unknown = TargetPicture(2.0, pic.states, None, pic.turn_rates, np.array([False]), axes)
    for p in (None, pic_unknown):
        scene, _ = SceneBuilder(ctx).encode(*args, estimate=p)
        assert not any(e.id.startswith("estimate/") for e in SceneUpdate.FromString(scene).entities)
