"""The log's file, guarded: a write that fails (a full disk) is noticed once, not 2,000 times.

foxglove's MCAP writer, given a file that fails to write, marks itself failed and then
answers every later message with ``McapError(AttemptedWriteAfterFailure)`` (printed
once per message) and its close with an error the run cannot explain. The log file is
therefore opened through :func:`open_guarded`: the first failing write is recorded
(``error``: the ``OSError``, ``no_space``: whether the disk or the quota is full) and it
and every later write are dropped, so the writer never sees a failure; the log observer
then stops the run with one clear RunError (:meth:`GuardedFile.message`). What reached
the disk before the failure stays readable: every chunk that was complete, as after a
killed run (:mod:`cosim.log.reader`).
"""

from __future__ import annotations

import io
import os
import pathlib

from cosim.paths import NO_SPACE

__all__ = ["GuardedFile", "open_guarded"]


class GuardedFile(io.RawIOBase):
    """A raw binary file that records its first write error and drops writes from then on.

    It is wrapped in an ``io.BufferedWriter`` by :func:`open_guarded` (the MCAP writer
    makes many small writes). Writes go to the file at the position kept here
    (``pwrite``); once failed, they report success and go nowhere, and ``seek`` and
    ``tell`` go on counting as if they had landed, so the writer's bookkeeping holds.
    """

    def __init__(self, path: pathlib.Path) -> None:
        super().__init__()
        self.path = pathlib.Path(path)
        self._fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
        self.error: OSError | None = None
        # The position is kept here, not in the file: after a failure the writer's own
        # bookkeeping (it checks seek/tell against what it wrote) must still add up.
        self._pos = 0
        self._end = 0

    # -- the raw file interface ---------------------------------------------------------

    def writable(self) -> bool:
        return True

    def seekable(self) -> bool:
        return True

    def fileno(self) -> int:
        return self._fd

    def write(self, data) -> int:  # type: ignore[override]
        view = memoryview(data).cast("B")
        n = len(view)
        if self.error is None:  # once failed, writes are dropped: the log ends there
            done = 0
            try:
                while done < n:
                    done += os.pwrite(self._fd, view[done:], self._pos + done)
            except OSError as exc:
                self.error = exc
        self._pos += n
        self._end = max(self._end, self._pos)
        return n

    def seek(self, offset: int, whence: int = os.SEEK_SET) -> int:
        base = {os.SEEK_SET: 0, os.SEEK_CUR: self._pos, os.SEEK_END: self._end}[whence]
        if base + offset < 0:
            raise OSError(22, "negative seek position")
        self._pos = base + offset
        return self._pos

    def tell(self) -> int:
        return self._pos

    def close(self) -> None:
        if not self.closed:
            try:
                os.close(self._fd)
            except OSError as exc:  # pragma: no cover - close reports a delayed write error
                self.error = self.error or exc
        super().close()

    # -- what went wrong ------------------------------------------------------------------

    @property
    def failed(self) -> bool:
        return self.error is not None

    @property
    def no_space(self) -> bool:
        return self.error is not None and self.error.errno in NO_SPACE

    def message(self) -> str:
        """The RunError text for the failure (call only when ``failed``)."""
        if self.no_space:
            why = "no space left on device"
        else:
            why = f"cannot write it ({self.error.strerror or self.error})"  # type: ignore[union-attr]
        return (
            f"the log {self.path}: {why}; the run was stopped there, and the log is "
            "readable up to its last complete chunk (`cosim analyze` reads it as truncated)"
        )


def open_guarded(path: str | os.PathLike) -> io.BufferedWriter:
    """Create ``path`` exclusively (never over an existing file) as a buffered, guarded
    binary file; its :class:`GuardedFile` is ``.raw``."""
    return io.BufferedWriter(GuardedFile(pathlib.Path(path)), buffer_size=1 << 16)
