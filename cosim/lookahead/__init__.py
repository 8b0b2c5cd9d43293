"""The plant-verified look-ahead: guidance's plan flown ahead before it is trusted.

- :mod:`cosim.lookahead.flyahead`: :func:`fly`, guidance's plan flown ahead from a saved
  plant state (or the plant's Python model), and the true clearance of the flown track;
- :mod:`cosim.lookahead.verify`: :class:`Verifier`, ``guidance.verify: plant | model``:
  each new plan flown ahead, the margin raised until it clears, escapes when none does;
- :mod:`cosim.lookahead.resolvability`: the documented criterion that tells a geometry
  the lag-limited UAV can still resolve from one it cannot (:func:`assess`).
"""

from __future__ import annotations

from cosim._face import lazy_face

__all__ = [
    "Assessment",
    "Verifier",
    "VerifyReport",
    "assess",
    "assess_targets",
    "escape_manoeuvres",
    "fly",
    "make_verifier",
    "straight_entry",
]

_WHERE = {
    "Assessment": "cosim.lookahead.resolvability",
    "Verifier": "cosim.lookahead.verify",
    "VerifyReport": "cosim.lookahead.verify",
    "assess": "cosim.lookahead.resolvability",
    "assess_targets": "cosim.lookahead.resolvability",
    "escape_manoeuvres": "cosim.lookahead.resolvability",
    "fly": "cosim.lookahead.flyahead",
    "make_verifier": "cosim.lookahead.verify",
    "straight_entry": "cosim.lookahead.resolvability",
}

__getattr__, __dir__ = lazy_face(__name__, _WHERE)
