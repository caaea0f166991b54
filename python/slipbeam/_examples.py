"""The example models installed with the package (``slipbeam/examples/*.toml``) and
``slipbeam examples DIR``, which copies them to a folder of the user's.

The examples are plain files of the package (no links): the wheel carries them, a checkout has
them at ``python/slipbeam/examples/``, and the validation studies read PI4 and CTB1 from here too
(one file each). The documentation writes their paths as ``examples/NAME.toml``: the folder that
``slipbeam examples examples`` makes in the working folder.

The copy follows the output-folder rules of :mod:`slipbeam.outdir` (kind ``"examples"``): a new
or empty folder is filled; a previous copy is replaced only with ``force=True``, and never when
files were added to it; anything else is refused before a file is written, and an interrupted
copy leaves nothing behind.
"""

from __future__ import annotations

import os
from importlib import resources
from importlib.abc import Traversable
from pathlib import Path

from slipbeam import outdir

KIND = "examples"
"""The kind written in the marker of a copied examples folder."""


def _folder() -> Traversable:
    return resources.files("slipbeam").joinpath("examples")


def names() -> list[str]:
    """The file names of the installed examples (``newmark.toml``, ``pi4.toml``, …), sorted."""
    return sorted(p.name for p in _folder().iterdir() if p.name.endswith(".toml"))


def text(name: str) -> str:
    """The text of the installed example ``name`` (e.g. ``"pi4.toml"``).

    Raises :class:`FileNotFoundError` naming the installed examples when there is none of that name.
    """
    if name not in names():
        raise FileNotFoundError(f"no example {name!r}; the examples are {', '.join(names())}")
    return _folder().joinpath(name).read_text("utf-8")


def copy_to(path: str | os.PathLike[str], force: bool = False) -> list[Path]:
    """Copies every installed example into the folder ``path``; returns the files written.

    ``path`` follows :func:`slipbeam.outdir.check` (raises :class:`slipbeam.outdir.OutputFolderError`
    for a folder that holds other files, or a previous copy without ``force``).
    """
    with outdir.writing(path, KIND, force) as tmp:
        for name in names():
            (tmp / name).write_text(text(name), encoding="utf-8")
    target = Path(os.fspath(path)).absolute()
    return [target / name for name in names()]
