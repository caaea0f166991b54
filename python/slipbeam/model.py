"""The model: a description of a composite beam, read from TOML/JSON or given as a dict.

The same spec (``schema/model.schema.json``) is behind every form: a TOML file, a JSON file and the
dict accepted by :meth:`Model.from_dict` deserialize into one set of Rust types, so they are
validated identically and give identical results.
"""

from __future__ import annotations

import errno
import json
import math
import os
import tempfile
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

from slipbeam import _core, _progress, outdir
from slipbeam._files import read_input_bytes, read_input_text
from slipbeam.opensees import to_opensees as _to_opensees
from slipbeam.results import Results


class Model:
    """A validated model description.

    Parameters
    ----------
    spec : dict
        The model as a dict with the keys of the model file (``beam``, ``layers``,
        ``connection``, ``supports``, ``loads``, ``mesh``, ``element``, ``analysis``).
        Units: N, mm, MPa.

    Raises
    ------
    slipbeam.ModelError
        If a field has a wrong type or value; ``err.issues`` lists ``(path, message)`` pairs.

    Examples
    --------
    >>> import slipbeam
    >>> m = slipbeam.Model.from_file("examples/newmark.toml")
    >>> m.spec["beam"]["spans"]
    [5000.0]
    """

    def __init__(self, spec: dict[str, Any]) -> None:
        if _too_deep(spec):
            raise _core.ModelError(
                f"the model is nested more than {MAX_DEPTH} levels deep (a model has about 6): not a model"
            )
        try:
            bad = _non_finite(spec, "")
            if bad is not None:
                raise _core.ModelError(f"{bad[0]}: must be a finite number, got {bad[1]}")
            text = json.dumps(spec, allow_nan=False)
        except RecursionError:
            raise _core.ModelError("the model is nested too deeply to be a model") from None
        except (TypeError, ValueError) as exc:
            raise _core.ModelError(f"the model is not serialisable: {_printable(str(exc))}") from None
        self._spec: dict[str, Any] = json.loads(_core.normalize_json(text))

    @classmethod
    def from_dict(cls, spec: dict[str, Any]) -> Model:
        """Model from a dict (same keys as the model file)."""
        return cls(spec)

    @classmethod
    def from_toml(cls, text: str) -> Model:
        """Model from TOML text."""
        return cls(json.loads(_core.toml_to_json(_unicode(text))))

    @classmethod
    def from_json(cls, text: str) -> Model:
        """Model from JSON text."""
        return cls(json.loads(_core.normalize_json(_unicode(text))))

    @classmethod
    def from_file(cls, path: str | Path) -> Model:
        """Model from a ``.toml`` or ``.json`` file (by extension; anything else is read as TOML).

        Only a regular file of at most 64 MiB is read (:data:`slipbeam._files.MAX_INPUT_BYTES`),
        UTF-8 with or without a byte-order mark.

        Raises
        ------
        slipbeam.ModelError
            If the file cannot be read or is not a valid model.
        """
        p = Path(path)
        try:
            text = read_input_text(p)
        except OSError as exc:
            raise _core.ModelError(f"cannot read {p}: {exc.strerror or exc}") from None
        except UnicodeDecodeError:
            raise _core.ModelError(f"cannot read {p}: not a UTF-8 text file") from None
        if p.suffix.lower() == ".json":
            return cls.from_json(text)
        return cls.from_toml(text)

    @property
    def spec(self) -> dict[str, Any]:
        """The normalised spec (defaults filled in), as a dict (a copy)."""
        return json.loads(json.dumps(self._spec))

    def to_dict(self) -> dict[str, Any]:
        """The spec as a dict; ``Model.from_dict(m.to_dict())`` is the same model."""
        return self.spec

    def to_json(self) -> str:
        """The spec as JSON text."""
        return json.dumps(self._spec, indent=2)

    def to_toml(self) -> str:
        """The spec as TOML text; ``Model.from_toml(m.to_toml())`` is the same model."""
        return _core.json_to_toml(json.dumps(self._spec))

    def to_opensees(self, path: str | Path | None = None) -> str:
        """The equivalent OpenSeesPy script: two lines of ``dispBeamColumn`` with the same fibres,
        one stud element per stud row, the same supports, loads and path control
        (:func:`slipbeam.opensees.to_opensees`, docs/opensees.md).

        Parameters
        ----------
        path : str or Path, optional
            Where to write the script as well (whole or not at all: a temporary file in the same
            folder, renamed over it).

        Returns
        -------
        str
            The script's text; ``python script.py steps.csv`` writes its converged steps.

        Raises
        ------
        slipbeam.opensees.NotEquivalentError
            A :class:`ValueError` naming the field that has no faithful OpenSees equivalent
            (e.g. ``element.axial = "quadratic"``, smeared studs, concrete laws, contact).
        """
        script = _to_opensees(self)
        if path is not None:
            _write_atomic(Path(path), script.encode("utf-8"))
        return script

    def check(self) -> dict[str, Any]:
        """Validates and meshes the model without solving.

        Returns
        -------
        dict
            ``nodes``, ``elements``, ``dofs``, ``restrained`` counts (every support of any
            stage), the beam ``length`` [mm], ``notes``: values derived from the input (e.g. stud
            strengths), one sentence each, and ``stages``: the names of the construction stages
            (empty without).

        Raises
        ------
        slipbeam.ModelError
            If the model is invalid or a mechanism (too few supports).
        """
        return _core.check(json.dumps(self._spec))

    def _facts(self) -> list[tuple[str, str]]:
        """What :meth:`__repr__` and the notebook display show."""
        s = self._spec
        spans = " + ".join(f"{x:g}" for x in s["beam"]["spans"])
        layers = {k: v["section"]["type"] for k, v in s["layers"].items()}
        conn = s["connection"]
        loads = len(s.get("loads", [])) + sum(len(st.get("loads", [])) for st in s.get("stages", []))
        facts = [
            ("spans [mm]", spans),
            ("steel, slab", f"{layers['steel']}, {layers['concrete']}"),
            ("connection", f"{conn['shear']['type']} shear, {conn['uplift']['type']} uplift"),
            ("supports, loads", f"{len(s['supports'])}, {loads}"),
        ]
        if s.get("stages"):
            facts.append(
                ("stages", ", ".join(st.get("name") or f"stage {k}" for k, st in enumerate(s["stages"])))
            )
        else:
            facts.append(("analysis", s["analysis"]["type"]))
        return facts

    def __repr__(self) -> str:
        facts = "; ".join(f"{k} {v}" for k, v in self._facts())
        return f"Model({self._spec.get('title') or 'untitled'!r}; {facts})"

    def _repr_html_(self) -> str:
        """The notebook display: title, spans, sections, connection, supports and loads."""
        from slipbeam import _html

        return _html.table("slipbeam model", self._spec.get("title", ""), self._facts())

    def run(
        self,
        progress: Callable[[int, float, int, float], object] | bool | None = None,
        *,
        save_after: int | str | None = None,
        checkpoint: str | Path | None = None,
    ) -> Results:
        """Runs the analysis.

        Parameters
        ----------
        progress : callable, optional
            Called after every converged increment as ``progress(step, load_factor,
            iterations, fraction)``: the number of converged increments, the load factor,
            the Newton iterations of that increment and how far along the path the run is
            (0–1; the control over its target, for arc length the increments over
            ``max_steps``; with construction stages, over the whole run: (k + that)/n in stage k
            of n). Raising :class:`KeyboardInterrupt` in it stops the run. ``True`` shows a
            progress bar instead (tqdm's: a widget in a notebook, text elsewhere).
        save_after : int or str, optional
            With construction stages: the stage (0-based index or name) at whose end the run's
            state is written to ``checkpoint``, to continue from there later with
            :func:`slipbeam.resume` (the run goes on through its later stages all the same). No
            file is written when the run does not finish that stage (``results.checkpoint`` is
            then None).
        checkpoint : str or Path, optional
            The checkpoint file (written whole or not at all); needs ``save_after``. Checked
            before the run: its folder must exist, and a file there must be a checkpoint (a file
            of anything else is never replaced). If writing it fails after the run, the results
            are returned all the same with ``results.checkpoint`` None and
            ``results.checkpoint_error`` saying why (and a warning).

        Returns
        -------
        Results
            The converged steps. If the analysis stopped early, ``results.stopped`` says why and
            the converged part of the path is kept. A Ctrl-C during the run stops it at the next
            step boundary and returns the converged steps with ``results.interrupted`` set
            (it does not raise :class:`KeyboardInterrupt`).

        Raises
        ------
        slipbeam.ModelError
            If the model is invalid or a mechanism.

        Examples
        --------
        >>> import slipbeam
        >>> steps = []
        >>> r = slipbeam.Model.from_file("examples/newmark.toml").run(
        ...     progress=lambda step, lam, its, frac: steps.append(step))
        >>> steps == list(range(1, r.n_steps + 1))
        True
        """
        if (save_after is None) != (checkpoint is None):
            raise TypeError("save_after and checkpoint go together: give both, or neither")
        k = None if save_after is None else self._stage_index(save_after)
        if checkpoint is not None:
            check_checkpoint_target(checkpoint)
        with _progress.bar(progress) as callback:
            raw = _core.run(json.dumps(self._spec), callback, k)
        results = Results(raw, spec=self.spec)
        if checkpoint is not None:
            if raw["checkpoint"] is None:
                results.checkpoint_error = f"the run did not finish stage {save_after!r}"
            else:
                try:
                    _write_atomic(Path(checkpoint), raw["checkpoint"])
                    results.checkpoint = Path(checkpoint)
                except OSError as exc:
                    results.checkpoint_error = f"cannot write {checkpoint}: {exc.strerror or exc}"
            if results.checkpoint_error is not None:
                warnings.warn(f"no checkpoint written: {results.checkpoint_error}", stacklevel=2)
        return results

    def _stage_index(self, stage: int | str) -> int:
        """The 0-based index of a stage given by index or name (a name not found: ValueError)."""
        if isinstance(stage, bool) or not isinstance(stage, (int, str)):
            raise TypeError(f"save_after must be a stage's index or name, got {stage!r}")
        if isinstance(stage, int):
            if stage < 0:
                raise ValueError(f"save_after: a stage's index counts from 0, got {stage}")
            return stage
        names = [s.get("name", f"stage {k}") for k, s in enumerate(self._spec.get("stages", []))]
        if stage not in names:
            raise ValueError(
                f"save_after: no stage is named {stage!r} (stages: {', '.join(map(repr, names))})"
            )
        return names.index(stage)


#: Deepest nesting of dicts and lists accepted (a model has about 6 levels); deeper documents
#: are refused before anything recursive (the JSON encoder, the core's readers) sees them.
MAX_DEPTH = 64


def _too_deep(obj: Any) -> bool:
    """True if ``obj`` nests dicts/lists more than :data:`MAX_DEPTH` levels (iterative)."""
    stack = [(obj, 0)]
    while stack:
        o, d = stack.pop()
        if isinstance(o, dict | list | tuple):
            if d >= MAX_DEPTH:
                return True
            stack.extend((v, d + 1) for v in (o.values() if isinstance(o, dict) else o))
    return False


def _unicode(text: str) -> str:
    """``text`` if it can be encoded as UTF-8 (a lone surrogate cannot), else a ModelError."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as exc:
        raise _core.ModelError(
            f"the text is not valid Unicode: a lone surrogate at character {exc.start + 1}"
        ) from None
    except AttributeError:
        raise _core.ModelError(f"the model text must be a str, got {type(text).__name__}") from None
    return text


def _printable(text: str) -> str:
    """``text`` with control characters escaped, so that a message stays on one line."""
    return "".join(repr(c)[1:-1] if not c.isprintable() and c != " " else c for c in text)


def _non_finite(obj: Any, path: str) -> tuple[str, float] | None:
    """Path and value of the first NaN or infinity in a nested dict/list (JSON cannot carry them)."""
    if isinstance(obj, float) and not math.isfinite(obj):
        return path or "(root)", obj
    if isinstance(obj, dict):
        items = ((f"{path}.{_printable(str(k))}" if path else _printable(str(k)), v) for k, v in obj.items())
    elif isinstance(obj, list | tuple):
        items = ((f"{path}[{i}]", v) for i, v in enumerate(obj))
    else:
        return None
    for p, v in items:
        found = _non_finite(v, p)
        if found is not None:
            return found
    return None


#: The first bytes of a checkpoint file (the core's header without its format number).
CHECKPOINT_HEADER = b"slipbeam checkpoint "


def check_checkpoint_target(path: str | Path) -> None:
    """Refuses a checkpoint path before a run: its folder must exist (FileNotFoundError), and
    what is there must be a checkpoint (FileExistsError: slipbeam never replaces a file of
    anything else, nor a folder)."""
    p = Path(path)
    if not p.parent.resolve().is_dir():
        raise FileNotFoundError(errno.ENOENT, "the folder of the checkpoint does not exist", os.fspath(p))
    if not p.exists():
        return
    head = b""
    if p.is_file():
        with p.open("rb") as f:
            head = f.read(len(CHECKPOINT_HEADER))
    if head != CHECKPOINT_HEADER:
        raise FileExistsError(
            errno.EEXIST,
            "it exists and is not a slipbeam checkpoint (slipbeam never replaces files it did not write)",
            os.fspath(p),
        )


def _write_atomic(path: Path, data: bytes) -> None:
    """Writes ``data`` to ``path`` through a new temporary file in the same folder, flushed to
    disk and renamed over it: the file is complete or absent."""
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        os.fchmod(fd, 0o666 & ~outdir.umask())  # mkstemp makes it private (0600); a file is not
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        Path(tmp).unlink(missing_ok=True)


#: The largest checkpoint file read (1 GiB).
MAX_CHECKPOINT_BYTES = 2**30


def resume(
    checkpoint: str | Path,
    model: Model | dict[str, Any] | str | Path | None = None,
    progress: Callable[[int, float, int, float], object] | bool | None = None,
) -> Results:
    """Continues a run from a checkpoint (:meth:`Model.run` with ``save_after``) with the
    stages after the checkpoint's stage: of its own model, or of ``model``, the same model up to
    and including that stage (only the title and the later stages may differ) on the same mesh.

    The results hold the stages run here (their steps counted from 0 again); they equal, bit for
    bit, the same stages of the uninterrupted run. ``progress`` is that of :meth:`Model.run`.

    Raises
    ------
    slipbeam.ModelError
        If the file is not a checkpoint of this version, or ``model`` does not match it.
    """
    data = read_input_bytes(checkpoint, MAX_CHECKPOINT_BYTES)
    if model is not None and not isinstance(model, Model):
        model = Model.from_dict(model) if isinstance(model, dict) else Model.from_file(model)
    spec_json = None if model is None else json.dumps(model._spec)
    with _progress.bar(progress) as callback:
        raw = _core.resume(data, spec_json, callback)
    spec = json.loads(raw["spec"]) if model is None else model.spec
    return Results(raw, spec=spec)


def run(model: Model | dict[str, Any] | str | Path) -> Results:
    """Runs a model given as a :class:`Model`, a dict or a file path.

    Examples
    --------
    >>> import slipbeam
    >>> r = slipbeam.run("examples/newmark.toml")
    >>> round(r.deflection(2500.0), 3)
    4.13
    """
    if isinstance(model, Model):
        return model.run()
    if isinstance(model, dict):
        return Model.from_dict(model).run()
    return Model.from_file(model).run()
