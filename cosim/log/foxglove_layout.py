"""The Foxglove layout of a cosim log, built with foxglove-sdk's ``foxglove.layouts``.

:func:`build_layout` arranges, for given target names:

- a 3D panel in the ``world`` frame following the ``uav`` frame (``/tf``) by position,
  with ``/scene`` shown, a 40 km ground grid, frame axes sized for kilometres and a far
  plane of :data:`FAR_M` so the whole encounter (tens of km) stays in view;
- plots of ``/control``: ``phi_com`` against ``phi`` and ``theta_com`` against ``theta``
  (commanded against achieved: the actuator lag);
- each target's signed miss distance (``/targets/<name>.miss_distance_m``);
- the wall-clock time of each phase of a step (``/timing``);
- the raw ``/guidance`` messages;
- the DAA bands (``/bands``, while a target alerts): the nearest conflict-free track
  to the left and to the right of the own one, and the nearest conflict-free vertical
  speeds above and below the own one.

The repository ships the layout for the paper scenarios' targets (``target1``,
``target2``) as ``docs/foxglove/cosim-layout.json``, written by ``cosim layout``; a
layout for other scenarios' targets is ``cosim layout SCENARIO ...``.
:func:`layout_paths` lists the topic paths a layout names, for tests and checks.
"""

from __future__ import annotations

import json

from cosim.log.layouts import (
    BANDS_TOPIC,
    CONTROL_TOPIC,
    GUIDANCE_TOPIC,
    SCENE_TOPIC,
    TARGET_PREFIX,
    TIMING_TOPIC,
)
from cosim.observers import PHASES

__all__ = ["FAR_M", "PAPER_TARGETS", "build_layout", "layout_json", "layout_paths"]

PAPER_TARGETS = ("target1", "target2")
FAR_M = 200_000.0  # far clipping plane [m]
_COLORS = ("#4e98e2", "#f5774d", "#5cd6a9", "#d9a3f0", "#f7df71", "#a0a0a0", "#e05d8d")


def build_layout(target_names: tuple[str, ...] | list[str] = PAPER_TARGETS):
    """The layout (a ``foxglove.layouts.Layout``) for a log with these targets."""
    import foxglove.layouts as fl

    def plot(title: str, series: list[tuple[str, str]], y_label: str):
        return fl.PlotPanel(
            title=title,
            config=fl.PlotConfig(
                paths=[
                    fl.PlotSeries(value=path, label=label, color=_COLORS[i % len(_COLORS)])
                    for i, (path, label) in enumerate(series)
                ],
                show_legend=True,
                legend_display="floating",
                y_axis_label=y_label,
                x_axis_val="timestamp",
            ),
        )

    three_d = fl.ThreeDeePanel(
        title="3D: ellipsoids, margin shells, trail, commanded direction",
        config=fl.ThreeDeeConfig(
            follow_tf="uav",
            follow_mode="follow-position",
            fixed_frame="world",
            camera_state=fl.ThreeDeeCameraState(
                distance=25_000.0,
                perspective=True,
                phi=55.0,
                theta_offset=35.0,
                fovy=45.0,
                near=5.0,
                far=FAR_M,
                log_depth=True,
            ),
            scene=fl.BaseRendererSceneSettings(
                background_color="#15191f",
                transforms=fl.BaseRendererTransforms(
                    show_label=True, label_size=0.4, axis_size=400.0, line_width=2.0
                ),
            ),
            topics={SCENE_TOPIC: fl.BaseRendererSceneUpdateTopicSettings(visible=True)},
            layers={
                "grid": fl.BaseRendererGridLayerSettings(
                    visible=True,
                    frame_id="world",
                    size=40_000.0,
                    divisions=40,
                    line_width=1.0,
                    color="#ffffff30",
                    label="ground grid (1 km)",
                )
            },
        ),
    )
    bank = plot(
        "bank: commanded vs achieved",
        [(f"{CONTROL_TOPIC}.phi_com", "phi_com"), (f"{CONTROL_TOPIC}.phi", "phi")],
        "rad",
    )
    pitch = plot(
        "pitch: commanded vs achieved",
        [(f"{CONTROL_TOPIC}.theta_com", "theta_com"), (f"{CONTROL_TOPIC}.theta", "theta")],
        "rad",
    )
    miss = plot(
        "miss distance (negative inside)",
        [(f"{TARGET_PREFIX}{n}.miss_distance_m", n) for n in target_names],
        "m",
    )
    timing = plot("step phases (wall clock)", [(f"{TIMING_TOPIC}.{p}_us", p) for p in PHASES], "us")
    bands_h = plot(
        "DAA bands: nearest conflict-free track",
        [(f"{BANDS_TOPIC}.free_left_deg", "left"), (f"{BANDS_TOPIC}.free_right_deg", "right")],
        "deg",
    )
    bands_v = plot(
        "DAA bands: nearest conflict-free vertical speed",
        [(f"{BANDS_TOPIC}.free_up_mps", "above"), (f"{BANDS_TOPIC}.free_down_mps", "below")],
        "m/s",
    )
    raw = fl.RawMessagesPanel(
        title="guidance", config=fl.RawMessagesConfig(topic_path=GUIDANCE_TOPIC, expansion="all")
    )
    side = fl.SplitContainer(
        direction="column",
        items=[
            fl.SplitItem(content=bank),
            fl.SplitItem(content=pitch),
            fl.SplitItem(content=miss),
            fl.SplitItem(
                proportion=1.4,
                content=fl.TabContainer(
                    tabs=[
                        fl.TabItem(title="guidance", content=raw),
                        fl.TabItem(title="timing", content=timing),
                        fl.TabItem(
                            title="DAA bands",
                            content=fl.SplitContainer(
                                direction="column",
                                items=[
                                    fl.SplitItem(content=bands_h),
                                    fl.SplitItem(content=bands_v),
                                ],
                            ),
                        ),
                    ]
                ),
            ),
        ],
    )
    return fl.Layout(
        content=fl.SplitContainer(
            direction="row",
            items=[
                fl.SplitItem(proportion=3, content=three_d),
                fl.SplitItem(proportion=2, content=side),
            ],
        )
    )


def layout_json(target_names: tuple[str, ...] | list[str] = PAPER_TARGETS) -> str:
    """The layout as the JSON text of the shipped file (indented, one final newline)."""
    return json.dumps(json.loads(build_layout(target_names).to_json()), indent=2) + "\n"


def layout_paths(layout: str | dict) -> set[tuple[str, str]]:
    """Every (topic, field path) the layout names; the field path is "" for a whole topic.

    Read from the layout's JSON: plot series (``value``), raw-message and other topic
    paths (``topicPath``), and 3D topic settings (the keys of ``topics``).
    """
    data = json.loads(layout) if isinstance(layout, str) else layout
    out: set[tuple[str, str]] = set()

    def split(path: str) -> tuple[str, str]:
        topic, _, field = path.partition(".")
        return topic, field

    def walk(node) -> None:
        if isinstance(node, dict):
            for key, value in node.items():
                if key in ("value", "topicPath") and isinstance(value, str) and value[:1] == "/":
                    out.add(split(value))
                elif key == "topics" and isinstance(value, dict):
                    out.update((topic, "") for topic in value)
                walk(value)
        elif isinstance(node, list):
            for item in node:
                walk(item)

    walk(data)
    return out
