"""Reading input files (models, sweeps) safely: regular files only, of a bounded size, checked
before anything is read; UTF-8 text with an optional byte-order mark.

The limit :data:`MAX_INPUT_BYTES` (64 MiB) is far above any real model or sweep file (the
examples are 1–5 kB; a model with 10 000 explicit connector positions is about 200 kB), and far
below what would exhaust memory: reading and parsing take about 4 bytes of memory per byte of
input. A FIFO, a device (``/dev/zero``, ``/dev/urandom``), a folder or a socket is refused
without reading from it (a FIFO is opened non-blocking, so a pipe with no writer cannot hang).
"""

from __future__ import annotations

import errno
import os
import stat
from pathlib import Path

MAX_INPUT_BYTES = 64 * 2**20
"""Largest model or sweep file read [bytes]."""

_BOM = "\ufeff"


class InputFileError(OSError):
    """An input file that cannot be read; ``strerror`` says why in words."""


def read_input_text(path: str | os.PathLike[str]) -> str:
    """The text of the regular file ``path`` (UTF-8, a leading byte-order mark removed).

    Raises
    ------
    InputFileError
        If the path is missing, not a regular file, larger than :data:`MAX_INPUT_BYTES`, or
        unreadable (``strerror`` says which).
    UnicodeDecodeError
        If the file is not UTF-8 text.
    """
    return read_input_bytes(path).decode("utf-8").removeprefix(_BOM)


def read_input_bytes(path: str | os.PathLike[str], limit: int | None = None) -> bytes:
    """The bytes of the regular file ``path``, at most ``limit`` (default
    :data:`MAX_INPUT_BYTES`); :class:`InputFileError` as :func:`read_input_text`."""
    limit = MAX_INPUT_BYTES if limit is None else limit
    p = Path(path)
    try:
        fd = os.open(p, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except OSError as exc:
        raise InputFileError(exc.errno, exc.strerror, os.fspath(p)) from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise InputFileError(errno.EINVAL, f"{_kind(st.st_mode)}, not a regular file", os.fspath(p))
        if st.st_size > limit:
            raise InputFileError(
                errno.EFBIG,
                f"the file has {st.st_size} bytes, more than the {limit} ({limit / 2**20:.0f} MiB) an input "
                "file may have",
                os.fspath(p),
            )
        with os.fdopen(os.dup(fd), "rb") as f:
            data = f.read(limit + 1)
    finally:
        os.close(fd)
    if len(data) > limit:  # it grew while we read it
        raise InputFileError(errno.EFBIG, f"the file has more than {limit} bytes", os.fspath(p))
    return data


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISCHR(mode):
        return "a character device"
    if stat.S_ISBLK(mode):
        return "a block device"
    if stat.S_ISFIFO(mode):
        return "a named pipe (FIFO)"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"
