"""Output folders that never lose a user's files: one set of rules for ``run``, ``sweep`` and
``validate`` (and :func:`slipbeam.output.write_results`, :meth:`slipbeam.sweep.SweepResult.write`).

What an output path may name
----------------------------
* a path that does not exist: the folder is created (missing parents too);
* an empty folder: it is filled;
* a **previous slipbeam output** (it holds the marker file ``.slipbeam-output.json`` and nothing
  but the entries the marker lists): replaced, but only with ``force=True`` (``--force``);
* a symbolic link to one of these: the rules apply to the folder it points to.

Everything else is refused before anything is written, with :class:`OutputFolderError` naming the
path and what was expected: ``""``, a regular file, a device, FIFO or socket, a dangling link, a
non-empty folder slipbeam did not write, a previous output to which other files were added (named;
``--force`` does not delete them), and the working folder or a folder that contains it.

How a folder is written
-----------------------
:func:`writing` yields a hidden temporary folder ``.NAME.tmp-XXXX`` beside the target, whose
marker says ``"state": "writing"`` and the writer's process id. When the block ends, the marker
lists every entry written and the temporary folder takes the target's place in one switch:

* a rename when the target is missing;
* ``renameat2(RENAME_EXCHANGE)`` (Linux ≥ 3.15) when it exists, so the target is at every instant
  either the old or the new complete folder; the old one is then deleted;
* elsewhere two renames (target → ``.NAME.old-XXXX``, temporary → target). SIGINT and SIGTERM are
  blocked during the switch; if the process is killed between the renames, the next write to the
  same target moves the old folder back first.

An error or a signal (``KeyboardInterrupt``) inside the block removes the temporary folder and
leaves the target as it was. Temporary folders left by a killed writer (``SIGKILL``) are removed by
the next write to the same target: those whose marker names a process that no longer runs.
"""

from __future__ import annotations

import contextlib
import ctypes
import errno
import json
import os
import shutil
import signal
import stat
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

MARKER = ".slipbeam-output.json"
"""Name of the marker file that makes a folder a slipbeam output."""

INTERRUPTS = {signal.SIGINT, signal.SIGTERM}
"""The signals that stop a command (both raise KeyboardInterrupt in the command line)."""


class OutputFolderError(OSError):
    """An output path that slipbeam refuses to write (the message names it and says why)."""


def check(path: str | os.PathLike[str], kind: str, force: bool = False) -> Path:
    """Checks that ``path`` may receive an output of ``kind``; returns the folder to write.

    Writes nothing. Call it before a long analysis (so a refused folder is reported at once) and
    again through :func:`writing` when the results are written.

    Parameters
    ----------
    path : str or PathLike
        The output path as the user gave it.
    kind : str
        What is written (``"run"``, ``"sweep"``, ``"validation"``): shown in messages.
    force : bool
        Replace a previous slipbeam output.

    Raises
    ------
    OutputFolderError
        When the path is refused (see the module's rules).
    """
    text = os.fspath(path)
    if text.strip() == "":
        raise OutputFolderError(f'the output path is empty ("{text}"): give a folder name')
    given = Path(text)
    try:
        mode = os.lstat(given).st_mode
    except (FileNotFoundError, NotADirectoryError):
        return _check_missing(given)
    if stat.S_ISLNK(mode):
        try:
            mode = os.stat(given).st_mode
        except FileNotFoundError:
            raise OutputFolderError(
                f"{text} is a symbolic link to a missing path ({os.readlink(given)}): "
                "give a folder or a path that does not exist"
            ) from None
    if not stat.S_ISDIR(mode):
        raise OutputFolderError(
            f"{text} is {_describe(mode)}, not a folder: give a folder or a path that does not exist"
        )
    target = given.resolve()
    cwd = Path.cwd().resolve()
    if target == cwd or target in cwd.parents:
        raise OutputFolderError(
            f"{text} is the working folder{'' if target == cwd else ' or contains it'}: "
            "give a new folder for the results (e.g. -o out)"
        )
    entries = _entries(target)
    if not entries:
        return target
    marker = read_marker(target)
    if marker is None or marker.get("state") != "complete":
        shown = ", ".join(sorted(entries)[:3]) + (", …" if len(entries) > 3 else "")
        raise OutputFolderError(
            f"{text} is a folder that slipbeam did not write (it holds {shown}): "
            "give a new or empty folder; slipbeam never deletes files it did not write"
        )
    foreign = sorted(entries - set(marker.get("files", [])) - {MARKER})
    if foreign:
        shown = ", ".join(foreign[:3]) + (", …" if len(foreign) > 3 else "")
        raise OutputFolderError(
            f"{text} is a previous slipbeam output to which other files were added ({shown}): "
            "move them away or give another folder; slipbeam never deletes files it did not write"
        )
    if marker.get("kind", kind) != kind:
        raise OutputFolderError(
            f"{text} holds a previous slipbeam {marker.get('kind')} output, not one of {kind}: "
            "give another folder (--force replaces only an output of the same kind)"
        )
    if not force:
        raise OutputFolderError(
            f"{text} holds a previous slipbeam {marker.get('kind', 'output')} output: "
            "add --force (force=True) to replace it, or give another folder"
        )
    return target


@contextlib.contextmanager
def writing(
    path: str | os.PathLike[str], kind: str, force: bool = False, extra: dict[str, Any] | None = None
) -> Iterator[Path]:
    """Yields a temporary folder to fill; on success it replaces ``path`` in one switch.

    Parameters are those of :func:`check`, which runs first (after the recovery of a switch that
    a killed writer left half done, and the removal of stale temporary folders); ``extra`` adds
    fields to the marker (e.g. the hash of a file written beside the folder).
    """
    given = Path(os.fspath(path))
    if os.fspath(path).strip():
        resolved = given.resolve() if given.is_symlink() and given.exists() else given.absolute()
        _recover(resolved)
    target = check(path, kind, force)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.tmp-", dir=target.parent))
    try:
        os.chmod(tmp, 0o777 & ~umask())  # mkdtemp makes it private (0700); a folder is not
        _write_marker(tmp, {"state": "writing", "kind": kind, "pid": os.getpid()})
        yield tmp
        files = sorted(_entries(tmp) - {MARKER})
        done = {"state": "complete", "kind": kind, "pid": os.getpid(), "files": files, **(extra or {})}
        _write_marker(tmp, done)
        with signals_blocked():
            check(target, kind, force)  # the target may have changed while we wrote
            _switch(tmp, target)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def umask() -> int:
    """The process's file-mode creation mask: read from ``/proc/self/status`` on Linux (no change
    to the process), elsewhere by setting it and putting it back."""
    try:
        with open("/proc/self/status", encoding="ascii") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _check_missing(given: Path) -> Path:
    """A path that does not exist: the nearest existing ancestor must be a folder."""
    for parent in given.absolute().parents:
        if parent.exists():
            if not parent.is_dir():
                raise OutputFolderError(f"cannot create {given}: {parent} is not a folder")
            break
    return given.resolve()


def _describe(mode: int) -> str:
    kinds = [
        (stat.S_ISREG, "a file"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISFIFO, "a named pipe (FIFO)"),
        (stat.S_ISSOCK, "a socket"),
    ]
    return next((name for test, name in kinds if test(mode)), "not a regular file or folder")


def _entries(folder: Path) -> set[str]:
    """Every path inside ``folder`` (files and folders, recursively), relative, with ``/``."""
    out = set()
    for root, dirs, files in os.walk(folder):
        rel = Path(root).relative_to(folder)
        for name in dirs + files:
            out.add((rel / name).as_posix())
    return out


def read_marker(folder: Path) -> dict[str, Any] | None:
    """The marker of a slipbeam output folder as a dict, or None if it has none (or it is not
    one slipbeam wrote)."""
    try:
        with open(folder / MARKER, encoding="utf-8") as f:
            doc = json.load(f)
    except (OSError, ValueError):
        return None
    return doc if isinstance(doc, dict) and doc.get("slipbeam_output") == 1 else None


def _write_marker(folder: Path, fields: dict[str, Any]) -> None:
    from slipbeam import _core

    doc = {"slipbeam_output": 1, "version": _core.__version__, **fields}
    (folder / MARKER).write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")


def process_alive(pid: Any) -> bool:
    """True while process ``pid`` runs: not for a pid that is not a positive int, nor for a
    zombie (killed but not yet reaped, seen in ``/proc/PID/stat`` on Linux)."""
    if not isinstance(pid, int) or isinstance(pid, bool) or pid <= 0:
        return False
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # EPERM: it exists
        pass
    try:
        with open(f"/proc/{pid}/stat", "rb") as f:
            return f.read().rsplit(b")", 1)[1].split()[0] != b"Z"
    except (OSError, IndexError):  # no /proc (not Linux)
        return True


def _recover(target: Path) -> None:
    """Undoes what a killed writer left beside ``target``.

    A ``.NAME.old-*`` folder with a complete marker and no ``target``: the writer was killed
    between the two renames of the fallback switch, so the old output is moved back. Then every
    ``.NAME.tmp-*`` or ``.NAME.old-*`` folder whose marker names a process that no longer runs is
    deleted (an empty one without a marker too: killed right after its creation).
    """
    parent = target.parent
    if not parent.is_dir():
        return
    stale = sorted(parent.glob(f".{target.name}.old-*")) + sorted(parent.glob(f".{target.name}.tmp-*"))
    for folder in stale:
        if not folder.is_dir() or folder.is_symlink():
            continue
        marker = read_marker(folder)
        if marker is None:
            with contextlib.suppress(OSError):
                folder.rmdir()  # only if empty
            continue
        if process_alive(marker.get("pid")):
            continue
        old = folder.name.startswith(f".{target.name}.old-")
        if old and marker.get("state") == "complete" and not os.path.lexists(target):
            os.replace(folder, target)
            continue
        shutil.rmtree(folder, ignore_errors=True)


@contextlib.contextmanager
def signals_blocked() -> Iterator[None]:
    """SIGINT and SIGTERM held back (main thread only) for a step that must not be cut in two:
    the switch of the folders here, the start or stop of a sweep's worker processes."""
    if threading.current_thread() is not threading.main_thread() or not hasattr(signal, "pthread_sigmask"):
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, INTERRUPTS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _switch(tmp: Path, target: Path) -> None:
    """Puts ``tmp`` in the place of ``target`` (see the module docstring)."""
    if not os.path.lexists(target):
        os.rename(tmp, target)
        return
    if _exchange(tmp, target):
        shutil.rmtree(tmp, ignore_errors=True)  # tmp now holds the old output
        return
    old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=target.parent))
    old.rmdir()
    os.rename(target, old)
    os.rename(tmp, target)
    shutil.rmtree(old, ignore_errors=True)


_RENAME_EXCHANGE = 2
_AT_FDCWD = -100


def _exchange(a: Path, b: Path) -> bool:
    """Swaps two paths atomically with Linux's ``renameat2(RENAME_EXCHANGE)``; False where the
    C library, the kernel or the file system does not offer it (nothing has changed then)."""
    if _exchange_disabled():
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return False
    fn.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    fn.restype = ctypes.c_int
    if fn(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(err, os.strerror(err), os.fspath(b))


def _exchange_disabled() -> bool:
    """``SLIPBEAM_NO_RENAME_EXCHANGE=1`` forces the two-rename switch (to test it)."""
    return os.environ.get("SLIPBEAM_NO_RENAME_EXCHANGE") == "1"
