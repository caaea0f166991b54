"""The expressions and text templates of the study files (``docs/validation-studies.md``).

An expression is a restricted Python expression over the names of a study: names, numbers and
strings, arithmetic, comparisons, ``and``/``or``/``not``, ``x if c else y``, list, tuple and
dict literals, comprehensions, f-strings, ``a[b]``, ``a.b`` (on a dict: the key ``b``; on a run:
:data:`ATTRIBUTES` only) and calls of a *name* (a function of :data:`FUNCTIONS` or one the study
names). Nothing else: no imports, no methods, no private attributes, no assignment, no lambda.
:func:`check` refuses any other syntax before anything runs (:func:`evaluate` refuses it too),
so a study file cannot run code other than the functions it is given.

A template is text with placeholders ``{{ expression }}`` or ``{{ expression | format }}`` (a
Python format spec: ``.2f``, ``+.1f``, ``.2e``); ``None`` renders as ``—``.
"""

from __future__ import annotations

import ast
import math
import operator
import re
from collections.abc import Callable, Iterator, Mapping
from typing import Any

import numpy as np


class ExprError(ValueError):
    """An expression or template that is not allowed or cannot be evaluated."""


def _fmt(value: Any, spec: str = "") -> str:
    return "—" if value is None else format(value, spec)


#: The functions every expression may call, besides those of the study.
FUNCTIONS: dict[str, Callable[..., Any]] = {
    **{f.__name__: f for f in (abs, min, max, len, all, any, sum, sorted, list, dict, round, str)},
    **{f.__name__: f for f in (float, int, zip, range, enumerate)},
    "isfinite": math.isfinite,
    "mean": lambda xs: float(np.mean(list(xs))),
    "join": lambda items, sep=", ": sep.join(str(i) for i in items),
    "values": lambda d: list(d.values()),
    "omit": lambda d, *keys: {k: v for k, v in d.items() if k not in keys},
    "removesuffix": str.removesuffix,
    "fmt": _fmt,
}
#: Attributes an expression may read on objects that are not dicts (a run of the study).
ATTRIBUTES = frozenset({"label", "iterations", "seconds"})

_BINARY: dict[type, Callable[[Any, Any], Any]] = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.FloorDiv: operator.floordiv,
    ast.Mod: operator.mod,
    ast.BitOr: operator.or_,  # dict | dict
}
_UNARY: dict[type, Callable[[Any], Any]] = {
    ast.USub: operator.neg,
    ast.UAdd: operator.pos,
    ast.Not: operator.not_,
}
_COMPARE: dict[type, Callable[[Any, Any], Any]] = {
    ast.Eq: operator.eq,
    ast.NotEq: operator.ne,
    ast.Lt: operator.lt,
    ast.LtE: operator.le,
    ast.Gt: operator.gt,
    ast.GtE: operator.ge,
    ast.Is: operator.is_,
    ast.IsNot: operator.is_not,
    ast.In: lambda a, b: a in b,
    ast.NotIn: lambda a, b: a not in b,
}
_ALLOWED = (
    *(ast.Expression, ast.Constant, ast.Name, ast.Load, ast.Store, ast.Attribute, ast.Subscript),
    *(ast.BinOp, ast.UnaryOp, ast.BoolOp, ast.And, ast.Or, ast.Compare, ast.IfExp, ast.Call, ast.keyword),
    *(ast.List, ast.Tuple, ast.Dict, ast.ListComp, ast.GeneratorExp, ast.DictComp, ast.comprehension),
    *(ast.JoinedStr, ast.FormattedValue, *_BINARY, *_UNARY, *_COMPARE),
)


def check(text: str) -> ast.Expression:
    """The parsed expression ``text``; raises :class:`ExprError` for syntax outside the subset."""
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        raise ExprError(f"{text.strip()!r}: not an expression ({exc.msg})") from None
    for node in ast.walk(tree):
        bad = None
        if not isinstance(node, _ALLOWED):
            bad = type(node).__name__
        elif isinstance(node, ast.Attribute) and node.attr.startswith("_"):
            bad = f"the private attribute {node.attr!r}"
        elif isinstance(node, ast.Call) and not isinstance(node.func, ast.Name):
            bad = "a call of anything but a name (a method)"
        elif (isinstance(node, ast.keyword) and node.arg is None) or (
            isinstance(node, ast.Dict) and None in node.keys
        ):
            bad = "** unpacking"
        elif isinstance(node, ast.FormattedValue) and node.conversion != -1:
            bad = "a conversion (!r, !s) in an f-string"
        elif isinstance(node, ast.comprehension) and node.is_async:
            bad = "async"
        if bad:
            raise ExprError(f"{text.strip()!r}: {bad} is not allowed in a study expression")
    return tree


def _item(obj: Any, key: Any, text: str) -> Any:
    if isinstance(obj, Mapping):
        if key in obj:
            return obj[key]
        raise ExprError(f"{text}: no {key!r} (there are: {', '.join(map(str, obj))})")
    try:
        return obj[key]
    except (IndexError, KeyError, TypeError) as exc:
        raise ExprError(f"{text}: cannot take [{key!r}] of {type(obj).__name__}: {exc}") from None


def _bind(target: ast.AST, value: Any, ns: dict[str, Any], text: str) -> None:
    if isinstance(target, ast.Name):
        ns[target.id] = value
    elif isinstance(target, ast.Tuple):
        items = list(value)
        if len(items) != len(target.elts):
            raise ExprError(f"{text}: cannot unpack {len(items)} values into {len(target.elts)} names")
        for t, v in zip(target.elts, items, strict=True):
            _bind(t, v, ns, text)
    else:
        raise ExprError(f"{text}: a 'for' binds names only")


def _loop(gens: list[ast.comprehension], ns: Mapping[str, Any], text: str) -> Iterator[dict[str, Any]]:
    """The namespaces of the iterations of comprehension clauses ``gens``."""
    first, rest = gens[0], gens[1:]
    for item in _eval(first.iter, ns, text):
        inner = dict(ns)
        _bind(first.target, item, inner, text)
        if all(_eval(c, inner, text) for c in first.ifs):
            yield from (_loop(rest, inner, text) if rest else [inner])


def _eval(node: ast.AST, ns: Mapping[str, Any], text: str) -> Any:
    ev = lambda n: _eval(n, ns, text)  # noqa: E731
    if isinstance(node, ast.Expression):
        return ev(node.body)
    if isinstance(node, ast.Constant):
        return node.value
    if isinstance(node, ast.Name):
        if node.id in ns:
            return ns[node.id]
        if node.id in FUNCTIONS:
            return FUNCTIONS[node.id]
        raise ExprError(f"{text}: unknown name {node.id!r}")
    if isinstance(node, ast.Attribute) and not node.attr.startswith("_"):
        obj = ev(node.value)
        if isinstance(obj, Mapping):
            return _item(obj, node.attr, text)
        if node.attr in ATTRIBUTES and hasattr(obj, node.attr):
            return getattr(obj, node.attr)
        raise ExprError(f"{text}: no attribute {node.attr!r} on {type(obj).__name__}")
    if isinstance(node, ast.Subscript):
        return _item(ev(node.value), ev(node.slice), text)
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        return _BINARY[type(node.op)](ev(node.left), ev(node.right))
    if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
        return _UNARY[type(node.op)](ev(node.operand))
    if isinstance(node, ast.BoolOp):
        out: Any = None
        for v in node.values:
            out = ev(v)
            if bool(out) != isinstance(node.op, ast.And):
                return out
        return out
    if isinstance(node, ast.Compare):
        left, result = ev(node.left), True
        for op, right_node in zip(node.ops, node.comparators, strict=True):
            right = ev(right_node)
            result = _COMPARE[type(op)](left, right)
            if len(node.ops) == 1:
                return result  # may be an array: grid[grid <= w]
            if not result:
                return False
            left = right
        return result
    if isinstance(node, ast.IfExp):
        return ev(node.body) if ev(node.test) else ev(node.orelse)
    if isinstance(node, ast.List | ast.Tuple):
        return [ev(e) for e in node.elts]
    if isinstance(node, ast.Dict) and None not in node.keys:
        return {ev(k): ev(v) for k, v in zip(node.keys, node.values, strict=True)}
    if isinstance(node, ast.ListComp | ast.GeneratorExp):
        return [_eval(node.elt, inner, text) for inner in _loop(node.generators, ns, text)]
    if isinstance(node, ast.DictComp):
        return {
            _eval(node.key, i, text): _eval(node.value, i, text) for i in _loop(node.generators, ns, text)
        }
    if isinstance(node, ast.JoinedStr):
        return "".join(str(ev(v)) if isinstance(v, ast.Constant) else ev(v) for v in node.values)
    if isinstance(node, ast.FormattedValue) and node.conversion == -1:
        return _fmt(ev(node.value), ev(node.format_spec) if node.format_spec else "")
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
        fn = ev(node.func)
        if not callable(fn) or (isinstance(fn, type) and fn not in FUNCTIONS.values()):
            raise ExprError(f"{text}: {node.func.id!r} is not a function")
        kwargs = {k.arg: ev(k.value) for k in node.keywords if k.arg is not None}
        return fn(*[ev(a) for a in node.args], **kwargs)
    raise ExprError(f"{text}: {type(node).__name__} is not allowed in a study expression")


def evaluate(text: str, ns: Mapping[str, Any]) -> Any:
    """The value of the expression ``text`` with the names of ``ns``."""
    tree = check(text)
    try:
        return _eval(tree, ns, repr(text.strip()))
    except ExprError:
        raise
    except (ArithmeticError, LookupError, TypeError, ValueError) as exc:
        raise ExprError(f"{text.strip()!r}: {type(exc).__name__}: {exc}") from None


def loop_names(each: str) -> list[str]:
    """The names ``each`` (``"k, row in enumerate(rows)"``) binds: ``["k", "row"]``."""
    comp = check(f"[0 for {each}]").body
    assert isinstance(comp, ast.ListComp)
    return [n.id for g in comp.generators for n in ast.walk(g.target) if isinstance(n, ast.Name)]


def iterate(each: str, ns: Mapping[str, Any]) -> Iterator[dict[str, Any]]:
    """The namespaces of ``each`` = ``"NAMES in EXPRESSION"`` (``"n in MESHES"``,
    ``"k, row in enumerate(rows)"``): ``ns`` with the names bound, one per item."""
    tree = check(f"[0 for {each}]")
    comp = tree.body
    assert isinstance(comp, ast.ListComp)
    try:
        yield from _loop(comp.generators, ns, repr(each))
    except (ArithmeticError, LookupError, TypeError, ValueError) as exc:
        raise ExprError(f"{each!r}: {type(exc).__name__}: {exc}") from None


_PLACEHOLDER = re.compile(r"\{\{(.*?)\}\}", re.DOTALL)
_SPEC = re.compile(r"\s*[<>^=]?[-+ ]?#?0?\d*[,_]?(\.\d+)?[bcdeEfFgGnosxX%]?\s*")


def _split(body: str) -> tuple[str, str]:
    """(expression, format spec) of a placeholder's text: the part after the last ``|`` is
    the format if it reads as one (``x | .2f``), else ``|`` is part of the expression."""
    head, bar, tail = body.rpartition("|")
    return (head, tail.strip()) if bar and tail.strip() and _SPEC.fullmatch(tail) else (body, "")


def placeholders(template: str) -> list[str]:
    """The expressions of the placeholders of ``template``."""
    return [_split(m)[0] for m in _PLACEHOLDER.findall(template)]


def value_of(template: str, ns: Mapping[str, Any]) -> Any:
    """A template that is exactly one placeholder gives its value itself (``"{{ n }}"``: an
    integer stays an integer); any other string is rendered (:func:`render`)."""
    m = _PLACEHOLDER.fullmatch(template.strip())
    if m and not _split(m.group(1))[1]:
        return evaluate(m.group(1), ns)
    return render(template, ns)


def render(template: str, ns: Mapping[str, Any]) -> str:
    """``template`` with every ``{{ expression | format }}`` replaced by its formatted value."""

    def one(m: re.Match[str]) -> str:
        text, spec = _split(m.group(1))
        value = evaluate(text, ns)
        try:
            return _fmt(value, spec)
        except (TypeError, ValueError) as exc:
            raise ExprError(f"{{{{{m.group(1)}}}}}: cannot format {value!r} with {spec!r}: {exc}") from None

    return _PLACEHOLDER.sub(one, template)
