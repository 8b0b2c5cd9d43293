"""cosim encounters: seeded generation, the resolvability criterion, and the Monte Carlo
acceptance run (1,000 mixed encounters with ``margin: auto``) on a real LocalCluster."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from cosim.errors import InputError
from cosim.lookahead.resolvability import assess, escape_manoeuvres, escape_paths, reaction_time
from cosim.scenario import parse_scenario
from cosim.studies.encounters import (
    KINDS,
    AssessHook,
    EncounterConfig,
    encounter_cases,
    generate,
    generate_many,
    parse_kinds,
    run_encounters,
    summarize,
)
from cosim.studies.keys import make_axis
from cosim.studies.table import read_table

SHORT = EncounterConfig(duration_s=40.0, step_s=0.02)


def _load(enc, **overrides):
    return parse_scenario(enc.scenario, origin=enc.scenario["name"], overrides=overrides or None)


# --------------------------------------------------------------------------- generation


def test_parse_kinds():
    assert parse_kinds("mixed") == KINDS
    assert parse_kinds("head-on,vertical,head-on") == ("head-on", "vertical")
    with pytest.raises(InputError, match="did you mean 'head-on'"):
        parse_kinds("headon")


@pytest.mark.parametrize("kind", KINDS)
def test_generated_encounters_conflict_and_load(kind):
    import guidance

    for i in range(25):
        enc = generate(kind, i, seed=3, cfg=SHORT)
        assert enc == generate(kind, i, seed=3, cfg=SHORT)  # deterministic
        scn = _load(enc)  # the loader accepts it: starts outside, targets slower
        V = scn.speed
        u = scn.velocity / V
        assert abs(u[2]) < 1e-12  # straight and level
        assert (2 <= len(scn.targets) <= 4) if kind == "multi" else len(scn.targets) == 1
        for t in scn.targets:
            k = np.linalg.norm(t.velocity) / V
            w = t.velocity / np.linalg.norm(t.velocity)
            if kind == "head-on":
                assert 0.3 <= k <= 0.9 and w @ u < -math.cos(math.radians(16))
            elif kind == "overtaking":
                assert 0.2 <= k <= 0.6 and w @ u > math.cos(math.radians(21))
            elif kind == "vertical":
                assert math.radians(25) - 1e-9 <= abs(math.asin(w[2])) <= math.radians(60) + 1e-9
            elif kind == "crossing":
                rel = math.degrees(math.acos(np.clip(w[:2] @ u[:2] / np.linalg.norm(w[:2]), -1, 1)))
                assert 30 - 1e-6 <= rel <= 150 + 1e-6
        # the straight paths conflict with the target of the first CPA
        c = guidance.conflicts(
            scn.position - np.array([t.position for t in scn.targets]),
            scn.velocity - np.array([t.velocity for t in scn.targets]),
            np.array([t.semi_axes for t in scn.targets]),
        )
        assert c.conflict.all()
        assert 0 <= enc.labels["cpa_rho"] < SHORT.rho_max


def test_encounter_does_not_depend_on_n_and_seeds_differ():
    a = generate_many(("head-on", "crossing"), 6, seed=5, cfg=SHORT)
    b = generate_many(("head-on", "crossing"), 3, seed=5, cfg=SHORT)
    assert a[:3] == b
    assert [e.kind for e in a] == ["head-on", "crossing"] * 3
    c = generate_many(("head-on", "crossing"), 3, seed=6, cfg=SHORT)
    assert a[0].scenario != c[0].scenario


def test_encounter_cases_cross_axes():
    encs = generate_many(("crossing",), 2, seed=1, cfg=SHORT)
    axis = make_axis("tau", [0.2, 1.0], encs[0].scenario, origin="t")
    cases = encounter_cases(encs, fixed={"guidance.margin": 1.0}, axes=[axis])
    assert [c.index for c in cases] == [0, 1, 2, 3]
    assert [(c.labels["encounter"], c.labels["tau"]) for c in cases] == [
        (0, 0.2),
        (0, 1.0),
        (1, 0.2),
        (1, 1.0),
    ]
    assert cases[1].overrides == {
        "guidance.margin": 1.0,
        "ownship.tau_phi_s": 1.0,
        "ownship.tau_theta_s": 1.0,
    }


# --------------------------------------------------------------------------- criterion


def test_reaction_time_follows_the_data_link_and_guidance_grids():
    enc = generate("crossing", 0, seed=1, cfg=SHORT)
    enc.scenario["targets"][0]["appear_s"] = 10.01
    scn = _load(enc, **{"datalink.rate_hz": 1.0, "datalink.latency_s": 0.26})
    # first 1 Hz sample at or after 10.01 s is 11 s; +0.26 s latency; next 0.1 s update
    assert reaction_time(scn, 0) == pytest.approx(11.3)
    enc.scenario["targets"][0]["appear_s"] = 0.0
    assert reaction_time(_load(enc), 0) == 0.0


def test_escape_paths_start_at_the_reaction_time_and_state():
    """The 8 escapes (their flight against the FMU: tests/plant/test_python_model.py)."""
    enc = generate("crossing", 3, seed=1, cfg=EncounterConfig(duration_s=20.0))
    scn = _load(enc, **{"ownship.tau_phi_s": 0.8, "ownship.tau_theta_s": 0.4})
    pos, t = escape_paths(scn, 5.0, dt=0.05)
    assert t[0] == 5.0 and t[-1] == pytest.approx(20.0)
    cmds = escape_manoeuvres(scn)
    assert len(cmds) == 8 and pos.shape == (8, len(t), 3)
    # from a state mid-turn: the escapes continue from that bank, heading and climb
    state = np.array([10.0, 20.0, 3000.0, 0, 0, 0, 0.3, 0.1, -0.4, 0])
    pos2, t2 = escape_paths(scn, 7.0, state, dt=1e-3)
    assert t2[0] == 7.0 and np.allclose(pos2[:, 0], state[:3])
    v0 = (pos2[:, 1] - pos2[:, 0]) / (t2[1] - t2[0]) / scn.speed
    want = [math.cos(0.1) * math.cos(0.3), math.cos(0.1) * math.sin(0.3), math.sin(0.1)]
    assert np.allclose(v0, want, atol=5e-3)


def test_late_target_found_while_avoiding_another_is_judged_from_the_real_state():
    """Multi-target: t2 is known from the start and avoided; t1 appears 3.5 s before its
    entry. From the straight start path an escape from t1 exists, but from where the
    UAV really is when t1 appears none keeps clear of both: unresolvable."""
    from cosim.studies.keys import Case
    from cosim.studies.runner import WorkerOptions, run_case

    cfg = EncounterConfig(duration_s=40, lead_s=(0.5, 15), cpa_fraction=(0.55, 0.75))
    enc = generate("multi", 24, seed=101, cfg=cfg)
    assert enc.labels["n_targets"] == 2 and enc.labels["lead_s"] < 4
    assert assess(_load(enc, **{"guidance.margin": 1.1}), 1.1).resolvable
    row = run_case(
        Case(0, enc.labels, enc.scenario, {"guidance.margin": 1.1}),
        WorkerOptions(hook=AssessHook()),
    )
    assert row["status"] == "ok" and row["intruded"]
    assert row["resolvable"] is False and row["unresolvable_reason"] == "late-detection"
    assert row["escape_rho"] < 1.1


def test_escapes_are_judged_once_per_moment_and_state(monkeypatch):
    """The summary and a study's hook judge the same moments from the same own states:
    the second asks no new flight. Another scenario object, another state or another
    margin is judged afresh, and gets its own answer."""
    import dataclasses

    import cosim.lookahead.resolvability as res

    flown = []
    real = res._escape_figures
    monkeypatch.setattr(res, "_escape_figures", lambda *a: flown.append(a[2]) or real(*a))
    enc = generate("head-on", 1, seed=2, cfg=EncounterConfig(duration_s=60.0, lead_s=(50, 50)))
    scn = _load(enc)
    t_r = reaction_time(scn, 0)
    state = np.array([*scn.position, *scn.velocity, 0.0, 0.0, 0.0, 1.0])
    state[6] = math.atan2(scn.velocity[1], scn.velocity[0])
    state[9] = math.hypot(scn.velocity[0], scn.velocity[1])
    first = res.assess_targets(scn, 1.05, {0: (t_r, state)}, [t_r])
    assert len(flown) == 1
    assert res.assess_targets(scn, 1.05, {0: (t_r, state.copy())}, [t_r]) == first
    assert len(flown) == 1  # the same moment, state and margin: no new flight
    turned = state.copy()
    turned[6] += 0.3  # the UAV already turning away
    other = res.assess_targets(scn, 1.05, {0: (t_r, turned)}, [t_r])
    assert len(flown) == 2 and other[0].escape_rho != first[0].escape_rho
    res.assess_targets(scn, 1.2, {0: (t_r, state)}, [t_r])
    assert len(flown) == 3
    copy = dataclasses.replace(scn)
    assert res.assess_targets(copy, 1.05, {0: (t_r, state)}, [t_r]) == first
    assert len(flown) == 4  # another scenario object is never taken for this one


def test_assess_early_late_and_faster():
    enc = generate("head-on", 1, seed=2, cfg=EncounterConfig(duration_s=60.0, lead_s=(50, 50)))
    scn = _load(enc)
    early = assess(scn, 1.05)
    assert early.resolvable and early.reason == "" and early.escape_rho > 1.05
    # reported only when the straight path reaches the ellipsoid: too late to turn
    from cosim.lookahead.resolvability import straight_entry as _straight_entry

    t = scn.targets[0]
    t_entry = _straight_entry(scn.position - t.position, scn.velocity - t.velocity, t.semi_axes)
    enc.scenario["targets"][0]["appear_s"] = round(float(t_entry) - 0.2, 2)
    late = assess(_load(enc), 1.05)
    assert not late.resolvable and late.reason == "late-detection"
    assert late.escape_rho < 1.05 and late.detect_lead_s < 0.5
    # a faster target (the loader only accepts one with guidance off)
    enc.scenario["targets"][0]["velocity_mps"] = [3.0 * float(x) for x in scn.velocity]
    fast = assess(_load(enc, **{"guidance.mode": "off"}), 1.05)
    assert not fast.resolvable and fast.reason == "faster-target"


def test_summarize_counts():
    rows = [
        {"status": "ok", "resolvable": True, "intruded": False, "min_miss_m": 10.0, "kind": "a"},
        {"status": "ok", "resolvable": True, "intruded": True, "min_miss_m": -1.0, "kind": "a"},
        {
            "status": "ok",
            "resolvable": False,
            "intruded": True,
            "min_miss_m": -50.0,
            "unresolvable_reason": "late-detection",
            "kind": "b",
        },
        {"status": "invalid", "kind": "b"},
    ]
    (s,) = summarize(rows)
    assert (s["cases"], s["ok"], s["resolvable"], s["intrusions"]) == (4, 3, 2, 2)
    assert s["unresolvable_share"] == pytest.approx(1 / 3)
    assert s["resolvable_intrusions"] == 1 and s["unresolvable_reasons"] == {"late-detection": 1}
    assert s["clearance_m"]["min"] == -50.0 and s["clearance_m"]["max"] == 10.0
    by = summarize(rows, ["kind"])
    assert [b["kind"] for b in by] == ["a", "b"]


# --------------------------------------------------------------------------- Monte Carlo


@pytest.mark.slow
def test_auto_margin_zero_intrusions_in_1000_resolvable_encounters(tmp_path):
    """Acceptance: with margin auto, 1,000 seeded encounters of mixed kinds give zero
    intrusions among those whose geometry is resolvable (2 worker processes)."""
    encs = generate_many(KINDS, 1000, seed=2026, cfg=SHORT)
    out = tmp_path / "mc.csv"
    run = run_encounters(encs, out, fixed={"guidance.margin": "auto"}, n_workers=2, progress=False)
    assert not run.interrupted and run.n_workers == 2
    rows = read_table(out)
    assert len(rows) == 1000 and [r["case"] for r in rows] == list(range(1000))
    assert all(r["status"] == "ok" for r in rows), [r["error"] for r in rows if r["error"]][:3]
    assert {r["kind"] for r in rows} == set(KINDS)
    resolvable = [r for r in rows if r["resolvable"]]
    intruded = [
        (r["encounter"], r["kind"], r["min_miss_m"], r["margin"])
        for r in resolvable
        if r["intruded"]
    ]
    assert intruded == []
    # the criterion is not vacuous: most geometries are resolvable, some are not
    assert 0.5 < len(resolvable) / len(rows) < 1.0
    assert all(r["margin"] > 1.0 for r in rows)


def test_cli_encounters(tmp_path, capsys):
    from cosim.cli import main

    out, js = tmp_path / "enc.csv", tmp_path / "enc.json"
    code = main(
        [
            "encounters",
            "--kind",
            "head-on,vertical",
            "--n",
            "4",
            "--seed",
            "1",
            "--duration",
            "30",
            "--set",
            "tau=0.4",
            "--vary",
            "step=0.01,0.02",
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
    text = cap.out
    assert code == 0, text + cap.err
    rows = read_table(out)
    assert len(rows) == 8 and {r["step"] for r in rows} == {0.01, 0.02}
    assert all(r["status"] == "ok" for r in rows)
    doc = json.loads(js.read_text())
    assert doc["n"] == 4 and doc["kinds"] == ["head-on", "vertical"]
    assert [o["step"] for o in doc["overall"]] == [0.01, 0.02]
    plots = {p.name for p in (tmp_path / "enc").glob("*.png")}
    assert {"enc-clearance.png", "enc-escape.png", "enc-clearance-step.png"} <= plots
    assert "intr. resolv." in text


def test_cli_encounters_errors(capsys):
    from cosim.cli import main

    assert main(["encounters", "--kind", "sideways", "--n", "2"]) == 2
    assert "unknown encounter kind" in capsys.readouterr().err
    assert main(["encounters", "--n", "0"]) == 2
    assert main(["encounters", "--margin", "0.5"]) == 2
    assert main(["encounters", "--lead", "5,2"]) == 2
    assert main(["encounters", "--set", "tau=0.5", "--vary", "tau=1,2"]) == 2
