"""The run's MCAP log: topic layouts and names, the writer (an observer), the reader.

- :mod:`cosim.log.layouts`: topic names, the CDR message layouts, the /guidance schema;
- :mod:`cosim.log.writer`: :class:`McapObserver`, which writes a run with foxglove-sdk;
- :mod:`cosim.log.reader`: :func:`read_log`, which reads it back with ``mcap`` alone (it
  imports neither the master nor the writer).
"""

from __future__ import annotations

from cosim._face import lazy_face

__all__ = [
    "CONTROL",
    "OWN",
    "TARGET",
    "TIMING",
    "CdrLayout",
    "McapObserver",
    "RunLog",
    "new_log_path",
    "read_log",
]

_WHERE = {
    "CONTROL": "cosim.log.layouts",
    "CdrLayout": "cosim.log.layouts",
    "McapObserver": "cosim.log.writer",
    "OWN": "cosim.log.layouts",
    "RunLog": "cosim.log.reader",
    "TARGET": "cosim.log.layouts",
    "TIMING": "cosim.log.layouts",
    "new_log_path": "cosim.log.writer",
    "read_log": "cosim.log.reader",
}

__getattr__, __dir__ = lazy_face(__name__, _WHERE)
