"""The figure of docs/traffic.md: what the uncorrelated encounter model's sampler draws.

Draws 100,000 initial states of the MIT LL uncorrelated model (the network's exact bin
probabilities as the reference) and 2,000 intruders of 120 s (their rates per second),
and writes ``docs/img/traffic/uncor-samples.png``. Run from the repository root:
``python docs/traffic_figures.py``.
"""

from __future__ import annotations

import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]

from cosim.studies.uncor import FPM_MPS, KT_MPS, sample_intruder, uncor_model  # noqa: E402


def main() -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    m = uncor_model()
    rng = np.random.default_rng(20261223)
    bins = m.sample_initial_bins(rng, 100_000)
    marg = m.initial_marginals()
    tracks = [sample_intruder(rng, 120.0) for _ in range(2000)]
    fig, axs = plt.subplots(2, 3, figsize=(12.0, 7.0), constrained_layout=True)
    panels = [
        (2, "altitude layer L (ft AGL)", 1.0, "ft"),
        (3, "airspeed v (m/s)", KT_MPS, "m/s"),
        (4, "acceleration (m/s$^2$)", KT_MPS, "m/s2"),
        (5, "vertical rate (m/s)", FPM_MPS, "m/s"),
        (6, "turn rate (deg/s, heading rate)", 1.0, "deg/s"),
    ]
    for ax, (i, label, scale, _unit) in zip(axs.flat, panels, strict=False):
        edges = m.boundaries[i] * scale
        obs = np.bincount(bins[:, i], minlength=m.initial.bins[i]) / bins.shape[0]
        centres = 0.5 * (edges[1:] + edges[:-1])
        width = np.diff(edges)
        ax.bar(centres, obs / width, width, color="tab:blue", alpha=0.5, label="100,000 samples")
        ax.step(
            edges,
            np.append(marg[i] / width, marg[i][-1] / width[-1]),
            where="post",
            color="k",
            lw=1.0,
            label="parameter file (exact)",
        )
        ax.set_xlabel(label)
        ax.set_ylabel("probability density (1 / unit of x)")
        ax.set_yscale("log")
        ax.legend(fontsize=7)
    ax = axs.flat[5]
    n_changes = np.array([len(t.at_s) - 1 for t in tracks])
    ax.hist(n_changes, bins=np.arange(n_changes.max() + 2) - 0.5, color="tab:green")
    ax.set_xlabel("rate changes per intruder in 120 s (-)")
    ax.set_ylabel("intruders (of 2,000)")
    fig.suptitle(
        "MIT LL uncorrelated encounter model (uncor_1200code_v2p1): initial states and "
        "manoeuvres as sampled"
    )
    out = ROOT / "docs" / "img" / "traffic" / "uncor-samples.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(out)
    print(
        f"rate changes per 120 s: median {np.median(n_changes):.0f}, "
        f"90th percentile {np.percentile(n_changes, 90):.0f}, "
        f"share with more than 7: {np.mean(n_changes > 7):.3f}"
    )
    # speeds and rates as SI, for the text
    v = np.array([t.speed_mps for t in tracks])
    print(f"initial horizontal speed: median {np.median(v):.1f} m/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
