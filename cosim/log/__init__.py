"""The run's MCAP log and live view: topic layouts and names, the messages, the writer
and the live server (observers), the reader, the Foxglove layout.

- :mod:`cosim.log.layouts`: topic names, the CDR message layouts, the /guidance schema;
- :mod:`cosim.log.scene`: the /scene and /tf messages (the 3D view);
- :mod:`cosim.log.topics`: :class:`RunTopics`, every message of a run on one foxglove
  context (shared by the writer and the live view);
- :mod:`cosim.log.writer`: :class:`McapObserver`, which writes a run with foxglove-sdk;
- :mod:`cosim.log.live`: :class:`LiveObserver`, which serves it over the Foxglove
  WebSocket protocol while it runs;
- :mod:`cosim.log.reader`: :func:`read_log`, which reads it back with ``mcap`` alone (it
  imports neither the master nor the writer);
- :mod:`cosim.log.foxglove_layout`: :func:`build_layout`, the Foxglove layout of the
  log's topics.
"""

from __future__ import annotations

from cosim._face import lazy_face

__all__ = [
    "CONTROL",
    "OWN",
    "TARGET",
    "TIMING",
    "CdrLayout",
    "LiveObserver",
    "McapObserver",
    "RunLog",
    "RunTopics",
    "build_layout",
    "new_log_path",
    "read_log",
]

_WHERE = {
    "CONTROL": "cosim.log.layouts",
    "CdrLayout": "cosim.log.layouts",
    "LiveObserver": "cosim.log.live",
    "McapObserver": "cosim.log.writer",
    "OWN": "cosim.log.layouts",
    "RunLog": "cosim.log.reader",
    "RunTopics": "cosim.log.topics",
    "TARGET": "cosim.log.layouts",
    "TIMING": "cosim.log.layouts",
    "build_layout": "cosim.log.foxglove_layout",
    "new_log_path": "cosim.log.writer",
    "read_log": "cosim.log.reader",
}

__getattr__, __dir__ = lazy_face(__name__, _WHERE)
