"""The Python model builder (slipbeam.builder) writes the same spec as the model file.

References: the example files themselves (the builder must reproduce their normalised spec
exactly), the Newmark (1951) closed form w(L/2) = 4.129711 mm, |s(0)| = 0.4873976 mm for
P = 100 kN (theory.md §8.4; independent of the builder), and the core's own error messages.
"""

import doctest
import importlib
import json
import pickle
import pkgutil
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES

import slipbeam
from slipbeam import builder
from slipbeam.builder import (
    HEB,
    IPE,
    Beam,
    BuilderTypeError,
    catalogue,
    concrete_ec2,
    concrete_popovics,
    deck_slab,
    elastic,
    elastic_plastic,
    elastic_section,
    fibre,
    fibres,
    hardening,
    i_section,
    isotropic_hardening,
    linear,
    multilinear,
    ollgaard,
    rebar,
    rectangle,
    steel_bilinear,
    steel_trilinear,
    stud_deck,
    stud_rows,
    tension_plastic,
    time_dependent,
    zone,
)
from slipbeam.results import NODE_FIELDS, POINT_FIELDS

ROOT = Path(__file__).resolve().parent.parent


def newmark() -> Beam:
    """examples/newmark.toml, call by call."""
    beam = Beam([5000.0], title="Newmark 1951 worked example: 5 m span, k = 100 N/mm², P = 100 kN")
    beam.steel(elastic_section(E=210000.0, A=8446.0, I=2.313e8), h=200.0)
    beam.slab(elastic_section(E=30000.0, A=80000.0, I=6.6666667e7), h=50.0)
    beam.connect(shear=linear(100.0), uplift=linear(1.0e6))
    beam.support(0.0, layer="steel", type="pin")
    beam.support(5000.0, layer="steel", type="roller")
    beam.point_load(2500.0, layer="concrete", fy=-100.0e3)
    beam.mesh(elements_per_span=16)
    beam.element(axial="quadratic", rule="gauss_lobatto", points=5)
    return beam


def two_span() -> Beam:
    """examples/two_span.toml: the middle support is the pin."""
    beam = Beam.continuous(
        [5000.0, 5000.0], pinned=1, title="Two-span continuous beam, 2 x 5 m, q = 20 N/mm, k = 100 N/mm²"
    )
    beam.steel(elastic_section(E=210000.0, A=8446.0, I=2.313e8), h=200.0)
    beam.slab(elastic_section(E=30000.0, A=80000.0, I=6.6666667e7), h=50.0)
    beam.connect(shear=linear(100.0), uplift=linear(1.0e9))
    beam.uniform_load(-20.0)
    beam.mesh(elements_per_span=16)
    return beam


def pi4() -> Beam:
    """examples/pi4.toml."""
    bar = steel_bilinear(E=200000.0, fy=500.0, Eh=2000.0)
    beam = Beam.simply_supported(
        5000.0, title="PI4 (reconstructed materials and connection), DB element, 12 elements"
    )
    beam.steel(IPE(400), steel_bilinear(E=210000.0, fy=240.0, Eh=1050.0))
    beam.slab(
        rectangle(800.0, 100.0, layers=20),
        concrete_ec2(35.0, Ecm=32000.0, fct=2.7, tension="softening", regularisation="none"),
        rebars=[rebar(628.0, 25.0, bar), rebar(628.0, 75.0, bar)],
    )
    beam.connect(
        shear=elastic_plastic(100.0e3, du=102.0e3),
        uplift=tension_plastic(50.0e3, vu=127.6e3),
        studs=stud_rows(400.0, per_row=1, first=200.0, placement="smeared"),
    )
    beam.point_load(2500.0, layer="concrete", fy=-1.0)
    beam.mesh(elements_per_span=12)
    beam.element(axial="linear", rule="gauss_lobatto", points=5)
    beam.displacement_control(x=2500.0, layer="concrete", dof="v", target=-50.0, steps=100)
    beam.contact(tolerance=1.0e-3, points="nodes")
    return beam


@pytest.mark.parametrize(("make", "name"), [(newmark, "newmark"), (two_span, "two_span"), (pi4, "pi4")])
def test_builder_gives_the_spec_of_the_example_file(make, name):
    from_file = slipbeam.Model.from_file(EXAMPLES / f"{name}.toml").to_dict()
    assert make().build().to_dict() == from_file


def test_builder_dict_holds_only_what_was_given():
    """No invented defaults: keys left out are absent, so the core applies its own."""
    beam = Beam.simply_supported(5000.0)
    beam.steel(IPE(400), steel_bilinear(E=210e3, fy=240))
    beam.slab(rectangle(800, 100), concrete_ec2(35))
    beam.connect(elastic_plastic(100e3, du=102e3), tension_plastic(50e3, vu=127e3), studs=stud_rows(400))
    beam.point_load(2500.0, fy=-1.0)
    assert beam.to_dict() == {
        "beam": {"spans": [5000.0]},
        "layers": {
            "steel": {
                "section": {
                    "type": "catalogue",
                    "name": "IPE400",
                    "material": {"type": "steel_bilinear", "E": 210e3, "fy": 240.0},
                }
            },
            "concrete": {
                "section": {
                    "type": "rectangle",
                    "width": 800.0,
                    "depth": 100.0,
                    "material": {"type": "concrete_ec2", "fcm": 35.0},
                }
            },
        },
        "connection": {
            "shear": {"type": "elastic_plastic", "k": 100e3, "du": 102e3},
            "uplift": {"type": "tension_plastic", "k": 50e3, "vu": 127e3},
            "studs": {"spacing": 400.0},
        },
        "supports": [{"x": 0.0, "type": "pin"}, {"x": 5000.0, "type": "roller"}],
        "loads": [{"type": "point", "x": 2500.0, "fy": -1.0}],
    }
    spec = beam.build().to_dict()  # the core's defaults, filled in by the core
    assert spec["connection"]["studs"] == {"per_row": 1, "spacing": 400.0, "placement": "smeared"}
    assert spec["layers"]["concrete"]["section"]["layers"] == 20


def _same_results(a: slipbeam.Results, b: slipbeam.Results) -> None:
    assert a.n_steps == b.n_steps > 0
    assert np.array_equal(a.load_factor, b.load_factor)
    assert np.array_equal(a.x, b.x)
    for step in range(a.n_steps):
        for f in NODE_FIELDS:
            assert np.array_equal(a.node_values(f, step), b.node_values(f, step)), (f, step)
        for f in POINT_FIELDS:
            assert np.array_equal(a.point_values(f, step), b.point_values(f, step)), (f, step)


@pytest.mark.parametrize("make", [newmark, two_span, pi4])
def test_toml_text_of_the_builder_runs_identically(make):
    beam = make()
    direct = beam.build().run()
    via_toml = slipbeam.Model.from_toml(beam.to_toml()).run()
    assert direct.completed
    _same_results(direct, via_toml)


def test_save_writes_a_model_file(tmp_path):
    beam = pi4()
    for name in ("pi4.toml", "pi4.json"):
        path = beam.save(tmp_path / name)
        assert slipbeam.Model.from_file(path).to_dict() == beam.build().to_dict()
    assert json.loads(beam.to_json()) == beam.build().to_dict()


def test_newmark_built_in_python_matches_the_closed_form():
    """Newmark, Siess & Viest (1951): 4.129711 mm at mid-span, end slip ∓0.4873976 mm (the FE
    model's finite uplift stiffness 1e6 N/mm² changes them by < 0.1 %)."""
    beam = Beam.simply_supported(5000.0)
    beam.steel(elastic_section(E=210e3, A=8446.0, I=2.313e8), h=200.0)
    beam.slab(elastic_section(E=30e3, A=800 * 100.0, I=800 * 100.0**3 / 12), h=50.0)
    beam.connect(shear=linear(100.0), uplift=linear(1e6))
    beam.point_load(2500.0, fy=-100e3)
    r = beam.run()
    assert r.deflection(2500.0) == pytest.approx(4.129711, rel=1e-4)
    assert r.node_values("slip")[0] == pytest.approx(-0.4873976, rel=2e-3)
    assert r.node_values("slip")[-1] == pytest.approx(0.4873976, rel=2e-3)


def test_two_span_continuous_beam_matches_the_closed_form():
    """analytical::two_span (examples/two_span.toml): R_end = 38 023.77 N, R_mid = 123 952.47 N."""
    r = two_span().run()
    rv = {q["x"]: q["value"] for q in r.reactions() if q["dof"] == "v"}
    assert rv[0.0] == pytest.approx(38023.767, rel=1e-3)
    assert rv[5000.0] == pytest.approx(123952.465, rel=1e-3)


def test_stud_geometry_derives_the_strength():
    """d = 19, h = 100, f_u = 450 with the slab's f_cm = 35, E_cm = 32 000: D_u from EN 1994-1-1
    (slipbeam.studs.ec4, tested against the code's formula in test_studs.py)."""
    beam = pi4()
    beam.connect(
        shear=elastic_plastic(100e3),
        uplift=tension_plastic(50e3, vu=127.6e3),
        studs=stud_rows(400.0, first=200.0, d=19.0, h=100.0, fu=450.0),
    )
    assert beam.to_dict()["connection"]["studs"] == {
        "spacing": 400.0,
        "first": 200.0,
        "stud": {"d": 19.0, "h": 100.0, "fu": 450.0},
    }
    notes = beam.build().check()["notes"]
    du = slipbeam.studs.ec4(d=19.0, h_sc=100.0, fu=450.0, fck=35.0, ecm=32000.0)
    assert any(n.startswith(f"connection.shear.du = {du:.0f} N per stud") for n in notes), notes


def test_bad_value_gives_the_core_error_naming_the_field():
    beam = newmark()
    beam.steel(elastic_section(E=-1.0, A=8446.0, I=2.313e8), h=200.0)
    with pytest.raises(slipbeam.ModelError) as info:
        beam.build()  # checked at build, not only at run
    assert not isinstance(info.value, BuilderTypeError)
    assert info.value.issues == [("layers.steel.section.E", "must be a finite number > 0 [MPa], got -1")]
    beam.steel(catalogue("IPE401", material=elastic(210e3)))
    with pytest.raises(slipbeam.ModelError, match=r'layers\.steel\.section\.name: unknown section "IPE401"'):
        beam.build()
    beam = newmark()
    beam.update({"loads": [{"type": "point", "x": 1.0, "q": 1}]})
    with pytest.raises(slipbeam.ModelError, match=r"loads\[0\]\.q: unknown field `q`"):
        beam.build()


def test_mechanism_is_reported_at_build():
    beam = newmark()
    beam.update({"supports": []})
    beam.roller(0.0)
    beam.roller(5000.0)
    with pytest.raises(slipbeam.ModelError, match="can move horizontally"):
        beam.build()
    beam.build(check=False)  # parses; the mechanism is found when checked or run


@pytest.mark.parametrize(
    ("call", "where", "message"),
    [
        (lambda: Beam(spans=["5000"]), "beam.spans[0]", "must be a number, got '5000' (str)"),
        (lambda: Beam(spans="5000"), "beam.spans", "must be a list of numbers, got '5000' (str)"),
        (lambda: Beam(5000.0, title=3), "title", "must be a string, got 3 (int)"),
        (lambda: newmark().pin("0"), "supports[2].x", "must be a number, got '0' (str)"),
        (lambda: newmark().point_load(2500.0, fy="-1"), "loads[1].fy", "must be a number, got '-1' (str)"),
        (
            lambda: newmark().uniform_load(-1.0, constant=1),
            "loads[1].constant",
            "must be True or False, got 1 (int)",
        ),
        (lambda: newmark().mesh(12.0), "mesh.elements_per_span", "must be a whole number, got 12.0 (float)"),
        (lambda: newmark().mesh(True), "mesh.elements_per_span", "must be a whole number, got True (bool)"),
        (
            lambda: newmark().displacement_control(x=None, target=-50.0),
            "analysis.control.x",
            "must be a number, got None (NoneType)",
        ),
        (lambda: newmark().support(0.0, restrain="uv"), "supports[2].restrain", "must be a list of strings"),
        (lambda: steel_bilinear(E="210e3", fy=240), "steel_bilinear(E=...)", "must be a number"),
        (lambda: concrete_ec2(fcm="C30/37"), "concrete_ec2(fcm=...)", "must be a number"),
        (lambda: IPE(400.0), "IPE(size=...)", "must be a whole number such as 400"),
        (lambda: stud_rows(400, per_row=1.5), "stud_rows(per_row=...)", "must be a whole number"),
        (lambda: multilinear([[0.5, "x"]]), "multilinear(points=...)[0][1]", "must be a number"),
        (lambda: newmark().steel("IPE400"), "layers.steel.section", "use a helper such as IPE(400)"),
        (lambda: newmark().connect(100.0, linear(1e6)), "connection.shear", "must be a table (a dict)"),
        (
            lambda: newmark().steel(IPE(400, material=elastic(210e3)), elastic(200e3)),
            "layers.steel.section.material",
            "given twice",
        ),
        (
            lambda: newmark().steel(elastic_section(E=1.0, A=1.0, I=1.0), h=200, material={"E": object()}),
            "layers.steel.section.material.E",
            "cannot be written to a model file",
        ),
    ],
)
def test_type_errors_are_reported_at_the_call(call, where, message):
    with pytest.raises(BuilderTypeError) as info:
        call()
    err = info.value
    assert isinstance(err, TypeError)
    assert isinstance(err, slipbeam.ModelError)
    assert err.issues[0][0] == where
    assert str(err).startswith(f"{where}: ")
    assert message in str(err)
    # raised by the builder (the package slipbeam/builder/), not the core
    assert Path(info.traceback[-1].path).parent == Path(builder.__file__).parent
    assert pickle.loads(pickle.dumps(err)).issues == err.issues


def test_numpy_values_are_stored_as_python_values():
    beam = Beam.continuous(np.array([5000.0, 5000.0]))
    beam.mesh(elements_per_span=np.int64(8))
    beam.steel(elastic_section(E=np.float32(210e3), A=np.float64(8446.0), I=2.313e8), h=np.int32(200))
    beam.slab(rectangle(800, 100), {"type": "elastic", "E": np.float32(30e3)}, h=50.0)
    beam.connect(linear(100.0), linear(1e9), studs=stud_rows(positions=np.linspace(100.0, 9900.0, 50)))
    spec = beam.to_dict()
    assert spec["beam"]["spans"] == [5000.0, 5000.0]
    assert type(spec["mesh"]["elements_per_span"]) is int
    assert type(spec["layers"]["steel"]["h"]) is float
    assert type(spec["layers"]["concrete"]["section"]["material"]["E"]) is float
    assert spec["connection"]["studs"]["positions"][-1] == 9900.0
    json.dumps(spec)  # plain JSON values
    slipbeam.Model.from_dict(spec)


def test_helpers_return_copies():
    bar = steel_bilinear(E=200e3, fy=500.0)
    beam = newmark()
    beam.slab(rectangle(800, 100, material=concrete_ec2(30)), rebars=[rebar(600, 30, bar)])
    bar["fy"] = 1.0
    assert beam.to_dict()["layers"]["concrete"]["section"]["rebars"][0]["material"]["fy"] == 500.0
    spec = beam.to_dict()
    spec["beam"]["spans"].append(1.0)
    assert beam.spans == [5000.0]


def test_update_merges_tables():
    beam = pi4()
    beam.update({"analysis": {"newton": {"max_cuts": 12}}, "element": {"axial": "quadratic"}})
    spec = beam.to_dict()
    assert spec["analysis"]["newton"] == {"max_cuts": 12}
    assert spec["analysis"]["target"] == -50.0
    assert spec["element"] == {"axial": "quadratic", "integration": {"rule": "gauss_lobatto", "points": 5}}


def test_continuous_supports():
    beam = Beam.continuous([4000.0, 6000.0, 4000.0])
    assert beam.to_dict()["supports"] == [
        {"x": 0.0, "type": "pin"},
        {"x": 4000.0, "type": "roller"},
        {"x": 10000.0, "type": "roller"},
        {"x": 14000.0, "type": "roller"},
    ]
    assert Beam.continuous([1.0, 1.0], pinned=-1).to_dict()["supports"][2]["type"] == "pin"
    with pytest.raises(IndexError, match="support index 0–2, got 3"):
        Beam.continuous([1.0, 1.0], pinned=3)


def _kitchen_sinks() -> list[Beam]:
    """Models that together give every key of the model file (not all valid to run)."""
    a = pi4()
    dims = {"h": 400, "b": 180, "tw": 8.6, "tf": 13.5, "r": 21, "flange_layers": 4, "web_layers": 16}
    flange = steel_trilinear(E=200e3, fy=380, eps_sh=0.015, Esh=4000, fu=530)
    web = steel_trilinear(E=200e3, fy=340, eps_sh=0.015, Esh=4000, fu=500)
    a.steel(
        i_section(**dims, flange_material=flange, web_material=web),
        steel_trilinear(E=200e3, grade="S355", thickness=13.5, eps_sh=0.015, Esh=4000),
        h=200.0,
    )
    a.slab(
        rectangle(
            800,
            100,
            layers=20,
            material=concrete_ec2(fck=22, eps_c1=0.002, eps_cu1=0.0035, residual=0.2, Gf=0.13, Gfc=48.0),
        )
    )
    a.connect(
        shear=hardening(100e3, kh=1e3, du=100e3),
        uplift=tension_plastic(50e3, vu=100e3),
        fracture={"slip": 6.0, "drop": 0.6, "residual": 0.0},
        studs=stud_rows(
            per_row=2,
            positions=[100.0, 4900.0],
            placement="discrete",
            d=19,
            h=100,
            dh=32,
            fu=450,
            fc=30,
            ec=33e3,
            shear_strength="ec4",
            gamma_v=1.25,
            psi=1.4,
            deck=stud_deck("transverse", 150.0, 80.0, nr=1, kt_max=0.85),
        ),
        model="coupled",
        hardening=isotropic_hardening(0.8, 5.0),
    )
    a.contact(method="penalty", penalty=1e5, tolerance=1e-3, max_updates=25, points="integration_points")
    a.output(fields=["points", "connectors", "contact", "fibers"], every=2)
    a.fixed(0.0, layer="both")
    a.uniform_load(-1.0, from_=0.0, to=5000.0, layer="steel", constant=True)
    a.point_load(2500.0, fx=1.0, fy=-1.0, m=1.0, layer="concrete")
    a.mesh(element_length=250.0)
    a.load_control(
        steps=2,
        target=1.0,
        max_iterations=25,
        tolerance=1e-6,
        displacement_tolerance=1e-6,
        max_cuts=10,
        stop_at_load_drop=0.2,
        line_search=True,
    )
    b = newmark()
    b.steel(HEB(300, material=multilinear([[0.0017, 355.0], [0.1, 400.0]])))
    popovics = concrete_popovics(
        30, Ec=30e3, eps_c=0.0022, eps_cu=0.0035, regularisation="none", softening_factor=8.0
    )
    b.slab(fibres([fibre(-25.0, 4e4, popovics), fibre(25.0, 4e4, elastic(30e3))]), h=50.0)
    b.connect(shear=ollgaard(100e3, beta=0.709, alpha=0.4, s0=0.03), uplift=linear(1e6))
    b.arc_length(
        initial_load_factor=0.05,
        max_steps=200,
        target_load_factor=1e5,
        x=2500.0,
        layer="concrete",
        dof="v",
        target_displacement=-50.0,
        desired_iterations=5,
    )
    c = Beam(5000.0, title="c", kinematics="corotational")
    c.steel(elastic_section(E=210e3, A=8446.0, I=2.313e8), h=200.0)
    c.slab(elastic_section(E=30e3, A=8e4, I=6.67e7), h=50.0)
    c.connect(
        shear=multilinear([[0.5, 80.0], [6.0, 110.0]]),
        uplift=linear(1e6),
        studs=stud_rows(400.0, first=200.0, d=19, fu=450, shear_strength="kim"),
    )
    c.displacement_control(x=2500.0, target=-10.0, steps=10, snap_back="stop")
    c.support(0.0, restrain=["u", "v", "theta"])
    d = pi4()
    stiffening = concrete_ec2(strength_class="C25/30", tension="stiffening", stiffening_strain=0.0025)
    d.slab(rectangle(800, 100, material=stiffening))
    d.dissipation_control(
        x=2500.0,
        target=-50.0,
        dissipation=1.0e5,
        layer="concrete",
        dof="v",
        steps=100,
        max_steps=500,
        desired_iterations=5,
    )
    e = newmark()
    e.support(2500.0, type="roller", name="prop")
    with e.stage("wet concrete"):
        e.uniform_load(-2.0)
    with e.stage("composite", activate=["slab", {"part": "connection", "from": 0.0, "to": 2500.0}]):
        e.load_control(steps=1)
    with e.stage(activate=[zone(2500.0, 5000.0)], remove=["prop"]):
        e.point_load(2500.0, fy=-1.0)
    imposed = {
        "slab_strain": -3e-4,
        "slab_curvature": 0.0,
        "slab_thermal_strain": 1e-4,
        "slab_thermal_curvature": 0.0,
        "steel_strain": 0.0,
        "steel_curvature": 1e-7,
    }
    with e.stage("shrinkage", imposed=imposed):
        pass
    f = newmark()
    creep = time_dependent(
        rh=50,
        h0=200,
        age=28,
        code="mc2010",
        fcm=38,
        cement="R",
        drying=3,
        shrinkage=False,
        method="age_adjusted",
        chi=0.8,
    )
    f.slab(rectangle(800, 100, material=elastic(34e3)), time=creep)
    with f.stage("load"):
        f.uniform_load(-10.0)
    with f.stage("30 years", duration=10957.5, time_steps=10):
        pass
    g = pi4()  # a slab on profiled decking with parallel ribs
    g.slab(
        deck_slab(
            800,
            150,
            60,
            "parallel",
            rib_width=150.0,
            rib_pitch=300.0,
            layers=12,
            rib_layers=6,
            material=concrete_ec2(fcm=30),
            rebars=[rebar(200, 30, steel_bilinear(E=200e3, fy=500))],
        )
    )
    return [pi4(), a, b, c, d, e, f, g]


def _keys(obj, out: set[str]) -> set[str]:
    if isinstance(obj, dict):
        for k, v in obj.items():
            out.add(k)
            _keys(v, out)
    elif isinstance(obj, list):
        for v in obj:
            _keys(v, out)
    return out


def test_every_key_of_the_model_file_is_reachable():
    schema = json.loads(slipbeam._core.schema())
    wanted = set(schema["properties"])
    for d in schema["$defs"].values():
        for variant in d.get("oneOf", [d]):
            wanted |= set(variant.get("properties", {}))
    given: set[str] = set()
    for beam in _kitchen_sinks():
        slipbeam.Model.from_dict(beam.to_dict())  # every key is a known field where it is
        _keys(beam.to_dict(), given)
    assert wanted - given == set()


def test_docstring_examples():
    """The examples of the package and of each of its modules, with the public names in scope."""
    names = [f"{builder.__name__}.{m.name}" for m in pkgutil.iter_modules(builder.__path__)]
    modules = [builder, *map(importlib.import_module, names)]
    public = {name: getattr(builder, name) for name in builder.__all__}
    results = [doctest.testmod(module, extraglobs=public) for module in modules]
    assert sum(r.attempted for r in results) > 30
    assert sum(r.failed for r in results) == 0


def test_builder_how_to_runs(monkeypatch):
    """Every Python block of docs/builder.md executes as written (blocks share one namespace)."""
    text = (ROOT / "docs" / "builder.md").read_text(encoding="utf-8")
    blocks = [b.split("```", 1)[0] for b in text.split("```python\n")[1:]]
    assert len(blocks) >= 3
    monkeypatch.chdir(ROOT)
    namespace: dict = {}
    for i, code in enumerate(blocks):
        exec(compile(code, f"docs/builder.md block {i + 1}", "exec"), namespace)
        if i == 0:  # "It is the model of examples/pi4.toml" (but for the title)
            spec = slipbeam.Model.from_file(EXAMPLES / "pi4.toml").to_dict()
            assert namespace["beam"].build().to_dict() == dict(spec, title="PI4")
