"""The model-file reference (``docs/reference.md``), generated from the JSON Schema.

``python -m slipbeam._reference > docs/reference.md`` regenerates it from the schema of the
installed core (:func:`slipbeam._core.schema`, the same text as ``schema/model.schema.json``);
``tests/test_docs.py`` checks that the committed file is the generated one. Every table of the
model file gets a section with every key: its type, default (or whether it is required), allowed
values, unit and description, all taken from the schema. The narrative reference is
``docs/model-file.md``.

Units are read from the descriptions (the bracketed unit, e.g. ``[mm]``). A few keys have no unit
in their schema description because it depends on the context (a connection law is per unit
length or per stud); their units come from :data:`CONTEXT_UNITS` and are marked with † in the
output.

Examples
--------
>>> from slipbeam._reference import reference
>>> text = reference()
>>> text.startswith("# Model-file reference")
True
>>> "| `spans` |" in text
True
"""

from __future__ import annotations

import json
import re
import sys
from collections.abc import Iterator
from typing import Any

from slipbeam import _core
from slipbeam.builder import TABLE_ORDER

__all__ = ["CONTEXT_UNITS", "main", "reference"]

#: Order of the top-level keys (that of the model file and of ``docs/model-file.md``); keys not
#: listed follow in the schema's order.
TOP_ORDER = TABLE_ORDER

#: Units the schema's descriptions do not state, by (definition, variant ``type`` or "", key).
CONTEXT_UNITS: dict[tuple[str, str, str], str] = {
    ("ShearLawSpec", "linear", "k"): "N/mm² (per unit length) or N/mm (per stud)",
    ("ShearLawSpec", "elastic_plastic", "k"): "N/mm² (per unit length) or N/mm (per stud)",
    ("ShearLawSpec", "elastic_plastic", "du"): "N/mm (per unit length) or N (per stud)",
    ("ShearLawSpec", "hardening", "k"): "N/mm² (per unit length) or N/mm (per stud)",
    ("ShearLawSpec", "hardening", "kh"): "N/mm² (per unit length) or N/mm (per stud)",
    ("ShearLawSpec", "hardening", "du"): "N/mm (per unit length) or N (per stud)",
    ("ShearLawSpec", "ollgaard", "du"): "N/mm (per unit length) or N (per stud)",
    ("ShearLawSpec", "multilinear", "points"): "[mm, N/mm] (per unit length) or [mm, N] (per stud)",
    ("UpliftLawSpec", "linear", "k"): "N/mm² (per unit length) or N/mm (per stud)",
    ("UpliftLawSpec", "tension_plastic", "k"): "N/mm² (per unit length) or N/mm (per stud)",
    ("UpliftLawSpec", "tension_plastic", "vu"): "N/mm (per unit length) or N (per stud)",
    ("MaterialSpec", "steel_trilinear", "eps_sh"): "-",
    ("MaterialSpec", "concrete_ec2", "eps_c1"): "-",
    ("MaterialSpec", "concrete_ec2", "eps_cu1"): "-",
    ("MaterialSpec", "multilinear", "points"): "[-, MPa]",
    ("InteractionHardening", "", "r0"): "-",
    ("InteractionHardening", "", "hr"): "1/N (per unit length) or 1/(N·mm) (per stud)",
}

# A bracketed text is a unit when every alternative ("mm or rad") is one of these.
_UNIT = re.compile(r"^(mm|mm²|mm⁴|rad|N|N/mm|N/mm²|N·mm|MPa|1/mm|-)( per stud)?$")

Schema = dict[str, Any]


class UnsupportedSchemaError(Exception):
    """A construct of the JSON Schema this generator does not render (so the reference would be
    incomplete): the generator stops rather than leave it out."""


class _Def:
    """A named definition of the schema and the model-file paths where it is used."""

    def __init__(self, name: str, schema: Schema) -> None:
        self.name = name
        self.schema = schema
        self.paths: list[str] = []

    @property
    def kind(self) -> str:
        """``object``, ``union`` (tables told apart by ``type``), ``enum`` (strings) or
        ``either`` (a string, or the table :attr:`table` refers to)."""
        s = self.schema
        if s.get("type") == "object":
            return "object"
        if self.table is not None:
            return "either"
        variants = s.get("oneOf")
        if variants and all("const" in v for v in variants):
            return "enum"
        if variants and all(v.get("type") == "object" and "const" in _type_prop(v) for v in variants):
            return "union"
        raise UnsupportedSchemaError(f"schema definition {self.name}: unsupported shape")

    @property
    def table(self) -> str | None:
        """For ``anyOf [string, $ref]``: the name of the table referred to."""
        alts = self.schema.get("anyOf", [])
        if len(alts) == 2 and alts[0].get("type") == "string" and "$ref" in alts[1]:
            return _ref_name(alts[1]["$ref"])
        return None


def _type_prop(variant: Schema) -> Schema:
    prop: Schema = variant.get("properties", {}).get("type", {})
    return prop


def _ref_name(ref: str) -> str:
    prefix = "#/$defs/"
    if not ref.startswith(prefix):
        raise UnsupportedSchemaError(f"unsupported $ref {ref}")
    return ref[len(prefix) :]


def _one_line(text: str) -> str:
    return " ".join(text.split()).replace("|", "\\|")


def _slug(heading: str) -> str:
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = heading.lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def _number(value: float) -> str:
    text = repr(value)
    return re.sub(r"e([+-])0*(\d)", lambda m: "e" + ("-" if m.group(1) == "-" else "") + m.group(2), text)


def _toml(value: Any) -> str:
    """A default value as it would be written in the model file (inline TOML)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return _number(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, list):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    if isinstance(value, dict):
        if not value:
            return "{}"
        items = sorted(value.items(), key=lambda kv: (kv[0] != "type", kv[0]))
        return "{ " + ", ".join(f"{k} = {_toml(v)}" for k, v in items) + " }"
    raise UnsupportedSchemaError(f"default value {value!r}")


class _Reference:
    def __init__(self, schema: Schema) -> None:
        self.schema = schema
        self.defs = {name: _Def(name, s) for name, s in schema.get("$defs", {}).items()}
        self.order: list[_Def] = []  # tables, in the order of first use
        self._walk_table(schema, "", root=True)

    # --- discovery of the tables and their paths ------------------------------------------------

    @staticmethod
    def _props(table: Schema, root: bool = False) -> list[tuple[str, Schema]]:
        """Properties of a table: the tag ``type`` of a variant first, then the required keys in
        declaration order, then the others in the schema's order; the top level in the model
        file's order."""
        props: dict[str, Schema] = table.get("properties", {})
        if root:
            keys = [k for k in TOP_ORDER if k in props] + [k for k in props if k not in TOP_ORDER]
        else:
            keys = ["type"] if "const" in props.get("type", {}) else []
            keys += [k for k in table.get("required", []) if k in props and k not in keys]
            keys += [k for k in props if k not in keys]
        return [(k, props[k]) for k in keys]

    def _target(self, prop: Schema) -> tuple[_Def | None, str]:
        """The definition a property refers to (directly, through ``anyOf [ref, null]`` or as the
        items of a list) and the path suffix (``""`` or ``"[]"`` for a list)."""
        if "$ref" in prop:
            return self.defs[_ref_name(prop["$ref"])], ""
        for alt in prop.get("anyOf", []):
            if "$ref" in alt:
                return self.defs[_ref_name(alt["$ref"])], ""
        items = prop.get("items")
        if isinstance(items, dict) and "$ref" in items:
            return self.defs[_ref_name(items["$ref"])], "[]"
        return None, ""

    def _walk_table(self, table: Schema, path: str, root: bool = False) -> None:
        by_def: dict[str, list[str]] = {}
        for key, prop in self._props(table, root):
            d, suffix = self._target(prop)
            if d is not None and d.kind != "enum":
                by_def.setdefault(d.name, []).append(key + suffix)
        for name, keys in by_def.items():
            # siblings of one definition (layers.steel, layers.concrete) share one path
            key = keys[0] if len(keys) == 1 else "{" + ",".join(keys) + "}"
            self._visit(self.defs[name], f"{path}.{key}" if path else key)

    def _visit(self, d: _Def, path: str) -> None:
        if d.table is not None:
            # a string or a table: the table is documented at this path
            self._visit(self.defs[d.table], path)
            return
        if path in d.paths:
            return
        first = not d.paths
        d.paths.append(path)
        if first:
            self.order.append(d)
        if d.kind == "object":
            self._walk_table(d.schema, path)
        else:
            for variant in d.schema["oneOf"]:
                self._walk_table(variant, path)

    # --- rendering --------------------------------------------------------------------------------

    def heading(self, d: _Def) -> str:
        return f"`{d.paths[0]}`"

    def link(self, d: _Def) -> str:
        return f"[`{d.paths[0]}`](#{_slug(self.heading(d))})"

    def _describe_type(self, prop: Schema) -> tuple[str, list[tuple[str, str]]]:
        """Type text and the allowed values (value, description) of a property."""
        if "const" in prop:
            return "string", [(json.dumps(prop["const"]), "")]
        d, suffix = self._target(prop)
        if d is not None:
            if d.kind == "enum":
                variants = d.schema["oneOf"]
                values = [(json.dumps(v["const"]), _one_line(v.get("description", ""))) for v in variants]
                return ("list of strings" if suffix else "string"), values
            if d.table is not None:
                table = self.link(self.defs[d.table])
                return (
                    f"list of strings or tables ({table})" if suffix else f"string or table ({table})"
                ), []
            what = "table" if d.kind == "object" else f"table, one of {len(d.schema['oneOf'])} `type`s"
            if suffix:
                return f"list of tables ({self.link(d)})", []
            return f"{what} ({self.link(d)})", []
        types = prop.get("type")
        names = [t for t in (types if isinstance(types, list) else [types]) if t != "null"]
        if len(names) != 1:
            raise UnsupportedSchemaError(f"property type {types!r}")
        t = names[0]
        if t == "array":
            items = prop.get("items", {})
            if items.get("type") == "array":
                inner = items.get("items", {}).get("type")
                n = items.get("minItems")
                if n is None or n != items.get("maxItems") or inner != "number":
                    raise UnsupportedSchemaError(f"array items {items!r}")
                return "list of [" + ", ".join(["number"] * n) + "]", []
            inner = items.get("type")
            if inner not in ("number", "integer", "string"):
                raise UnsupportedSchemaError(f"array items {items!r}")
            return f"list of {inner}s", []
        if t == "integer":
            low = prop.get("minimum")
            return ("integer" if low is None else f"integer ≥ {low}"), []
        if t in ("number", "string", "boolean"):
            return t, []
        raise UnsupportedSchemaError(f"property type {t!r}")

    @staticmethod
    def _default(key: str, prop: Schema, required: list[str]) -> str:
        if "default" in prop:
            return f"`{_toml(prop['default'])}`"
        if key in required:
            return "**required**"
        return "—"

    def _unit(self, d_name: str, variant: str, key: str, prop: Schema) -> str:
        """The unit of a value (none for a table: its description may name its contents' units)."""
        d, _ = self._target(prop)
        if d is not None and d.kind != "enum":
            return ""
        units = []
        for text in re.findall(r"\[([^\]]*)\]", prop.get("description", "")):
            parts = [p.strip() for p in text.split(" or ")]
            if all(_UNIT.match(p) for p in parts) and text not in units:
                units.append(text)
        if units:
            return ", ".join(units)
        context = CONTEXT_UNITS.get((d_name, variant, key))
        return f"{context} †" if context else ""

    def _table(self, table: Schema, d_name: str, variant: str, root: bool = False) -> Iterator[str]:
        required = table.get("required", [])
        rows = ["| key | type | default | allowed values | unit | description |", "|---|---|---|---|---|---|"]
        enums: list[tuple[str, list[tuple[str, str]]]] = []
        for key, prop in self._props(table, root):
            kind, values = self._describe_type(prop)
            allowed = ", ".join(f"`{v}`" for v, _ in values)
            described = [(v, text) for v, text in values if text]
            if described:
                enums.append((key, described))
            unit = self._unit(d_name, variant, key, prop)
            tag = "Selects this table's keys." if "const" in prop else ""
            desc = _one_line(prop.get("description", tag))
            default = self._default(key, prop, required)
            rows.append(f"| `{key}` | {kind} | {default} | {allowed} | {unit} | {desc} |")
        yield from rows
        for key, values in enums:
            yield ""
            yield f"Values of `{key}`:"
            yield ""
            for value, text in values:
                yield f"* `{value}`: {text}"

    def render(self) -> str:
        s = self.schema
        lines = [
            "# Model-file reference",
            "",
            "Generated from the JSON Schema of the model file (`schema/model.schema.json`, printed by",
            "`slipbeam schema`) by `python -m slipbeam._reference > docs/reference.md`; do not edit by hand",
            "(a test checks that this file is the generated one). The narrative reference, with the",
            "mechanics behind the keys, is [model-file.md](model-file.md); the Python builder writes the",
            "same tables ([builder.md](builder.md)).",
            "",
            "Units: N, mm, MPa. A model is one TOML or JSON document (or a Python dict) with the tables",
            "below. Columns: **default** is the value used when the key is left out, **required** a key",
            "that must be given, and — a key that may be left out with no fixed default (its description",
            "says what happens; in JSON, `null` is the same as leaving it out). A path `a.{b,c}` stands",
            "for the tables `a.b` and `a.c`, which have the same keys; `[]` marks each entry of a list",
            "(TOML `[[supports]]`, or a list of inline tables). A table whose `type` selects its keys",
            "(a section, a material, a law, a load, an analysis) has one key table per `type`. Units",
            "marked † are not stated in the schema: they depend on whether the connection is given per",
            "unit length or per stud (`connection.studs`), or are dimensionless. No unit: a count, a",
            "string, a table, or a dimensionless number (factors, tolerances relative to a norm).",
            "",
            "Numbering: every index counts from 0 — stages (`Model.run(save_after=)`, `--save-after`),",
            "and in the results steps, nodes, integration points, elements, connectors, restraints and",
            "fibres, in Python, the Parquet and CSV tables, the summaries and the messages alike",
            "([output-folders.md](output-folders.md)).",
            "",
            "## Contents",
            "",
            "* [Top level](#top-level)",
        ]
        for d in self.order:
            depth = d.paths[0].count(".")
            lines.append(f"{'  ' * (depth + 1)}* {self.link(d)}")
        lines += ["", "## Top level", ""]
        if s.get("description"):
            lines += [_one_line(s["description"]), ""]
        lines += list(self._table(s, "", "", root=True))
        for d in self.order:
            lines += ["", f"## {self.heading(d)}", ""]
            if d.schema.get("description"):
                lines += [_one_line(d.schema["description"]), ""]
            if len(d.paths) > 1:
                lines += ["Used at " + ", ".join(f"`{p}`" for p in d.paths) + ".", ""]
            if d.kind == "object":
                lines += list(self._table(d.schema, d.name, ""))
                continue
            variants = d.schema["oneOf"]
            lines.append("One of (by `type`):")
            lines.append("")
            heads = []
            for v in variants:
                const = _type_prop(v)["const"]
                head = f"{self.heading(d)} with `type = {json.dumps(const)}`"
                heads.append(head)
                lines.append(f"* [`{const}`](#{_slug(head)}): {_one_line(v.get('description', ''))}")
            for v, head in zip(variants, heads, strict=True):
                lines += ["", f"### {head}", ""]
                if v.get("description"):
                    lines += [_one_line(v["description"]), ""]
                lines += list(self._table(v, d.name, _type_prop(v)["const"]))
        return "\n".join(lines) + "\n"


def reference(schema: str | Schema | None = None) -> str:
    """The Markdown reference of the model file.

    Parameters
    ----------
    schema : str or dict, optional
        The JSON Schema (text or parsed); default the installed core's
        (:func:`slipbeam._core.schema`).

    Returns
    -------
    str
        The text of ``docs/reference.md``.

    Raises
    ------
    UnsupportedSchemaError
        If the schema uses a construct the generator does not know (extend it rather than let
        the reference leave something out).
    """
    if schema is None:
        schema = _core.schema()
    doc = json.loads(schema) if isinstance(schema, str) else schema
    return _Reference(doc).render()


def main() -> None:
    """Writes the reference to standard output (UTF-8)."""
    sys.stdout.buffer.write(reference().encode("utf-8"))


if __name__ == "__main__":  # pragma: no cover
    main()
