"""The notebook display of models, results and sweeps: one small HTML table each (what Jupyter
shows for ``_repr_html_``), escaped, with no style beyond the notebook's own."""

from __future__ import annotations

import html
from collections.abc import Sequence


def table(kind: str, title: str, rows: Sequence[tuple[str, str]]) -> str:
    """``<table>`` headed by ``kind`` and ``title``, one row per (name, value)."""
    head = f"<b>{html.escape(kind)}</b>" + (f" {html.escape(title)}" if title else "")
    cell = "style='text-align:left'"
    body = "".join(
        f"<tr><th {cell}>{html.escape(k)}</th><td {cell}>{html.escape(v)}</td></tr>" for k, v in rows
    )
    return f"<div><p>{head}</p><table>{body}</table></div>"
