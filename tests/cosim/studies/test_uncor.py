"""The MIT LL uncorrelated encounter model: the parameter file's reader, the sampler
(marginals, resample rates), the intruder kinematics and the importance-sampled pairing."""

from __future__ import annotations

import math
import pathlib

import numpy as np
import pytest
from scipy import integrate, stats

from cosim.errors import InputError
from cosim.scenario import parse_scenario
from cosim.studies.bayesnet import read_model
from cosim.studies.uncor import (
    FPM_MPS,
    FT_M,
    KT_MPS,
    IntruderTrack,
    UncorConfig,
    generate_uncor,
    generate_uncor_many,
    manoeuvre_list,
    mean_relative_speed,
    model_path,
    pair,
    piecewise_density,
    sample_intruder,
    track_positions,
    uncor_model,
)

MODEL = uncor_model()
LINES = pathlib.Path(model_path()).read_text(encoding="ascii").splitlines()


# --------------------------------------------------------------------------- the file


def test_packaged_file_license_and_statement_are_present():
    here = pathlib.Path(model_path()).parent
    assert "BSD 2-Clause" in (here / "LICENSE").read_text()
    assert "DISTRIBUTION STATEMENT A" in (here / "MODEL-README.md").read_text()
    assert (here / "SOURCE").read_text().strip()


def test_reader_structure():
    m = MODEL
    assert m.labels == ("G", "A", "L", "v", "\\dot v", "\\dot h", "\\dot \\psi")
    assert m.initial.bins == (4, 4, 4, 8, 5, 7, 7)
    assert m.transition.bins == (4, 4, 4, 8, 5, 7, 7, 5, 7, 7)
    assert m.temporal == ((4, 7), (5, 8), (6, 9))
    # the initial graph is the full upper triangle: variable j has parents 0..j-1
    assert all(m.initial.parents[j] == tuple(range(j)) for j in range(7))
    assert m.transition.parents[7] == (2, 3, 4, 5, 6)  # v-dot(t+1): L, v, and the rates
    assert m.transition.parents[8] == (1, 2, 4, 5, 6)  # h-dot(t+1): A, L, and the rates
    assert m.transition.parents[9] == (2, 3, 4, 6)  # psi-dot(t+1)
    for j in range(7):
        q = math.prod(m.initial.bins[p] for p in m.initial.parents[j])
        assert m.initial.counts[j].shape == (m.initial.bins[j], q)
    # every initial table counts the same observations (the network is one data set)
    totals = {float(c.sum()) for c in m.initial.counts}
    assert len(totals) == 1
    # the sum over a child's bins equals the parents' joint counts: check v's against L's
    nL = m.initial.counts[2]  # (4 L bins, 16 = G x A)
    nv = m.initial.counts[3]  # (8 v bins, 64 = G x A x L, G fastest)
    per_config = nv.sum(axis=0).reshape((4, 4, 4), order="F")  # [g, a, l]
    assert np.array_equal(per_config.transpose(2, 0, 1).reshape(4, 16, order="F"), nL)
    assert m.boundaries[0] is None and m.boundaries[1] is None
    assert list(m.boundaries[2]) == [500, 1200, 3000, 5000, 12500]
    assert m.zero_bins == (None, None, None, None, 2, 3, 3)
    assert m.resample_rates[6] == pytest.approx(0.0771499)


def _write(tmp_path, lines, name="bad.txt"):
    p = tmp_path / name
    p.write_text("\n".join(lines) + "\n", encoding="ascii")
    return p


def _line_of(header: str) -> int:
    return LINES.index(header)


@pytest.mark.parametrize(
    ("edit", "expect"),
    [
        (lambda L: [x for x in L if x.strip() != "# resample_rates"][:-1], "missing section"),
        (lambda L: [*L, "# extras", "1"], "unknown section '# extras'"),
        (lambda L: _set(L, _line_of("# G_initial") + 2, "0 0 1 1 1 1"), "line 5: G_initial"),
        (lambda L: _set(L, _line_of("# G_initial") + 1, "1 1 1 1 1 1 1"), "own parent"),
        (lambda L: _set(L, _line_of("# r_initial") + 1, "4 4 4 8 5 7"), "line 12: r_initial"),
        (lambda L: _set(L, 13, L[13].replace(" 5365919 ", " 5x3 ", 1)), "line 14: N_initial"),
        (lambda L: _set(L, 13, L[13] + " 7"), "line 14: N_initial: 146517 counts"),
        (lambda L: _set(L, 30, L[30].rsplit(" ", 3)[0]), "line 31: N_transition"),
        (lambda L: _set(L, 35, "0 30 60 90 80 140 165 250 300"), "line 36: boundaries of 'v'"),
        (lambda L: _set(L, 34, "500 1200 3000"), "line 35: boundaries of 'L': 3 edges"),
        (lambda L: _set(L, 40, "0 0 0 0.01 0.01 1.5 0.07"), "line 41: resample_rates"),
        (lambda L: _set(L, 1, '"G", "A", L, "v", "\\dot v", "\\dot h", "\\dot \\psi"'), "quoted"),
        (lambda L: _cycle(L), "cycle"),
    ],
)
def test_reader_errors_name_file_and_line(tmp_path, edit, expect):
    path = _write(tmp_path, edit(list(LINES)))
    with pytest.raises(InputError) as err:
        read_model(path)
    assert str(path) in str(err.value)
    assert expect in str(err.value)


def _set(lines, k, text):
    lines[k] = text
    return lines


def _cycle(lines):
    k = _line_of("# G_initial") + 7  # the last row: make psi-dot a parent of G
    lines[k] = "1 0 0 0 0 0 0"
    return lines


def test_reader_missing_file(tmp_path):
    with pytest.raises(InputError, match="no such encounter-model file"):
        read_model(tmp_path / "nope.txt")


# --------------------------------------------------------------------------- sampling


def _independent_marginal(m, i):
    """P(variable i) by explicit enumeration over its parents' joint (a second method)."""
    net = m.initial
    probs = []
    for j in range(len(net.labels)):
        t = net.counts[j]
        probs.append(t / t.sum(axis=0, keepdims=True).clip(min=1e-300))
    out = np.zeros(net.bins[i])
    # enumerate the ancestors of i (here all earlier variables)
    anc = list(range(i))
    for combo in np.ndindex(*[net.bins[a] for a in anc]):
        x = dict(zip(anc, combo, strict=True))
        p = 1.0
        for a in anc:
            col = 0
            stride = 1
            for q in net.parents[a]:
                col += stride * x[q]
                stride *= net.bins[q]
            p *= probs[a][x[a], col]
            if p == 0:
                break
        if p == 0:
            continue
        col = 0
        stride = 1
        for q in net.parents[i]:
            col += stride * x[q]
            stride *= net.bins[q]
        out += p * probs[i][:, col]
    return out


@pytest.mark.parametrize("i", [0, 1, 2, 3])
def test_exact_marginals_match_an_enumeration(i):
    assert np.allclose(MODEL.initial_marginals()[i], _independent_marginal(MODEL, i), atol=1e-12)


def test_100k_initial_samples_match_the_tables_chi_squared():
    rng = np.random.default_rng(20261223)
    bins = MODEL.sample_initial_bins(rng, 100_000)
    marg = MODEL.initial_marginals()
    for i, label in enumerate(MODEL.labels):
        obs = np.bincount(bins[:, i], minlength=MODEL.initial.bins[i]).astype(float)
        exp = marg[i] * bins.shape[0]
        assert obs[exp == 0].sum() == 0, label
        # pool bins expected below 5 counts into one (the test's validity condition)
        small = (exp < 5) & (exp > 0)
        o = np.append(obs[exp >= 5], obs[small].sum())
        e = np.append(exp[exp >= 5], exp[small].sum())
        keep = e > 0
        p = stats.chisquare(o[keep], e[keep]).pvalue
        assert p > 0.01, (label, p, o, e)


def test_values_within_bins_and_zero_bins():
    rng = np.random.default_rng(3)
    for i in range(2, 7):
        b = rng.integers(0, MODEL.initial.bins[i], 2000)
        x = MODEL.value_in_bin(rng, i, b)
        edges = MODEL.boundaries[i]
        zb = MODEL.zero_bins[i]
        inside = (x >= edges[b]) & (x <= edges[b + 1])
        assert np.all(inside)
        if zb is not None:
            assert np.all(x[b == zb] == 0.0) and np.all(x[b != zb] != 0.0)
    assert list(MODEL.value_in_bin(rng, 0, np.array([0, 3]))) == [1.0, 4.0]  # G: categories


def test_one_second_of_the_network_draws_as_searchsorted_on_the_counts():
    """`step_list` (bisect on cached rows of floats, the sampler's hot loop) against the
    plain statement: per variable in order, numpy.searchsorted("left") of its draw times
    the column total in the column of its parents' bins; the same bins and the same
    draws consumed, from random states of the network."""
    net, temporal = MODEL.transition, MODEL.temporal
    cdfs = [None if c is None else np.cumsum(c, axis=0).T for c in net.counts]
    rng = np.random.default_rng(5)
    k = len(MODEL.initial.labels)
    for _ in range(2000):
        bins = [int(rng.integers(0, MODEL.initial.bins[i])) for i in range(k)]
        state = rng.bit_generator.state
        got = MODEL.step_list(rng, bins)
        after = rng.random()
        rng.bit_generator.state = state
        x = np.array(bins + [0] * (len(net.labels) - k))
        u = rng.random(len(net.labels))
        for i in net.order:
            if cdfs[i] is None:
                continue
            j, stride = 0, 1
            for p in net.parents[i]:
                j += stride * int(x[p])
                stride *= net.bins[p]
            cdf = cdfs[i][j]
            if cdf[-1] <= 0:
                x[i] = x[next(a for a, b in temporal if b == i)]
                continue
            x[i] = min(int(np.searchsorted(cdf, u[i] * cdf[-1], side="left")), net.bins[i] - 1)
        want = list(bins)
        for a, b in temporal:
            want[a] = int(x[b])
        assert got == want
        assert rng.random() == after
    # step_bins is step_list on an array, with the same draws
    a, b = np.random.default_rng(9), np.random.default_rng(9)
    assert MODEL.step_bins(a, np.array(bins)).tolist() == MODEL.step_list(b, bins)


@pytest.mark.parametrize("block", [1, 7, 4000])
def test_uniforms_read_ahead_are_the_generators_own_draws(block):
    """Draws read ahead in blocks are the generator's single draws, in order, across
    block ends; once closed, the generator goes on as if drawn one at a time, its
    buffered 32-bit half included."""
    from cosim.studies.bayesnet import Uniforms

    one, ahead = np.random.default_rng(9), np.random.default_rng(9)
    for rng in (one, ahead):
        rng.integers(0, 10, dtype=np.uint32)  # leaves half a 64-bit output buffered
    assert one.bit_generator.state["has_uint32"] == 1
    want = [one.random() for _ in range(40)] + one.random(10).tolist() + [one.random()]
    u = Uniforms(ahead, block)
    got = [u.random() for _ in range(40)] + u.take(10) + [u.random()]
    u.close()
    assert got == want and u.taken == 51
    assert ahead.bit_generator.state == one.bit_generator.state
    assert (
        ahead.integers(0, 10, 5, dtype=np.uint32).tolist()
        == one.integers(0, 10, 5, dtype=np.uint32).tolist()
    )
    assert ahead.random(3).tolist() == one.random(3).tolist()


@pytest.mark.parametrize("kind", [np.random.MT19937, np.random.Philox, np.random.SFC64])
def test_uniforms_draw_other_generators_as_asked(kind):
    """A bit generator outside the PCG family (Philox advances in blocks of four
    outputs, MT19937 and SFC64 not at all) is not read ahead: the same draws, the same
    state after."""
    from cosim.studies.bayesnet import Uniforms

    one, ahead = np.random.Generator(kind(4)), np.random.Generator(kind(4))
    want = [one.random() for _ in range(30)] + one.random(10).tolist()
    u = Uniforms(ahead, 500)
    got = [u.random() for _ in range(30)] + u.take(10)
    u.close()
    assert not u.ahead and got == want
    assert ahead.random(5).tolist() == one.random(5).tolist()


def test_a_study_of_the_most_encounters_fits_the_case_limit():
    """100,000 encounters flown with and without guidance: 200,000 cases, one command."""
    from cosim.studies.encounters import MAX_ENCOUNTERS
    from cosim.studies.keys import MAX_CASES

    assert 2 * MAX_ENCOUNTERS <= MAX_CASES


def _bin_of(i, x):
    edges = MODEL.boundaries[i]
    return np.clip(np.searchsorted(edges, x, side="right") - 1, 0, edges.size - 2)


def test_rates_piecewise_constant_at_the_files_resample_rates():
    rng = np.random.default_rng(11)
    tracks = [sample_intruder(rng, 120.0) for _ in range(500)]
    dyn = [4, 5, 6]  # v-dot, h-dot, psi-dot
    stay = np.zeros(3)
    changed = np.zeros(3)
    for tr in tracks:
        s = tr.per_second
        assert s.shape == (120, 3)
        # the schedule holds each value from its breakpoint to the next (whole seconds)
        assert tr.at_s[0] == 0 and np.all(np.diff(tr.at_s) >= 1)
        assert np.all(tr.at_s == np.round(tr.at_s))
        idx = np.searchsorted(tr.at_s, np.arange(120), side="right") - 1
        assert np.allclose(tr.turn_rate_dps[idx], -s[:, 2])
        assert np.allclose(tr.vertical_rate_mps[idx], s[:, 1] * FPM_MPS)
        assert np.allclose(tr.accel_mps2[idx], s[:, 0] * KT_MPS)
        for k, i in enumerate(dyn):
            b = _bin_of(i, s[:, k])
            same = (b[1:] == b[:-1]) & (b[1:] != MODEL.zero_bins[i])
            stay[k] += same.sum()
            changed[k] += (same & (s[1:, k] != s[:-1, k])).sum()
    for k, i in enumerate(dyn):
        rate = MODEL.resample_rates[i]
        sd = math.sqrt(stay[k] * rate * (1 - rate))
        assert abs(changed[k] - rate * stay[k]) < 4 * sd + 1, (MODEL.labels[i], changed, stay)
    assert stay[2] > 3000  # enough turning seconds for the test to mean something


def test_manoeuvre_schedule_form():
    rng = np.random.default_rng(5)
    tr = sample_intruder(rng, 120.0)
    sched = manoeuvre_list(tr)
    assert sched[0]["at_s"] == 0.0
    assert set(sched[0]) == {"at_s", "turn_rate_dps", "vertical_rate_mps", "accel_mps2"}
    still = sample_intruder(rng, 120.0, manoeuvres=False)
    assert len(still.at_s) == 1


def test_layer_condition_and_speed_limits():
    rng = np.random.default_rng(9)
    for _ in range(40):
        tr = sample_intruder(rng, 60.0, layer=3, max_speed_mps=60.0)
        assert tr.bins[2] == 3 and 5000 <= tr.altitude_ft <= 12500
        speed = tr.speed_mps + np.concatenate([[0], np.cumsum(tr.per_second[:, 0] * KT_MPS)])
        assert speed.min() >= 10 * KT_MPS and speed.max() < 60.0


# --------------------------------------------------------------------------- kinematics


def test_track_positions_match_numerical_integration():
    tr = IntruderTrack(
        bins=(0,) * 7,
        altitude_ft=1000.0,
        speed_mps=50.0,
        at_s=np.array([0.0, 10.0, 25.0, 40.0]),
        turn_rate_dps=np.array([0.0, 3.0, -6.0, 0.0]),
        vertical_rate_mps=np.array([0.0, 2.0, -3.0, 0.0]),
        accel_mps2=np.array([0.5, 0.0, -0.3, 0.0]),
        per_second=np.zeros((60, 3)),
    )

    def rhs(t, y, k):
        th, u = y[3], y[4]
        return [
            u * math.cos(th),
            u * math.sin(th),
            tr.vertical_rate_mps[k],
            math.radians(tr.turn_rate_dps[k]),
            tr.accel_mps2[k],
        ]

    t = np.linspace(0, 60, 121)
    y = np.array([0, 0, 0, 0.3, 50.0])
    ref = np.zeros((t.size, 3))
    edges = [*tr.at_s.tolist(), 60.0]
    for k in range(4):  # one solve per segment: the reference sees no discontinuity
        sel = (t >= edges[k]) & ((t < edges[k + 1]) | (k == 3))
        sol = integrate.solve_ivp(
            rhs,
            (edges[k], edges[k + 1]),
            y,
            args=(k,),
            dense_output=True,
            rtol=1e-12,
            atol=1e-10,
        )
        ref[sel] = sol.sol(t[sel])[:3].T
        y = sol.y[:, -1]
    pos, vel = track_positions(tr, t, heading0=0.3)
    assert np.max(np.abs(pos - ref)) < 1e-6
    assert np.hypot(vel[-1, 0], vel[-1, 1]) == pytest.approx(y[4], abs=1e-9)


def test_mean_relative_speed_is_the_heading_average():
    for v1, v2, dz in [(60.0, 40.0, 0.0), (80.0, 80.0, 5.0), (100.0, 3.0, -8.0)]:
        avg, _ = integrate.quad(
            lambda d, v1=v1, v2=v2, dz=dz: math.sqrt(
                v1**2 + v2**2 - 2 * v1 * v2 * math.cos(d) + dz**2
            ),
            0,
            2 * math.pi,
        )
        assert mean_relative_speed(v1, v2, dz) == pytest.approx(avg / (2 * math.pi), rel=1e-10)


def test_piecewise_density_integrates_to_one_and_samples_it():
    pdf, draw = piecewise_density([-3, -1, 0, 1, 3], [0.5, 1, 1, 0.5])
    x = np.linspace(-3, 3, 600001)
    assert np.trapezoid(pdf(x), x) == pytest.approx(1.0, abs=1e-4)
    rng = np.random.default_rng(0)
    s = np.array([draw(rng) for _ in range(20000)])
    assert np.mean(np.abs(s) < 1) == pytest.approx(2 / 4, abs=0.015)  # mass 1+1 of 4
    with pytest.raises(InputError):
        piecewise_density([0, 1], [1, 2])


# --------------------------------------------------------------------------- pairing


def test_pairing_puts_the_drawn_miss_distances_and_weights_undo_the_proposal():
    cfg = UncorConfig(manoeuvres=False)
    rng = np.random.default_rng(17)
    own0 = np.array([0.0, 0.0, 3000.0])
    hmd, vmd, w = [], [], []
    for _ in range(1500):
        V = rng.uniform(60, 150)
        psi = rng.uniform(0, 2 * math.pi)
        vel = V * np.array([math.cos(psi), math.sin(psi), 0.0])
        tr = sample_intruder(rng, cfg.duration_s, manoeuvres=False, max_speed_mps=0.99 * V)
        p = pair(rng, tr, own0, vel, 60.0, cfg, np.array([200.0, 180.0, 80.0]))
        assert p is not None
        # straight paths: the drawn HMD and VMD are what is flown (0.1 s grid)
        assert abs(p.flown_hmd_m - abs(p.hmd_m)) < 0.05 * (V + 100) + 1e-6
        assert abs(p.flown_vmd_m - p.vmd_m) < 0.1 * 10 + 1e-6
        hmd.append(p.hmd_m)
        vmd.append(p.vmd_m)
        w.append(p.weight)
    hmd, vmd, w = np.array(hmd), np.array(vmd), np.array(w)
    # under the proposal, |HMD| < 500 ft has probability 2*500/(2*500+2*1000*0.8+2*16740/1.5)
    lo = 500 * FT_M
    p_prop = 1000 / (1000 + 1600 + 2 * 16740 / 1.5)
    assert np.mean(np.abs(hmd) < lo) == pytest.approx(p_prop, abs=0.02)
    # weighted, it has the nominal (uniform over +-18,240 ft) probability 500/18240
    est = np.sum(w * (np.abs(hmd) < lo)) / w.sum()
    assert est == pytest.approx(500 / 18240, rel=0.25)
    est_v = np.sum(w * (np.abs(vmd) < 100 * FT_M)) / w.sum()
    assert est_v == pytest.approx(100 / 1500, rel=0.25)


def test_encounters_are_seeded_and_load():
    a = generate_uncor_many(3, 7, UncorConfig(manoeuvres=False))
    assert generate_uncor(2, 7, UncorConfig(manoeuvres=False)).scenario == a[2].scenario
    assert generate_uncor(2, 8, UncorConfig(manoeuvres=False)).scenario != a[2].scenario
    for enc in a:
        scn = parse_scenario(enc.scenario, origin="test")
        assert len(scn.targets) == 1
        own_v = np.linalg.norm(scn.own.velocity) if hasattr(scn, "own") else None
        t = scn.targets[0]
        assert np.linalg.norm(t.velocity) < enc.labels["own_speed_mps"]
        assert own_v is None or own_v > 0
        assert enc.labels["weight"] > 0 and enc.labels["kind"] == "uncor"


def test_cli_uncor_errors(capsys):
    from cosim.cli import main

    assert main(["encounters", "--model", "uncor", "--kind", "head-on", "--n", "2"]) == 2
    assert "--kind and --turn-rate are for --model uniform" in capsys.readouterr().err
    args = ["encounters", "--model", "uncor", "--intruder-manoeuvres", "none", "--n", "2"]
    assert main([*args, "--set", "guidance.mode=off"]) == 2
    assert "not off" in capsys.readouterr().err
    assert main([*args, "--vary", "guidance.mode=exact,paper"]) == 2


def test_cli_uncor_runs_equipped_and_unequipped_and_writes_the_metrics(tmp_path, capsys):
    import json

    from cosim.cli import main
    from cosim.studies.metrics import STUDY_KEYS
    from cosim.studies.table import read_table

    out, js = tmp_path / "unc.csv", tmp_path / "unc.json"
    code = main(
        [
            "encounters",
            "--model",
            "uncor",
            "--proposal",
            "close",
            "--n",
            "3",
            "--seed",
            "2",
            "--duration",
            "40",
            "--bootstrap",
            "50",
            "--out",
            str(out),
            "--json",
            str(js),
            "--workers",
            "1",
            "--no-progress",
        ]
    )
    cap = capsys.readouterr()
    assert code == 0, cap.out + cap.err
    rows = read_table(out)
    assert len(rows) == 6 and all(r["status"] == "ok" for r in rows)
    assert sorted(r["guidance.mode"] for r in rows) == ["exact"] * 3 + ["off"] * 3
    for enc in range(3):
        pair_rows = [r for r in rows if r["encounter"] == enc]
        assert len({r["weight"] for r in pair_rows}) == 1  # one encounter, one weight
        assert all(r["min_hsep_m"] >= 0 and r["nmac"] in (True, False) for r in pair_rows)
        off = next(r for r in pair_rows if r["guidance.mode"] == "off")
        # the plant flies the manoeuvring intruder where the pairing put it (the drawn
        # HMD within MIT LL's acceptance, 500 ft; to the metre without a late manoeuvre)
        assert abs(off["min_hsep_m"] - abs(off["hmd_m"])) < 500 * FT_M
    doc = json.loads(js.read_text())
    assert set(STUDY_KEYS) <= set(doc) and doc["n"] == 3 and doc["encounters"] == 3
    assert "P(NMAC)" in cap.out and "P(LoWC, DO-365 Phase I)" in cap.out
    plots = {p.name for p in (tmp_path / "unc").glob("*.png")}
    assert plots == {"unc-metrics.png", "unc-separation.png"}


def test_schedule_capped_to_the_plants_slots_holds_the_last_rates():
    from plant.constants import MAX_MANOEUVRES

    rng = np.random.default_rng(21)
    capped = 0
    for _ in range(300):
        tr = sample_intruder(rng, 120.0, max_breakpoints=MAX_MANOEUVRES)
        assert len(tr.at_s) <= MAX_MANOEUVRES
        s = tr.per_second
        changes = np.flatnonzero(np.any(s[1:] != s[:-1], axis=1)) + 1
        assert len(changes) == len(tr.at_s) - 1  # the schedule is the whole series
        capped += tr.dropped > 0
    assert capped > 10  # the cap is exercised (about 1 in 7 intruders)


def test_uncor_scenarios_with_manoeuvres_load():
    from plant.constants import MAX_MANOEUVRES

    for enc in generate_uncor_many(20, 4, UncorConfig(max_breakpoints=MAX_MANOEUVRES)):
        scn = parse_scenario(enc.scenario, origin="test")
        assert len(scn.targets[0].manoeuvres) == enc.labels["n_manoeuvres"] + 1


def test_a_pool_of_processes_draws_the_same_encounters_in_order():
    """Large studies draw their encounters in spawned processes (one a core): each
    encounter comes from its own seeded generator, so the pool gives the same ones, in
    the same order, as one process."""
    from plant.constants import MAX_MANOEUVRES

    cfg = UncorConfig(max_breakpoints=MAX_MANOEUVRES)
    serial = generate_uncor_many(37, 11, cfg, processes=1)
    pooled = generate_uncor_many(37, 11, cfg, processes=2)
    assert [e.index for e in pooled] == list(range(37))
    assert [(e.scenario, e.labels) for e in pooled] == [(e.scenario, e.labels) for e in serial]


@pytest.mark.parametrize("name", ["t.csv", "t.parquet", "t.parquet.partial.csv"])
def test_an_existing_table_is_refused_before_any_encounter_is_drawn(
    name, tmp_path, monkeypatch, capsys
):
    """Drawing 100,000 encounters takes minutes: a study that would overwrite a table
    (CSV, Parquet, or a Parquet table's unfinished CSV) says so first, exit code 2,
    and leaves the file as it was."""
    import cosim.studies.uncor
    from cosim.cli import main

    def never(*args, **kwargs):
        raise AssertionError("encounters drawn before the table was checked")

    monkeypatch.setattr(cosim.studies.uncor, "generate_uncor_many", never)
    (tmp_path / name).write_text("kept\n")
    out = tmp_path / ("t.parquet" if "parquet" in name else name)
    argv = ["encounters", "--model", "uncor", "--n", "100000", "--out", str(out)]
    assert main([*argv, "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert "the table exists; pass --resume" in err and "Traceback" not in err
    assert (tmp_path / name).read_text() == "kept\n"
