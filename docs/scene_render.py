"""Draw what a log's ``/scene`` topic carries, with matplotlib: docs/log.md's scene figures.

Foxglove itself cannot be installed here, so this is not a Foxglove screenshot: it
decodes the ``foxglove.SceneUpdate`` messages of a log with Foxglove's published
protobuf schemas (``foxglove-schemas-protobuf``, in the ``test`` extra) and draws their
primitives as they are: each sphere primitive (the target ellipsoids and their fainter
margin shells) with its pose, size and colour, the text labels, the trail line and the
arrows (the UAV's heading, the commanded direction), in km.

    python docs/scene_render.py LOG.mcap OUT.png [--at T [T ...]] [--title TEXT]

With no log, it flies the paper's two-target encounter and the late-detection
scenario (whose target is unknown, then conflicting, then clear) and writes
``docs/img/scene/<scenario>-scene.png`` at three times each. Run from the repository
root.
"""

from __future__ import annotations

import argparse
import pathlib
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
OUT_DIR = ROOT / "docs" / "img" / "scene"
DEFAULT_AT = (60.0, 100.0, 140.0)
CASES = {"two_targets": (60.0, 100.0, 140.0), "late_detection": (70.0, 92.0, 130.0)}


def scenes(path: pathlib.Path) -> list[tuple[float, object]]:
    """(time [s], decoded SceneUpdate) of every /scene message of the log."""
    from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        return [
            (msg.log_time / 1e9, SceneUpdate.FromString(msg.data))
            for _, _, msg in make_reader(f).iter_messages(topics=["/scene"])
        ]


def _rgba(c) -> tuple[float, float, float, float]:
    return (c.r, c.g, c.b, c.a)


def _rotate(q, v: np.ndarray) -> np.ndarray:
    u = np.array([q.x, q.y, q.z])
    return v + 2 * np.cross(u, np.cross(u, v) + q.w * v)


def draw(ax, update, t: float) -> None:
    """Every primitive of one SceneUpdate on a 3D axes, in km."""
    km = 1e-3
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 36), np.linspace(0, np.pi, 18))
    unit = np.stack([np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)])
    for ent in update.entities:
        for i, s in enumerate(ent.spheres):
            c = np.array([s.pose.position.x, s.pose.position.y, s.pose.position.z])
            half = np.array([s.size.x, s.size.y, s.size.z])[:, None, None] / 2
            x, y, z = (c[:, None, None] + half * unit) * km
            rgba = _rgba(s.color)
            if i == 0:  # the ellipsoid: a translucent surface
                ax.plot_surface(x, y, z, color=rgba[:3], alpha=rgba[3], linewidth=0, shade=True)
            else:  # the margin shell: its colour and alpha, as a sparse wireframe
                ax.plot_wireframe(
                    x, y, z, color=rgba[:3], alpha=min(1.0, 3 * rgba[3]), rstride=3, cstride=3
                )
        for txt in ent.texts:
            p = txt.pose.position
            ax.text(p.x * km, p.y * km, p.z * km, txt.text, color=_rgba(txt.color)[:3])
        for line in ent.lines:
            pts = np.array([[p.x, p.y, p.z] for p in line.points]) * km
            ax.plot(*pts.T, color=_rgba(line.color)[:3], lw=1.6)
            ax.plot(*pts[::5].T, ".", color=_rgba(line.color)[:3], ms=2)
        for a in ent.arrows:
            p = np.array([a.pose.position.x, a.pose.position.y, a.pose.position.z])
            d = _rotate(a.pose.orientation, np.array([1.0, 0.0, 0.0]))
            length = (a.shaft_length + a.head_length) * 4  # drawn 4x longer to be seen at km scale
            ax.plot(*(p * km), "o", color=_rgba(a.color)[:3], ms=4)
            ax.quiver(
                *(p * km),
                *(d * length * km),
                color=_rgba(a.color)[:3],
                arrow_length_ratio=0.3,
                lw=1.8,
            )
    ax.set_title(f"t = {t:.1f} s", fontsize=10)
    ax.set_xlabel("x east [km]")
    ax.set_ylabel("y north [km]")
    ax.set_zlabel("z up [km]")


def render(log: pathlib.Path, out: pathlib.Path, at=DEFAULT_AT, title: str = "") -> pathlib.Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    found = scenes(log)
    times = np.array([t for t, _ in found])
    fig = plt.figure(figsize=(5.2 * len(at), 5.6), dpi=110)
    everything = []
    for i, want in enumerate(at):
        j = int(np.argmin(np.abs(times - want)))
        ax = fig.add_subplot(1, len(at), i + 1, projection="3d")
        draw(ax, found[j][1], found[j][0])
        everything.append(ax)
        ax.view_init(elev=22, azim=-40)
    # one box for all panels: the whole encounter
    lims = np.array([[ax.get_xlim(), ax.get_ylim(), ax.get_zlim()] for ax in everything])
    lo, hi = lims[:, :, 0].min(axis=0), lims[:, :, 1].max(axis=0)
    for ax in everything:
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_zlim(lo[2], hi[2])
        ax.set_box_aspect(hi - lo)
    legend = [
        Line2D([], [], color=(0.9, 0.2, 0.15), lw=6, alpha=0.6, label="conflicting"),
        Line2D([], [], color=(0.2, 0.75, 0.3), lw=6, alpha=0.6, label="clear (known)"),
        Line2D([], [], color=(0.6, 0.6, 0.6), lw=6, alpha=0.6, label="unknown"),
        Line2D([], [], color="0.3", lw=1, label="margin shell (wireframe)"),
        Line2D([], [], color=(0.1, 0.5, 1.0), lw=1.6, label="trail, UAV heading"),
        Line2D([], [], color=(0.1, 0.85, 0.35), lw=1.8, label="commanded direction"),
    ]
    fig.legend(handles=legend, loc="lower center", ncol=6, fontsize=9, frameon=False)
    fig.suptitle(
        title or f"/scene of {log.name} (rendered from the log's SceneUpdate messages)",
        fontsize=11,
    )
    fig.subplots_adjust(left=0.0, right=1.0, top=0.92, bottom=0.08, wspace=0.02)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    plt.close(fig)
    return out


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("log", nargs="?", type=pathlib.Path)
    p.add_argument("out", nargs="?", type=pathlib.Path, default=OUT_DIR / "scene.png")
    p.add_argument("--at", type=float, nargs="+", default=list(DEFAULT_AT), metavar="T")
    p.add_argument("--title", default="")
    args = p.parse_args(argv)
    if args.log is not None:
        print(render(args.log, args.out, args.at, args.title))
        return 0
    sys.path.insert(0, str(ROOT))
    from cosim.run import run_scenario

    with tempfile.TemporaryDirectory() as tmp:
        for name, at in CASES.items():
            res = run_scenario(ROOT / "scenarios" / f"{name}.yaml", log_dir=tmp)
            title = (
                f"{name}: what /scene carries (ellipsoids by state, margin shells, labels, "
                "trail, UAV and commanded arrows), drawn with matplotlib, not Foxglove"
            )
            print(render(pathlib.Path(res.log), OUT_DIR / f"{name}-scene.png", at, title))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
