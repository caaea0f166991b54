"""Reading a sweep file or a model file (TOML or JSON) into a dict."""

from __future__ import annotations

import importlib
import json
from pathlib import Path
from typing import Any

from slipbeam._files import read_input_text
from slipbeam.sweep.errors import SweepError


def _toml_loads(text: str) -> dict[str, Any]:
    for name in ("tomllib", "tomli"):
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError:
            continue
        result: dict[str, Any] = module.loads(text)
        return result
    raise SweepError("sweep", "reading TOML needs Python ≥ 3.11 or the tomli package (pip install tomli)")


def _read_document(path: Path, where: str) -> dict[str, Any]:
    """A TOML or JSON file as a dict (raises OSError if unreadable, not a regular file or above
    64 MiB, SweepError if malformed)."""
    try:
        text = read_input_text(path)
    except UnicodeDecodeError:
        raise SweepError(where, f"{path}: not a UTF-8 text file") from None
    if path.suffix.lower() == ".json":
        try:
            doc = json.loads(text)
        except json.JSONDecodeError as exc:
            raise SweepError(where, f"{path}: not valid JSON: {exc}") from None
    else:
        try:
            doc = _toml_loads(text)
        except ValueError as exc:  # tomllib.TOMLDecodeError
            if isinstance(exc, SweepError):
                raise
            raise SweepError(where, f"{path}: not valid TOML: {exc}") from None
    if not isinstance(doc, dict):
        raise SweepError(where, f"{path}: must be a table at the top level")
    return doc
