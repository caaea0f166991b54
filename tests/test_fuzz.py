"""Property-based fuzzing of the model reader, the validator, the solver and the command line.

Whatever the input, the outcome must be a valid model or a ``slipbeam.ModelError`` (a run may also
end in ``slipbeam.ConvergenceError``) whose message is non-empty and one line. Never another
exception, never ``slipbeam.InternalError`` (a Rust panic caught by the binding), never a hang.

What is fuzzed
--------------
* random documents: nested tables and lists of random scalars (keys and words of the model file,
  random text, extreme and non-finite numbers), documents generated from the JSON Schema of the
  model file with random values, and random or corrupted text; through ``Model.from_dict``,
  ``Model.from_toml`` and ``Model.from_json``, then ``check()``;
* mutations of every example model in ``examples/*.toml``: keys deleted, types changed, values
  swapped, extreme numbers, NaN and infinities, negative and zero values, unit slips (one value
  × 1e-6 … 1e9, or the whole geometry × 1e-12 … 1e300), long lists, random strings, unknown
  keys, deep nesting. Mutants that pass ``check()`` are also run with at most 3 steps on a mesh
  of at most 4 elements per beam (``small``);
* the command line: a few mutated files (TOML or JSON) through ``python -m slipbeam check``
  and ``run``, with the standard streams as pipes, one of them closed, or stdout on
  ``/dev/full``: exit code 0, 1, 3 or 4, no ``Traceback``, no ``panicked``.

Budget, seed and hangs
----------------------
In the test suite the file runs in about 50–60 s when nothing fails (a failing test stops at its
first failure): ``max_examples`` per test below, a hypothesis deadline per example, and a
watchdog: an example that runs longer than ``SLIPBEAM_FUZZ_TIMEOUT`` seconds (default 30) kills
the process with the stack of every thread (``faulthandler``); the example being run is always
in the file named in the header line (``slipbeam-fuzz-current.txt`` in the temporary folder).
The seed is random on every run (``derandomize=False``) and printed in the header line; a
failure also prints a ``@reproduce_failure`` blob. No example database is used (hypothesis keeps
only its caches in ``.hypothesis/``, which git ignores by its own .gitignore).

Long fuzz (locally)::

    SLIPBEAM_FUZZ_EXAMPLES=5000 python3 -m pytest -q tests/test_fuzz.py

Environment variables:

* ``SLIPBEAM_FUZZ_EXAMPLES`` — examples per in-process test (the command-line test gets 1/100 of
  it, at least 20);
* ``SLIPBEAM_FUZZ_SEED`` — replay a seed printed by an earlier run (default: a fixed seed, so the
  suite is reproducible; ``random`` for a fresh one);
* ``SLIPBEAM_FUZZ_TIMEOUT`` — the watchdog [s];
* ``SLIPBEAM_FUZZ_SHRINK=1`` — shrink failing examples to minimal ones (on by default when
  ``SLIPBEAM_FUZZ_EXAMPLES`` is set; off in the test suite, where shrinking could take minutes);
* ``SLIPBEAM_FUZZ_STRICT=1`` — also require the three readers to agree (a document that one of
  ``from_dict``/``from_toml``/``from_json`` rejects must not be accepted by another, and accepted
  ones must normalise to the same spec). Off by default: it finds known differences (TOML
  ``nan``/``inf`` read as a missing value; numbers through JSON changed by one ulp).
"""

from __future__ import annotations

import copy
import faulthandler
import json
import math
import os
import random
import re
import sys
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from datetime import timedelta
from pathlib import Path
from typing import Any

import pytest
from conftest import EXAMPLES as EXAMPLES_DIR
from conftest import STREAMS, launch
from hypothesis import HealthCheck, Phase, given, seed, settings
from hypothesis import strategies as st

import slipbeam
from slipbeam import _core

ROOT = Path(__file__).resolve().parent.parent


def _example_models() -> dict[str, Path]:
    """The example files that are models (examples/ also holds other files, e.g. sweeps)."""
    found = {}
    for p in sorted(ROOT.glob("python/slipbeam/examples/*.toml")):
        try:
            slipbeam.Model.from_file(p)
        except slipbeam.ModelError:
            continue
        found[p.stem] = p
    return found


# the example models as normalised specs (every default written out: more keys to mutate)
EXAMPLES = {name: slipbeam.Model.from_file(p).spec for name, p in _example_models().items()}
EXAMPLE_TEXTS = {name: p.read_text(encoding="utf-8") for name, p in _example_models().items()}

_N = int(os.environ.get("SLIPBEAM_FUZZ_EXAMPLES", "0") or 0)
# A fixed seed in the test suite (CI is reproducible); SLIPBEAM_FUZZ_SEED=random for a fresh one.
_SEED = os.environ.get("SLIPBEAM_FUZZ_SEED", "20261214")
SEED = random.SystemRandom().randrange(2**32) if _SEED == "random" else int(_SEED)
TIMEOUT = float(os.environ.get("SLIPBEAM_FUZZ_TIMEOUT", "30"))
STRICT = os.environ.get("SLIPBEAM_FUZZ_STRICT", "") not in ("", "0")
SHRINK = os.environ.get("SLIPBEAM_FUZZ_SHRINK", "1" if _N else "") not in ("", "0")
PHASES = [Phase.explicit, Phase.reuse, Phase.generate, Phase.target, Phase.shrink]
CURRENT = Path(tempfile.gettempdir()) / "slipbeam-fuzz-current.txt"


def examples(default: int) -> int:
    """Examples for an in-process test: ``default`` in the test suite, ``SLIPBEAM_FUZZ_EXAMPLES`` if set."""
    return _N or default


def fuzz_settings(default: int, deadline: float | None = 10.0) -> settings:
    return settings(
        max_examples=examples(default),
        # shrinking a failure can take minutes: in the test suite the failing example is
        # reported as found (replay it with its seed or blob and SLIPBEAM_FUZZ_SHRINK=1)
        phases=PHASES if SHRINK else [p for p in PHASES if p is not Phase.shrink],
        deadline=None if deadline is None else timedelta(seconds=deadline),
        derandomize=False,
        database=None,
        print_blob=True,
        suppress_health_check=[
            HealthCheck.too_slow,
            HealthCheck.data_too_large,
            HealthCheck.filter_too_much,
            HealthCheck.large_base_example,
        ],
    )


@pytest.fixture(scope="module", autouse=True)
def _announce_seed(request: pytest.FixtureRequest) -> None:
    line = (
        f"slipbeam fuzz: seed {SEED} (replay: SLIPBEAM_FUZZ_SEED={SEED}), "
        f"{_N or 'default'} examples per test, current example in {CURRENT}"
    )
    reporter = request.config.pluginmanager.get_plugin("terminalreporter")
    if reporter is not None:
        reporter.write_line(line)
    print(line)


# ---------------------------------------------------------------------------------------------
# The oracle


# True while the input itself holds the \x01 that the core uses to delimit inner field paths
_INPUT_HAS_MARK = False


def _check_message(exc: BaseException) -> None:
    """An accepted error must explain itself in one non-empty line."""
    message = str(exc)
    assert message.strip(), f"{type(exc).__name__} with an empty message"
    assert "\n" not in message and "\r" not in message, f"multi-line message: {message!r}"
    if not _INPUT_HAS_MARK:
        assert "\x01" not in message, f"internal path marker leaked into the message: {message!r}"
    assert "panicked" not in message, message


def attempt(fn: Callable[[], Any], allowed: tuple[type[BaseException], ...] = (slipbeam.ModelError,)) -> Any:
    """``fn()``, or None if it raised one of ``allowed`` (never InternalError) with a clean
    message; any other exception fails the example as it is (distinct bugs stay distinct)."""
    try:
        return fn()
    except Exception as exc:
        if isinstance(exc, slipbeam.InternalError) or not isinstance(exc, allowed):
            raise
        _check_message(exc)
        return None


@contextmanager
def watchdog(example: Any) -> Iterator[None]:
    """Kills the process with every thread's stack if the block runs longer than TIMEOUT; the
    example is in CURRENT meanwhile, to reproduce a hang."""
    try:
        text = json.dumps(example, default=repr)
    except (RecursionError, ValueError):
        text = "(too deeply nested to print)"
    CURRENT.write_text(f"seed {SEED}\n{text}\n", encoding="utf-8")
    global _INPUT_HAS_MARK
    _INPUT_HAS_MARK = "\x01" in text or "\\u0001" in text
    faulthandler.dump_traceback_later(TIMEOUT, exit=True)
    try:
        yield
    finally:
        faulthandler.cancel_dump_traceback_later()


# ---------------------------------------------------------------------------------------------
# Serialisation of fuzzed documents


def depth(obj: Any) -> int:
    """Nesting depth of dicts and lists (iterative: fuzzed documents can be very deep)."""
    best, stack = 0, [(obj, 1)]
    while stack:
        o, d = stack.pop()
        if isinstance(o, dict | list | tuple):
            best = max(best, d)
            stack.extend((v, d + 1) for v in (o.values() if isinstance(o, dict) else o))
    return best


def _toml_key(k: Any) -> str:
    k = str(k)
    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else json.dumps(k, ensure_ascii=False)


def _toml_value(v: Any) -> str:
    if v is None:  # TOML has no null
        return "{}"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, dict):
        items = ", ".join(f"{_toml_key(k)} = {_toml_value(x)}" for k, x in v.items() if x is not None)
        return "{ " + items + " }" if items else "{}"
    return "[" + ", ".join(_toml_value(x) for x in v) + "]"


def to_toml(doc: dict[str, Any]) -> str:
    """A document as TOML text: one line per top-level key, inline tables below (None keys dropped)."""
    return "".join(f"{_toml_key(k)} = {_toml_value(v)}\n" for k, v in doc.items() if v is not None)


def _finite_only(obj: Any) -> bool:
    stack = [obj]
    while stack:
        o = stack.pop()
        if isinstance(o, float) and not math.isfinite(o):
            return False
        if isinstance(o, dict):
            stack.extend(o.values())
        elif isinstance(o, list | tuple):
            stack.extend(o)
    return True


def _toml_exact(obj: Any) -> bool:
    """True if TOML carries ``obj`` unchanged: no None, integers within i64."""
    stack = [obj]
    while stack:
        o = stack.pop()
        if o is None or (isinstance(o, int) and not isinstance(o, bool) and not -(2**63) <= o < 2**63):
            return False
        if isinstance(o, dict):
            stack.extend(o.values())
        elif isinstance(o, list | tuple):
            stack.extend(o)
    return True


# ---------------------------------------------------------------------------------------------
# Running a document through every entry point


def small(spec: dict[str, Any]) -> dict[str, Any]:
    """The same model with at most 3 steps (in each stage), ≤ 4 elements per beam and a few step
    cuts, so that a run takes milliseconds."""
    if depth(spec) > 300:  # invalid anyway, and too deep for copy.deepcopy
        return spec
    s = copy.deepcopy(spec)
    beam = s.get("beam")
    spans = beam.get("spans") if isinstance(beam, dict) else None
    s["mesh"] = {"elements_per_span": max(1, 4 // len(spans)) if isinstance(spans, list) and spans else 4}
    analyses = [s.get("analysis")]
    stages = s.get("stages")
    if isinstance(stages, list):
        analyses += [st.get("analysis") for st in stages if isinstance(st, dict)]
    for a in analyses:
        if not isinstance(a, dict):
            continue
        kind = a.get("type")
        steps = {"arc_length": "max_steps"}.get(kind, "steps") if isinstance(kind, str) else "steps"
        a.setdefault(steps, 3)
        for key in ("steps", "max_steps"):
            if _is_int(a.get(key)):
                a[key] = min(a[key], 3)
        newton = a.get("newton")
        if isinstance(newton, dict):
            for key, cap in (("max_iterations", 25), ("max_cuts", 4)):
                if _is_int(newton.get(key)):
                    newton[key] = min(newton[key], cap)
    contact = s.get("contact")
    if isinstance(contact, dict) and _is_int(contact.get("max_updates")):
        contact["max_updates"] = min(contact["max_updates"], 5)
    return s


def _is_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def run_small(model: slipbeam.Model) -> None:
    """Checks and runs the small version of an accepted model."""
    m = attempt(lambda: slipbeam.Model.from_dict(small(model.spec)))
    info = m and attempt(m.check)
    if not info or info["elements"] > 50:
        return
    allowed = (slipbeam.ModelError, slipbeam.ConvergenceError)
    results = attempt(m.run, allowed)
    if results is not None:
        assert results.n_steps >= 0
        attempt(results.summary, allowed)
        attempt(results.raise_if_stopped, allowed)


def exercise(doc: Any, run: bool = True) -> None:
    """Feeds ``doc`` (a dict, usually) to from_dict, from_toml and from_json, checks what they
    accept and runs the small version of what passes the check."""
    with watchdog(doc):
        readers: dict[str, slipbeam.Model | None] = {"dict": attempt(lambda: slipbeam.Model.from_dict(doc))}
        deep = depth(doc) > 400  # the test's own serialisers are recursive
        if isinstance(doc, dict) and not deep:
            readers["toml"] = attempt(lambda: slipbeam.Model.from_toml(to_toml(doc)))
        if not deep:
            text = json.dumps(doc, allow_nan=True, default=repr)
            readers["json"] = attempt(lambda: slipbeam.Model.from_json(text))
        if STRICT:
            _agree(doc, readers)
        checked = False
        for model in readers.values():
            if model is None:
                continue
            info = attempt(model.check)
            if info is not None and run and not checked:
                checked = True
                run_small(model)


def _agree(doc: Any, readers: dict[str, slipbeam.Model | None]) -> None:
    """Strict mode: the readers agree on what they accept and on the normalised spec."""
    base = readers["dict"]
    comparable = {"toml": _toml_exact(doc), "json": _finite_only(doc)}
    for name, model in readers.items():
        if name == "dict" or not comparable[name]:
            continue
        assert (model is None) == (base is None), f"from_{name} and from_dict disagree on {doc!r}"
        if model is not None and base is not None:
            assert model.spec == base.spec, f"from_{name} normalises {doc!r} differently"
    if readers.get("toml") is not None and not _finite_only(doc):
        raise AssertionError(f"from_toml accepted non-finite numbers (from_dict rejects them): {doc!r}")


# ---------------------------------------------------------------------------------------------
# Strategies

SCHEMA = json.loads(_core.schema())
DEFS = SCHEMA["$defs"]


def _schema_words() -> tuple[list[str], list[str]]:
    keys: set[str] = set()
    words: set[str] = set()
    stack: list[Any] = [SCHEMA]
    while stack:
        node = stack.pop()
        if isinstance(node, dict):
            keys.update(node.get("properties", {}))
            if isinstance(node.get("const"), str):
                words.add(node["const"])
            stack.extend(node.values())
        elif isinstance(node, list):
            stack.extend(node)
    words.update(["IPE400", "HEB 300", "HEA100", "IPE 80", "HEM600", "IPE601", "ipe400", "a", "b", "slab"])
    return sorted(keys), sorted(words)


KEYS, WORDS = _schema_words()
EXTREME_FLOATS = [
    0.0,
    -0.0,
    -1.0,
    1.0,
    0.5,
    1e-300,
    5e-324,
    -5e-324,
    1e16,
    1e300,
    -1e300,
    sys.float_info.max,
    -sys.float_info.max,
    math.nan,
    math.inf,
    -math.inf,
]
EXTREME_INTS = [
    0,
    -1,
    1,
    2,
    3,
    2**31,
    2**32,
    2**53 + 1,
    2**63 - 1,
    2**63,
    2**64,
    -(2**63),
    -(2**63) - 1,
    10**30,
]

texts = st.text(max_size=30) | st.sampled_from(WORDS) | st.sampled_from(KEYS)
keys = st.sampled_from(KEYS) | st.text(max_size=12)
numbers = (
    st.floats(allow_nan=True, allow_infinity=True)
    | st.sampled_from(EXTREME_FLOATS)
    | st.floats(min_value=-1e4, max_value=1e4)
    | st.integers(min_value=-(2**70), max_value=2**70)
    | st.sampled_from(EXTREME_INTS)
)
scalars = st.none() | st.booleans() | numbers | texts
values = st.recursive(
    scalars,
    lambda inner: st.lists(inner, max_size=6) | st.dictionaries(keys, inner, max_size=6),
    max_leaves=40,
)
documents = st.dictionaries(keys, values, max_size=12)


def _resolve(node: dict[str, Any]) -> dict[str, Any]:
    while "$ref" in node:
        node = DEFS[node["$ref"].rsplit("/", 1)[-1]]
    return node


@st.composite
def from_schema(draw: st.DrawFn, node: dict[str, Any], level: int = 0) -> Any:
    """A value of the schema ``node``, with plausible numbers, and now and then a wrong one."""
    node = _resolve(node)
    if draw(st.integers(0, 49)) == 0:  # about 2 %: anything at all
        return draw(scalars)
    alternatives = node.get("oneOf") or node.get("anyOf")
    if alternatives:
        return draw(from_schema(draw(st.sampled_from(alternatives)), level + 1))
    if "const" in node:
        return node["const"]
    kind = node.get("type")
    if isinstance(kind, list):
        kind = draw(st.sampled_from(kind))
    if kind == "object":
        required = set(node.get("required", []))
        out = {}
        for key, sub in node.get("properties", {}).items():
            if key in required or (level < 6 and draw(st.booleans())):
                out[key] = draw(from_schema(sub, level + 1))
        if draw(st.integers(0, 29)) == 0:
            out[draw(keys)] = draw(scalars)
        return out
    if kind == "array":
        low, high = node.get("minItems", 0), node.get("maxItems", 4 if level < 6 else 1)
        return [
            draw(from_schema(node.get("items", {}), level + 1)) for _ in range(draw(st.integers(low, high)))
        ]
    if kind == "number":
        return draw(
            st.sampled_from([0.0, 1.0, 2.0, 10.0, 100.0, 1000.0, 2500.0, 5000.0, -1.0, 0.001, 0.5])
            | st.floats(min_value=-1e5, max_value=1e6, allow_nan=False)
            | st.sampled_from(EXTREME_FLOATS)
        )
    if kind == "integer":
        return draw(st.integers(0, 30) | st.sampled_from(EXTREME_INTS))
    if kind == "string":
        return draw(texts)
    if kind == "boolean":
        return draw(st.booleans())
    return None


schema_documents = from_schema(SCHEMA)


# Mutations of the examples ---------------------------------------------------------------------

Path_ = tuple[Any, ...]


def _paths(obj: Any, prefix: Path_ = ()) -> list[Path_]:
    out: list[Path_] = []
    stack: list[tuple[Any, Path_]] = [(obj, prefix)]
    while stack:
        o, p = stack.pop()
        items = o.items() if isinstance(o, dict) else enumerate(o) if isinstance(o, list) else ()
        for k, v in items:
            out.append((*p, k))
            stack.append((v, (*p, k)))
    return out


#: Most nodes (dicts, lists and values, shared ones counted each time) of a mutated document.
LARGEST = 400_000


def _size(obj: Any, cap: int) -> int:
    """Nodes of ``obj`` counted as a reader walks them (a shared item once per place), up to ``cap``."""
    n, stack = 0, [obj]
    while stack and n < cap:
        o = stack.pop()
        n += 1
        if isinstance(o, dict):
            stack.extend(o.values())
        elif isinstance(o, list | tuple):
            stack.extend(o)
    return n


def _get(obj: Any, path: Path_) -> Any:
    for k in path:
        obj = obj[k]
    return obj


def _copy(v: Any) -> Any:
    """A deep copy, or ``v`` itself if it is too deeply nested for ``copy.deepcopy``."""
    return v if depth(v) > 300 else copy.deepcopy(v)


def _nest(v: Any, levels: int, as_list: bool) -> Any:
    for _ in range(levels):
        v = [v] if as_list else {"x": v}
    return v


def _scale_geometry(spec: dict[str, Any], factor: float) -> None:
    """Multiplies every position and length along the beam by ``factor`` (a whole model in the
    wrong length unit, or a beam far shorter or longer than any real one)."""

    def scale(obj: Any, key: Any) -> None:
        v = obj.get(key) if isinstance(obj, dict) else None
        if _is_number(v):
            obj[key] = v * factor
        elif isinstance(v, list):
            obj[key] = [x * factor if _is_number(x) else x for x in v]

    def items(v: Any) -> list[Any]:
        return v if isinstance(v, list) else []

    beam, connection, analysis = (spec.get(k) for k in ("beam", "connection", "analysis"))
    scale(beam, "spans")
    for support in items(spec.get("supports")):
        scale(support, "x")
    for load in items(spec.get("loads")):
        for key in ("x", "from", "to"):
            scale(load, key)
    scale(spec.get("mesh"), "element_length")
    studs = connection.get("studs") if isinstance(connection, dict) else None
    for key in ("spacing", "first", "positions"):
        scale(studs, key)
    scale(analysis.get("control") if isinstance(analysis, dict) else None, "x")


MUTATIONS = [
    "geometry",
    "delete",
    "scalar",
    "extreme",
    "negate",
    "zero",
    "scale",
    "int_float",
    "swap",
    "long_list",
    "string",
    "unknown_key",
    "nest",
    "none",
    "duplicate",
    "empty",
]


def _is_number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


@st.composite
def mutated_examples(draw: st.DrawFn) -> tuple[str, dict[str, Any]]:
    name = draw(st.sampled_from(sorted(EXAMPLES)))
    spec = copy.deepcopy(EXAMPLES[name])
    for _ in range(draw(st.integers(1, 4))):
        paths = _paths(spec)
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        parent, key = _get(spec, path[:-1]), path[-1]
        old = parent[key]
        op = draw(st.sampled_from(MUTATIONS))
        if op == "geometry":
            _scale_geometry(spec, draw(st.sampled_from([1e-12, 1e-9, 1e-6, 1e-3, 0.5, 1e3, 1e9, 1e300])))
        elif op == "delete":
            del parent[key]
        elif op == "scalar":
            parent[key] = draw(scalars)
        elif op == "extreme":
            parent[key] = draw(st.sampled_from(EXTREME_FLOATS + EXTREME_INTS))
        elif op == "negate" and _is_number(old):
            parent[key] = -old
        elif op == "zero":
            parent[key] = draw(st.sampled_from([0, 0.0, -0.0]))
        elif op == "scale" and _is_number(old):
            parent[key] = old * draw(st.sampled_from([1e-6, 1e-3, 0.1, 10.0, 1e3, 1e6, 1e9]))
        elif op == "int_float" and _is_number(old):
            parent[key] = float(old) if isinstance(old, int) else int(old) if math.isfinite(old) else old
        elif op == "swap":
            other = draw(st.sampled_from(paths))
            if other[: len(path)] != path and path[: len(other)] != other:
                other_parent = _get(spec, other[:-1])
                parent[key], other_parent[other[-1]] = other_parent[other[-1]], old
                if _size(spec, LARGEST) >= LARGEST:
                    parent[key], other_parent[other[-1]] = old, parent[key]
        elif op == "long_list":
            n = draw(st.sampled_from([0, 1, 2, 3, 50, 1000, 20000]))
            item = old[0] if isinstance(old, list) and old else old
            parent[key] = [_copy(item) for _ in range(min(n, 50))] + [item] * max(0, n - 50)
        elif op == "string":
            parent[key] = draw(texts)
        elif op == "unknown_key":
            target = old if isinstance(old, dict) else parent if isinstance(parent, dict) else spec
            target[draw(keys)] = draw(scalars)
        elif op == "nest":
            parent[key] = _nest(old, draw(st.sampled_from([1, 2, 5, 50, 200, 1200])), draw(st.booleans()))
        elif op == "none":
            parent[key] = None
        elif op == "duplicate" and isinstance(parent, list):
            parent.insert(key, _copy(old))
        elif op == "empty":
            parent[key] = draw(st.sampled_from([[], {}, ""]))
        if _size(spec, LARGEST) >= LARGEST:
            # a long list or a deep nest inside a shared item of a long list (20000 stages that are
            # one object) grows the document as the product: undo it
            if op == "duplicate" and isinstance(parent, list):
                del parent[key]
            elif op not in ("delete", "swap", "unknown_key", "geometry"):
                parent[key] = old
    return name, spec


# lone surrogates: a Python str can hold them (e.g. text decoded with errors="surrogateescape")
surrogates = st.text(alphabet=st.characters(categories=["Cs"]), min_size=1, max_size=2)


@st.composite
def corrupted_texts(draw: st.DrawFn) -> str:
    """An example file with a few text edits: cuts, insertions (now and then a lone surrogate),
    replacements, a duplicated line, truncation."""
    text = EXAMPLE_TEXTS[draw(st.sampled_from(sorted(EXAMPLE_TEXTS)))]
    for _ in range(draw(st.integers(1, 3))):
        i = draw(st.integers(0, len(text)))
        j = draw(st.integers(i, min(len(text), i + 40)))
        op = draw(st.sampled_from(["cut", "insert", "replace", "dup_line", "truncate"]))
        if op == "cut":
            text = text[:i] + text[j:]
        elif op == "insert":
            text = (
                text[:i]
                + draw(
                    st.text(max_size=10)
                    | st.sampled_from(["[", "]", '"', "=", "\n", "{", "nan"])
                    | surrogates
                )
                + text[i:]
            )
        elif op == "replace":
            text = text[:i] + draw(st.text(max_size=8)) + text[j:]
        elif op == "dup_line":
            lines = text.splitlines(keepends=True)
            k = draw(st.integers(0, max(0, len(lines) - 1)))
            text = "".join(lines[: k + 1] + lines[k:])
        else:
            text = text[:i]
    return text


# ---------------------------------------------------------------------------------------------
# Tests


@seed(SEED)
@fuzz_settings(300)
@given(doc=documents)
def test_random_documents(doc):
    """Random tables of random values: rejected (or, rarely, accepted) cleanly by every reader."""
    exercise(doc)


@seed(SEED)
@fuzz_settings(500)
@given(doc=schema_documents)
def test_schema_documents(doc):
    """Documents built from the JSON Schema with random values: they reach the field checks, the
    mechanism check and, when valid, the solver."""
    exercise(doc)


@seed(SEED)
@fuzz_settings(500)
@given(text=st.text(max_size=200) | corrupted_texts())
def test_random_text(text):
    """Random text and corrupted example files, as TOML and as JSON."""
    with watchdog(text):
        for reader in (slipbeam.Model.from_toml, slipbeam.Model.from_json):
            model = attempt(lambda reader=reader: reader(text))
            if model is not None:
                attempt(model.check)


@seed(SEED)
@fuzz_settings(1000)
@given(example=mutated_examples())
def test_mutated_examples(example):
    """Mutations of every example model; the mutants that pass check() are run (small)."""
    _, spec = example
    exercise(spec)


@seed(SEED)
@fuzz_settings(max(20, _N // 100) if _N else 20, deadline=None)
@given(
    example=mutated_examples(),
    as_json=st.booleans(),
    quiet=st.booleans(),
    stream=st.sampled_from(["pipes", *STREAMS]),
)
def test_cli_mutated_files(example, as_json, quiet, stream):
    """Mutated models as files through `check` and `run` in a subprocess, with the standard
    streams as pipes or one of them closed or on a full device (``conftest.STREAMS``)."""
    name, spec = example
    if depth(spec) > 300:
        return
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / f"{name}.{'json' if as_json else 'toml'}"
        runnable = small(spec)
        path.write_text(
            json.dumps(runnable, allow_nan=True) if as_json else to_toml(runnable), encoding="utf-8"
        )
        runs = [
            ["check", str(path)],
            ["run", str(path), "-o", str(Path(tmp) / "out")] + (["-q"] if quiet else []),
        ]
        for args in runs:
            p = launch(args, stream, ROOT, timeout=TIMEOUT)
            out = (p.stdout or "") + (p.stderr or "")
            assert p.returncode in {0, 1, 3, 4}, f"exit {p.returncode} for {args[0]} of {runnable!r}:\n{out}"
            assert "Traceback" not in out and "panicked" not in out, f"{args[0]} of {runnable!r}:\n{out}"


@seed(SEED)
@fuzz_settings(80, deadline=None)
@given(data=st.data())
def test_sweep_files(data):
    """Sweep documents, mostly valid ones with extreme or non-finite numbers in their
    distributions and values, plus mutations (keys deleted, values of the wrong type, unknown
    keys), through ``Sweep.from_dict``: a valid sweep whose sampled values are finite numbers, or
    a ``SweepError`` naming a ``sweep…`` field in one line; about one in ten also as a TOML or
    JSON file through ``slipbeam sweep FILE --dry-run``: exit 0, 2, 3 or 4 and no traceback."""
    from slipbeam.sweep import Sweep, SweepError

    extreme = st.sampled_from(
        [0, 1, -1, 2.5, 100.0, -1e5, 1e-300, 5e-324, 1e154, -1e154, 1e200, 1e300, 1e308, 1.7e308,
         -1.7e308, -1e308, math.inf, -math.inf, math.nan, 10**18, 2**63 - 1, 10**400]
    )  # fmt: skip
    numbers = (
        extreme | extreme | st.floats(allow_nan=True, allow_infinity=True) | st.integers(-(2**70), 2**70)
    )
    scalars = numbers | st.sampled_from([None, True, "abc", "", [], {}, [1, 2], {"type": "normal"}])
    keys = {"normal": ("mean", "std"), "uniform": ("low", "high"), "lognormal": ("median", "cov"),
            "lognormal ": ("mean", "sigma")}  # fmt: skip
    distribution = st.one_of(
        *(
            st.fixed_dictionaries({"type": st.just(kind.strip()), **{k: numbers for k in ks}})
            for kind, ks in keys.items()
        ),
        st.fixed_dictionaries(
            {"type": st.sampled_from(["normal", "lognormal", "uniform", "gamma"])},
            optional={k: numbers for k in ("mean", "std", "median", "cov", "sigma", "low", "high")},
        ),
    )
    paths = ["loads.0.fy", "connection.shear.k", "layers.steel.section.E", "connection.uplift.k"]
    method = data.draw(st.sampled_from(["grid", "list", "lhs", "random"]), label="method")
    sampled = method in ("lhs", "random")
    n = data.draw(st.integers(1, 3), label="parameters")
    chosen = data.draw(st.permutations(paths), label="paths")[:n]
    length = data.draw(st.integers(1, 4), label="values")
    parameters: list[dict[str, Any]] = [
        {"path": path, "distribution": data.draw(distribution, label=path)}
        if sampled
        else {"path": path, "values": data.draw(st.lists(numbers, min_size=length, max_size=length))}
        for path in chosen
    ]
    doc: dict[str, Any] = {
        "model": str(EXAMPLES_DIR / "newmark.toml"),
        "sampling": {"method": method},
        "parameters": parameters,
        "outputs": {"names": ["n_steps", "max_slip"]},
    }
    if sampled:
        doc["sampling"]["samples"] = data.draw(st.integers(1, 40), label="samples")
        doc["sampling"]["seed"] = data.draw(st.integers(0, 2**32), label="seed")
    mutants = {
        "sampling.method": st.sampled_from(["sobol", "grid", "lhs"]) | scalars,
        "sampling.samples": st.sampled_from([0, 1_000_001, 10**30, 2.5]) | scalars,
        "sampling.seed": st.integers(-(2**70), 2**70) | scalars,
        "sampling.seeed": scalars,
        "parameters": scalars,
        "model": st.sampled_from(["nope.toml", "x.txt", ""]) | scalars,
        "title": scalars,
        "extra": scalars,
        "outputs.names": st.lists(st.sampled_from(["peak_lod", "slip_at_load:-1", "event_load:", "run"]))
        | scalars,
        "outputs.point": st.fixed_dictionaries({"x": numbers}) | scalars,
        "parameters.0.path": st.sampled_from(
            ["loads.3.fy", "nope.x", "", "loads..fy", "mesh.elements_per_span"]
        )
        | scalars,
        "parameters.0.name": st.sampled_from(["run", "status", "n_steps"]) | scalars,
        "parameters.0.values": scalars,
        "parameters.0.distribution": scalars | distribution,
        "parameters.0.units": scalars,
    }
    for _ in range(data.draw(st.sampled_from([0, 0, 1, 1, 2]), label="mutations")):
        where = data.draw(st.sampled_from(sorted(mutants)), label="mutated")
        *parents, last = where.split(".")
        node: Any = doc
        for key in parents:
            node = (
                node[int(key)]
                if isinstance(node, list)
                else node.get(key)
                if isinstance(node, dict)
                else None
            )
        if isinstance(node, dict):
            if data.draw(st.booleans(), label="delete") and last in node:
                del node[last]
            else:
                node[last] = data.draw(mutants[where], label=where)
    with watchdog(doc):
        try:
            sweep = Sweep.from_dict(doc, base_dir=ROOT)
        except SweepError as exc:
            _check_message(exc)
            assert exc.field.startswith("sweep"), str(exc)
        except OSError as exc:  # the model path mutated into one that does not exist
            _check_message(exc)
        else:
            samples = sweep.samples()
            assert len(samples) == sweep.n_runs
            if sweep.method in ("lhs", "random"):
                assert all(math.isfinite(v) for row in samples for k, v in row.items() if k != "run")
        if data.draw(st.integers(0, 9), label="through the command line") != 7:
            return
        with tempfile.TemporaryDirectory() as tmp:
            as_json = data.draw(st.booleans(), label="as_json") or not _toml_exact(doc)
            path = Path(tmp) / f"sweep.{'json' if as_json else 'toml'}"
            text = json.dumps(doc, allow_nan=True) if as_json else to_toml(doc)
            path.write_text(text, encoding="utf-8")
            p = launch(["sweep", str(path), "--dry-run"], "pipes", ROOT, timeout=TIMEOUT)
            out = (p.stdout or "") + (p.stderr or "")
            assert p.returncode in {0, 2, 3, 4}, f"exit {p.returncode} for {text!r}:\n{out}"
            assert "Traceback" not in out and "panicked" not in out, f"{text!r}:\n{out}"
