"""Analysis of a run log: the summary recomputed from the log alone, and the figures.

Nothing but the ``.mcap`` file is needed: the scenario text is attached to the log
(``scenario.yaml``) and gives the semi-axes and the nominal path; the JSON topics give
the trajectory (:mod:`cosim.log.reader`). The summary is computed by the same functions a
run uses (:func:`cosim.summary.outcome_from_arrays`, :func:`cosim.summary.path_deviation`),
so a log of a finished run gives back the result that run returned.

Figures (PNG, echoing the paper's Figs. 6-10; positions and miss distances in km):

``trace.png``          3D trace of the own UAV with each target's path and ellipsoid
                       (wireframe, where the target was at the time of closest approach),
                       beside a plan view (x-y)
``miss_distance.png``  signed miss distance to each target against time, with the zero line
``bank_pitch.png``     commanded against achieved bank and pitch: the actuator lag, over the
                       whole run and zoomed on the largest lag
``timing.png``         histogram of each phase's wall-clock time per step [us]
``daa.png``            DO-365 per target against time: the alert level (0 none, 1
                       preventive, 2 corrective, 3 warning) with loss of well clear shaded,
                       the time to loss of well clear, and the horizontal separation with
                       the 0.66 nmi threshold (cosim.daa, from the logged states)
``estimate_error.png`` only for a log with ``/estimates`` (report errors or an estimator):
                       per target, the error of what guidance knew (estimate minus the true
                       state at the same time) in east, north and up position and in
                       horizontal speed, against time, with the estimate's own 2-sigma band
"""

from __future__ import annotations

import dataclasses
import json
import math
import pathlib

import numpy as np

from cosim import regions
from cosim.daa import daa_batch, sample_rows
from cosim.errors import InputError
from cosim.log.reader import RunLog, read_log
from cosim.margins import scenario_margin
from cosim.scenario import TRACK_ATTACHMENT, Scenario, parse_scenario, predicted_entries
from cosim.summary import RunResult, run_result
from guidance.daa import DO365_PHASE1, NMI, well_clear_lost

__all__ = [
    "FIGURE_DPI",
    "analyze_log",
    "estimate_errors",
    "log_scenario",
    "result_dict",
    "summary_differences",
    "write_figures",
]


FIGURE_DPI = 120
OWN_COLUMNS = ("x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "v_h")  # the master's own
_OWN_COLOR = "tab:blue"
_TARGET_COLORS = ("tab:red", "tab:orange", "tab:purple", "tab:brown", "tab:pink", "tab:olive")


def log_scenario(runlog: RunLog) -> Scenario:
    """The scenario attached to the log (``scenario.yaml``), validated and in SI."""
    text = runlog.attachment_text("scenario.yaml")
    if text is None:
        raise InputError(
            f"{runlog.path}: the log has no scenario.yaml attachment, so the target "
            "ellipsoids are unknown; it was not written by `cosim run`, or was cut "
            "before its attachments"
        )
    tracks = {
        name[len(TRACK_ATTACHMENT) :]: data
        for name, data in runlog.attachments.items()
        if name.startswith(TRACK_ATTACHMENT)
    }
    return parse_scenario(
        text, origin=f"{runlog.path} (attached scenario.yaml)", track_files=tracks
    )


def _target_table(runlog: RunLog, scn: Scenario) -> tuple[np.ndarray, np.ndarray]:
    """Semi-axes (N, 3) and predicted entry times (N,) in the log's target order."""
    index = {t.name: i for i, t in enumerate(scn.targets)}
    unknown = [name for name in runlog.target_names if name not in index]
    if unknown:
        raise InputError(
            f"{runlog.path}: logged target(s) {', '.join(unknown)} are not in the attached "
            f"scenario (it has: {', '.join(index) or 'no targets'})"
        )
    order = [index[name] for name in runlog.target_names]
    axes = np.array([scn.targets[i].semi_axes for i in order], float).reshape(-1, 3)
    predicted = predicted_entries(scn)
    return axes, np.asarray([predicted[i] for i in order], float)


def _recorded_summary(runlog: RunLog) -> dict | None:
    text = runlog.attachment_text("summary.json")
    if text is None:
        return None
    try:
        out = json.loads(text)
    except ValueError:
        return None
    return out if isinstance(out, dict) else None


def analyze_log(path: str | pathlib.Path) -> tuple[RunLog, RunResult]:
    """Read a run log and recompute its summary.

    Per-target outcomes (minimum miss distance, its time, intrusion) are computed from
    the logged own and target positions and the attached scenario's semi-axes; the
    predicted conflict times from the scenario's straight path. The wall time is the
    run's own measurement when the log holds its summary, else the sum of the logged
    step timings (a truncated log).

    Raises
    ------
    cosim.errors.InputError
        If the file is not a readable cosim log (see :func:`cosim.log.reader.read_log`), or
        its scenario attachment is missing or does not match its targets.
    """
    runlog = read_log(path)
    scn = log_scenario(runlog)
    axes, predicted = _target_table(runlog, scn)
    t = runlog.t
    recorded = _recorded_summary(runlog)
    if recorded is not None and isinstance(recorded.get("wall_time_s"), int | float):
        wall = float(recorded["wall_time_s"])
    else:
        wall = float(np.sum(runlog.timing["total_us"])) * 1e-6
    sim_time = float(t[-1] - t[0])
    name = runlog.metadata.get("provenance", {}).get("scenario") or scn.name
    own = np.column_stack([runlog.own[f] for f in OWN_COLUMNS])
    known = np.column_stack(
        [np.asarray(tg["known"], bool) for tg in runlog.targets.values()]
    ).reshape(len(t), len(runlog.targets))
    cmd = np.column_stack([runlog.control["phi_com"], runlog.control["theta_com"]])
    result = run_result(
        scn,
        scenario_margin(scn),
        runlog.target_names,
        axes,
        predicted,
        t,
        own,
        runlog.target_pos,
        known,
        cmd,
        target_vel=_target_vel(runlog),
        status=runlog.status,
        steps=len(t) - 1,
        sim_time_s=sim_time,
        wall_time_s=wall,
        realtime_factor=sim_time / wall if wall > 0 else math.inf,
        log=str(runlog.path),
        error=runlog.error or None,
    )
    result = dataclasses.replace(result, scenario=name)
    return runlog, result


def result_dict(runlog: RunLog, result: RunResult) -> dict:
    """The JSON form `cosim analyze --json` writes: `cosim run --json`'s keys plus
    ``truncated`` (and ``note``, why, when it is), ``corrupt`` (the damaged chunks) and
    ``lost_steps``, and ``summary_attachment``: whether the run's own summary, attached
    to the log, agrees with the one recomputed (``agrees``: true, false, or null when
    there is none or steps are lost; ``differences``)."""
    d = result.to_dict()
    d["status"] = runlog.status
    d["truncated"] = runlog.truncated
    if runlog.truncated:
        d["note"] = runlog.note
    d["corrupt"] = list(runlog.corrupt)
    d["lost_steps"] = runlog.lost_steps
    diffs = summary_differences(runlog, result)
    d["summary_attachment"] = {
        "agrees": None if diffs is None else not diffs,
        "differences": diffs or [],
    }
    if not math.isfinite(d["realtime_factor"]):
        d["realtime_factor"] = None
    return d


#: Tolerance when comparing the attached summary with the recomputed one
_SUMMARY_RTOL = 1e-6
_SUMMARY_FIELDS = ("status", "steps", "sim_time_s", "path_deviation_m", "peak_bank_deg")
_TARGET_FIELDS = (
    "predicted_conflict_s",
    "min_miss_distance_m",
    "time_of_min_miss_s",
    "intruded",
    "max_intrusion_m",
)


def summary_differences(runlog: RunLog, result: RunResult) -> list[str] | None:
    """Where the ``summary.json`` attached to the log disagrees with ``result``, the
    summary recomputed from the logged steps; None when there is nothing to compare
    (no attachment, or a log missing steps: truncated or corrupt)."""
    attached = _recorded_summary(runlog)
    if attached is None or runlog.truncated or runlog.lost_steps or runlog.corrupt:
        return None
    mine = result.to_dict()
    out = [d for f in _SUMMARY_FIELDS if (d := _differs(f, attached.get(f), mine[f]))]
    theirs = attached.get("targets")
    if not isinstance(theirs, list) or len(theirs) != len(mine["targets"]):
        n = len(theirs) if isinstance(theirs, list) else "no"
        return [*out, f"targets: attached {n} targets, recomputed {len(mine['targets'])}"]
    for i, (a, b) in enumerate(zip(theirs, mine["targets"], strict=True)):
        a = a if isinstance(a, dict) else {}
        if a.get("name") != b["name"]:
            out.append(f"targets[{i}].name: attached {a.get('name')!r}, recomputed {b['name']!r}")
        out += [d for f in _TARGET_FIELDS if (d := _differs(f"targets[{i}].{f}", a.get(f), b[f]))]
    return out


def _differs(key: str, attached, recomputed) -> str | None:
    if isinstance(recomputed, bool) or not isinstance(recomputed, int | float):
        same = attached == recomputed
    elif isinstance(attached, bool) or not isinstance(attached, int | float):
        same = attached is None and recomputed is None
    else:
        same = math.isclose(attached, recomputed, rel_tol=_SUMMARY_RTOL, abs_tol=_SUMMARY_RTOL)
    return None if same else f"{key}: attached {attached!r}, recomputed {recomputed!r}"


# --------------------------------------------------------------------------- figures


def write_figures(runlog: RunLog, out_dir: str | pathlib.Path) -> list[pathlib.Path]:
    """Write the analysis figures of a run log as PNG files into ``out_dir``.

    Returns the paths written. Uses ``matplotlib.figure.Figure`` with the Agg canvas
    directly: no pyplot, no global figure state.
    """
    out = pathlib.Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"{out}: cannot create the figure folder ({exc.strerror})") from None
    scn = log_scenario(runlog)
    axes, predicted = _target_table(runlog, scn)
    figures = [
        ("trace.png", _trace_figure(runlog, axes, _log_rotations(runlog, scn))),
        ("miss_distance.png", _miss_figure(runlog, predicted)),
        ("bank_pitch.png", _control_figure(runlog, scn)),
        ("timing.png", _timing_figure(runlog)),
        ("daa.png", _daa_figure(runlog)),
    ]
    if runlog.estimates:
        figures.append(("estimate_error.png", _estimate_figure(runlog)))
    paths = []
    for name, fig in figures:
        path = out / name
        _save(fig, path)
        paths.append(path)
    return paths


def _new_figure(width: float, height: float):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _save(fig, path: pathlib.Path) -> None:
    try:
        fig.savefig(path, dpi=FIGURE_DPI)
    except OSError as exc:
        raise InputError(f"{path}: cannot write figure ({exc.strerror})") from None


def _title(runlog: RunLog, what: str) -> str:
    name = runlog.metadata.get("provenance", {}).get("scenario", runlog.path.stem)
    tail = " (truncated log)" if runlog.truncated else ""
    if runlog.status not in ("complete", "truncated"):
        tail += f" (run {runlog.status})"
    return f"{name}: {what}{tail}"


def _closest(runlog: RunLog) -> list[int]:
    """Index of the step of closest approach to each target (logged miss distance)."""
    out = []
    for tg in runlog.targets.values():
        d = tg["miss_distance_m"]
        out.append(int(np.nanargmin(d)) if np.isfinite(d).any() else len(d) - 1)
    return out


def _ellipsoid(centre: np.ndarray, s: np.ndarray, n_u: int = 25, n_v: int = 13, rot=None):
    u = np.linspace(0.0, 2.0 * math.pi, n_u)
    v = np.linspace(0.0, math.pi, n_v)
    if rot is not None:  # an oriented region (cosim.regions): its own axes, turned
        body = np.stack(
            [
                s[0] * np.outer(np.cos(u), np.sin(v)),
                s[1] * np.outer(np.sin(u), np.sin(v)),
                s[2] * np.outer(np.ones_like(u), np.cos(v)),
            ],
            axis=-1,
        )
        world = body @ np.asarray(rot).T + centre
        return world[..., 0], world[..., 1], world[..., 2]
    x = centre[0] + s[0] * np.outer(np.cos(u), np.sin(v))
    y = centre[1] + s[1] * np.outer(np.sin(u), np.sin(v))
    z = centre[2] + s[2] * np.outer(np.ones_like(u), np.cos(v))
    return x, y, z


def _plan_outline(centre, s, ang, rot=None):
    """x, y of the ellipsoid's outline seen from above (its shadow on the x-y plane)."""
    if rot is None:
        return centre[0] + s[0] * np.cos(ang), centre[1] + s[1] * np.sin(ang)
    shape = np.asarray(rot) @ np.diag(np.asarray(s) ** 2) @ np.asarray(rot).T
    low = np.linalg.cholesky(shape[:2, :2])
    xy = low @ np.stack([np.cos(ang), np.sin(ang)])
    return centre[0] + xy[0], centre[1] + xy[1]


def _log_rotations(runlog: RunLog, scn: Scenario) -> np.ndarray | None:
    """(K, N, 3, 3) the logged targets' region orientations (None: all aligned)."""
    by_name = {t.name: t for t in scn.targets}
    targets = [by_name[n] for n in runlog.target_names]
    if not regions.any_oriented(targets):
        return None
    return regions.rotations(targets, _target_vel(runlog))


def _cube(ax, lo: np.ndarray, hi: np.ndarray) -> None:
    """Equal-aspect 3D limits: a cube around the box ``lo``-``hi``."""
    mid = (lo + hi) / 2
    half = max(float((hi - lo).max()) / 2, 0.5) * 1.05
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    ax.set_box_aspect((1, 1, 1), zoom=0.88)
    ax.set_xlabel("x [km]")
    ax.set_ylabel("y [km]")
    ax.set_zlabel("z [km]")
    ax.view_init(elev=22, azim=-125)


def _inside(p: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """``p`` (K, 3) with the rows outside the box set to nan (3D axes do not clip)."""
    out = p.copy()
    out[~np.all((p >= lo) & (p <= hi), axis=1)] = np.nan
    return out


def _trace_figure(runlog: RunLog, semi_axes: np.ndarray, rotations=None):
    km = 1e-3
    fig = _new_figure(16.0, 6.0)
    ax_full = fig.add_subplot(1, 3, 1, projection="3d")
    ax_zoom = fig.add_subplot(1, 3, 2, projection="3d")
    ax_plan = fig.add_subplot(1, 3, 3)
    own = runlog.own_pos * km
    tpos = runlog.target_pos * km
    idx = _closest(runlog)
    names = runlog.target_names
    # The zoom is on the closest encounter: the target with the smallest miss distance.
    closest = [runlog.targets[n]["miss_distance_m"][k] for n, k in zip(names, idx, strict=True)]
    worst = int(np.argmin(closest)) if names else None
    full_box = [own.min(axis=0), own.max(axis=0)]
    zoom_box = None
    if worst is not None:
        c = own[idx[worst]]
        half = 2.5 * float(semi_axes[worst].max()) * km
        zoom_box = (c - half, c + half)
    for ax, box in ((ax_full, None), (ax_zoom, zoom_box)):
        if ax is ax_zoom and box is None:
            continue
        path = own if box is None else _inside(own, *box)
        ax.plot(*path.T, color=_OWN_COLOR, lw=1.8, label="own UAV")
    ax_full.plot(*own[0], "o", color=_OWN_COLOR, ms=5, label="start")
    ax_plan.plot(own[:, 0], own[:, 1], color=_OWN_COLOR, lw=1.8, label="own UAV")
    ax_plan.plot(*own[0, :2], "o", color=_OWN_COLOR, ms=5, label="start")
    ang = np.linspace(0.0, 2.0 * math.pi, 181)
    for i, name in enumerate(names):
        color = _TARGET_COLORS[i % len(_TARGET_COLORS)]
        k = idx[i]
        centre = tpos[k, i]
        s = semi_axes[i] * km
        moving = np.ptp(tpos[:, i, :], axis=0).max() > 1e-9
        d_k = runlog.targets[name]["miss_distance_m"][k]
        label = f"{name} at {runlog.t[k]:.1f} s, miss {d_k * km:.3f} km"
        full_box += [centre - s, centre + s]
        if moving:
            full_box.append(tpos[:, i, :].min(axis=0))
            full_box.append(tpos[:, i, :].max(axis=0))
        for ax, box in ((ax_full, None), (ax_zoom, zoom_box)):
            if ax is ax_zoom and box is None:
                continue
            if moving:
                track = tpos[:, i, :] if box is None else _inside(tpos[:, i, :], *box)
                ax.plot(*track.T, "--", color=color, lw=1.0)
            rot = None if rotations is None else rotations[k, i]
            ax.plot_wireframe(
                *_ellipsoid(centre, s, rot=rot), color=color, lw=0.5, alpha=0.6, label=label
            )
            ax.plot(*own[k], "x", color=color, ms=8)
        if moving:
            ax_plan.plot(tpos[:, i, 0], tpos[:, i, 1], "--", color=color, lw=1.0)
        rot = None if rotations is None else rotations[k, i]
        ax_plan.plot(*_plan_outline(centre, s, ang, rot), color=color, lw=1)
        ax_plan.plot(*centre[:2], "+", color=color)
        ax_plan.plot(*own[k, :2], "x", color=color, ms=8)
    allp = np.vstack(full_box)
    _cube(ax_full, allp.min(axis=0), allp.max(axis=0))
    ax_full.legend(loc="upper left", fontsize=8)
    ax_full.set_title("3D trace; ellipsoids and x at closest approach", fontsize=10)
    if zoom_box is not None:
        _cube(ax_zoom, *zoom_box)
        ax_zoom.set_title(f"zoom on the closest approach ({names[worst]})", fontsize=10)
    else:
        ax_zoom.set_axis_off()
    ax_plan.set_aspect("equal", adjustable="datalim")
    ax_plan.set_xlabel("x (east) [km]")
    ax_plan.set_ylabel("y (north) [km]")
    ax_plan.grid(True, alpha=0.3)
    ax_plan.set_title("plan view (x-y), ellipsoid outlines at closest approach", fontsize=10)
    fig.suptitle(_title(runlog, f"trace of the own UAV, t = {runlog.t[0]:g}-{runlog.t[-1]:g} s"))
    return fig


def _miss_figure(runlog: RunLog, predicted: np.ndarray):
    names = runlog.target_names
    n = max(len(names), 1)
    fig = _new_figure(8.0, max(4.0, 2.6 * n + 0.6))
    axs = fig.subplots(n, 1, sharex=True, squeeze=False)[:, 0]
    t = runlog.t
    if not names:
        axs[0].text(0.5, 0.5, "no targets", ha="center", va="center", transform=axs[0].transAxes)
    for i, name in enumerate(names):
        ax = axs[i]
        color = _TARGET_COLORS[i % len(_TARGET_COLORS)]
        d = runlog.targets[name]["miss_distance_m"]
        ax.plot(t, d * 1e-3, color=color, lw=1.5)
        ax.axhline(0.0, color="k", lw=0.8)
        if np.isfinite(d).any():
            k = int(np.nanargmin(d))
            ax.plot(t[k], d[k] * 1e-3, "o", color=color)
            ax.annotate(
                f"min {d[k] * 1e-3:.3f} km at {t[k]:.2f} s",
                (t[k], d[k] * 1e-3),
                textcoords="offset points",
                xytext=(8, 10),
                fontsize=9,
            )
            neg = d < 0
            if neg.any():
                ax.fill_between(t, d * 1e-3, 0.0, where=neg, color=color, alpha=0.3, lw=0)
        if np.isfinite(predicted[i]):
            ax.axvline(predicted[i], color="0.4", ls=":", lw=1)
            ax.text(
                predicted[i],
                0.97,
                f" straight path enters at {predicted[i]:.1f} s",
                transform=ax.get_xaxis_transform(),
                fontsize=8,
                va="top",
                color="0.3",
            )
        ax.set_ylabel(f"{name}\nmiss distance [km]")
        ax.grid(True, alpha=0.3)
    axs[-1].set_xlabel("time [s]")
    fig.suptitle(_title(runlog, "miss distance to each protected region"))
    return fig


def estimate_errors(runlog: RunLog, name: str) -> dict[str, np.ndarray]:
    """The error of each logged estimate of target ``name`` against its true state at
    the same step: ``t`` [s], ``x``, ``y``, ``z`` [m], ``vx``, ``vy``, ``vz`` [m/s] and
    each one's standard deviation ``sd_<field>`` from the estimate's covariance (known
    estimates only)."""
    est = runlog.estimates[name]
    true = runlog.targets[name]
    known = np.asarray(est["known"], bool)
    t = np.asarray(est["t"])[known]
    i = np.clip(np.searchsorted(runlog.t, t - 1e-9), 0, len(runlog.t) - 1)
    out = {"t": t}
    for f in ("x", "y", "z", "vx", "vy", "vz"):
        out[f] = np.asarray(est[f])[known] - np.asarray(true[f])[i]
        out[f"sd_{f}"] = np.sqrt(np.maximum(np.asarray(est[f"cov_{f}_{f}"])[known], 0.0))
    return out


def _estimate_figure(runlog: RunLog):
    names = list(runlog.estimates)
    rows = (("x", "east error [m]"), ("y", "north error [m]"), ("z", "up error [m]"))
    rows += (("vx", "east velocity error [m/s]"), ("vy", "north velocity error [m/s]"))
    fig = _new_figure(max(7.0, 4.2 * len(names) + 1.0), 2.0 * len(rows) + 0.8)
    axs = fig.subplots(len(rows), len(names), sharex=True, squeeze=False)
    for j, name in enumerate(names):
        e = estimate_errors(runlog, name)
        color = _TARGET_COLORS[j % len(_TARGET_COLORS)]
        for r, (f, label) in enumerate(rows):
            ax = axs[r, j]
            band = 2.0 * e[f"sd_{f}"]
            ax.fill_between(e["t"], -band, band, color=color, alpha=0.2, lw=0, label="2 sigma")
            ax.plot(e["t"], e[f], color=color, lw=1.0, label="estimate - truth")
            ax.axhline(0.0, color="k", lw=0.6)
            ax.grid(True, alpha=0.3)
            if j == 0:
                ax.set_ylabel(label)
            if r == 0:
                ax.set_title(name)
                ax.legend(fontsize=7, loc="upper right")
        axs[-1, j].set_xlabel("time [s]")
    fig.suptitle(_title(runlog, "estimate error and its 2-sigma band"))
    return fig


def _control_figure(runlog: RunLog, scn: Scenario):
    t = runlog.t
    c = runlog.control
    deg = 180.0 / math.pi
    fig = _new_figure(12.0, 6.0)
    axs = fig.subplots(2, 2, sharex="col", width_ratios=(2, 1))
    lag = np.maximum(np.abs(c["phi_com"] - c["phi"]), np.abs(c["theta_com"] - c["theta"]))
    lag = lag[:-1] if len(lag) > 1 else lag  # the final step has no command of its own
    k = int(np.argmax(lag)) if len(lag) else 0
    tau = max(scn.tau_phi_s, scn.tau_theta_s)
    w = max(10.0 * tau, 20.0 * scn.step_s)
    lo = max(t[0], t[k] - 0.3 * w)
    hi = min(t[-1], lo + w)
    zoom = (t >= lo) & (t <= hi)
    rows = (
        ("bank", "phi_com", "phi", scn.tau_phi_s),
        ("pitch", "theta_com", "theta", scn.tau_theta_s),
    )
    for r, (label, cmd, ach, tau_r) in enumerate(rows):
        for col, sel in enumerate((slice(None), zoom)):
            ax = axs[r, col]
            ax.plot(t[sel], c[cmd][sel] * deg, color="tab:orange", lw=1.2, label="commanded")
            ax.plot(t[sel], c[ach][sel] * deg, color=_OWN_COLOR, lw=1.2, label="achieved")
            ax.grid(True, alpha=0.3)
            if col == 0:
                ax.set_ylabel(f"{label} [deg]")
                ax.legend(loc="best", fontsize=8, title=f"tau = {tau_r:g} s", title_fontsize=8)
        axs[r, 0].axvspan(lo, hi, color="0.85", zorder=0)
    axs[0, 1].set_title(f"zoom on the largest lag ({t[k]:.2f} s)", fontsize=10)
    axs[0, 0].set_title("whole run", fontsize=10)
    axs[1, 0].set_xlabel("time [s]")
    axs[1, 1].set_xlabel("time [s]")
    fig.suptitle(_title(runlog, "commanded against achieved bank and pitch"))
    return fig


def _timing_figure(runlog: RunLog):
    fig = _new_figure(8.0, 5.0)
    ax = fig.subplots()
    cols = [(name[: -len("_us")], v) for name, v in runlog.timing.items()]
    vals = np.concatenate([v for _, v in cols]) if cols else np.zeros(0)
    pos = vals[np.isfinite(vals) & (vals > 0)]
    lo = float(pos.min()) if len(pos) else 0.1
    hi = float(pos.max()) if len(pos) else 1.0
    lo, hi = max(lo, 1e-3), max(hi, lo * 10)
    bins = np.geomspace(lo, hi, 80)
    for j, (name, v) in enumerate(cols):
        v = v[np.isfinite(v)]
        med = float(np.median(v)) if len(v) else math.nan
        style = {"lw": 2.2, "color": "k"} if name == "total" else {"lw": 1.3, "color": f"C{j}"}
        ax.hist(
            np.clip(v, lo, hi),
            bins=bins,
            histtype="step",
            label=f"{name} (median {med:.1f} us)",
            **style,
        )
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall-clock time per step [us]")
    ax.set_ylabel("steps")
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.suptitle(_title(runlog, f"step timing by phase ({runlog.steps} steps)"))
    return fig


def _daa_figure(runlog: RunLog):
    """Alert level, time to loss and horizontal separation per target (cosim.daa)."""
    names = runlog.target_names
    fig = _new_figure(8.0, 8.0)
    axs = fig.subplots(3, 1, sharex=True)
    t = runlog.t
    if not names:
        axs[0].text(0.5, 0.5, "no targets", ha="center", va="center", transform=axs[0].transAxes)
    else:
        own = np.column_stack([runlog.own[f] for f in ("x", "y", "z", "vx", "vy", "vz")])
        tg = np.concatenate([runlog.target_pos, _target_vel(runlog)], axis=-1)
        rows = sample_rows(t, float(t[0]), final=True)  # the run's alerting samples
        b = daa_batch(t[rows], own[rows], tg[rows])
        lost_all = well_clear_lost(own[:, None, :3] - tg[..., :3], own[:, None, 3:6] - tg[..., 3:])
        ta = t[rows]
        for i, name in enumerate(names):
            color = _TARGET_COLORS[i % len(_TARGET_COLORS)]
            axs[0].step(ta, b.alert_level[:, i] + 0.04 * i, where="post", color=color, label=name)
            lost = lost_all[:, i]
            if lost.any():
                axs[0].fill_between(
                    t, 0, 3.2, where=lost, color=color, alpha=0.15, lw=0, step="post"
                )
            axs[1].plot(ta, b.time_to_loss_s[:, i], color=color, lw=1.2)
            axs[2].plot(
                t,
                np.hypot(own[:, 0] - tg[:, i, 0], own[:, 1] - tg[:, i, 1]) / NMI,
                color=color,
                lw=1.2,
            )
        axs[0].legend(fontsize=8, loc="upper right")
    axs[0].set_yticks([0, 1, 2, 3], ["none", "preventive", "corrective", "warning"])
    axs[0].set_ylabel("DO-365B alert level\n(shaded: well clear lost)")
    axs[1].set_ylabel("time to loss of\nwell clear [s]")
    axs[2].axhline(DO365_PHASE1.dthr_m / NMI, color="0.3", ls=":", lw=1)
    axs[2].set_ylabel("horizontal\nseparation [nmi]")
    for ax in axs:
        ax.grid(True, alpha=0.3)
    axs[-1].set_xlabel("time [s]")
    fig.suptitle(_title(runlog, "DO-365 well clear and alerting"))
    return fig


def _target_vel(runlog) -> np.ndarray:
    """The targets' logged velocities (K, N, 3) [m/s] (for the DO-365 figures)."""
    if not runlog.targets:
        return np.zeros((len(runlog.t), 0, 3))
    return np.stack(
        [np.column_stack([tg["vx"], tg["vy"], tg["vz"]]) for tg in runlog.targets.values()],
        axis=1,
    )
