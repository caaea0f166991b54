"""Property-based fuzzing of the Python builder (issue 9): random argument values and types fed to
the builder's calls. The only acceptable outcomes are a model, a ``BuilderTypeError`` (a wrong
type, at the call) or a ``ModelError`` from the core (a wrong value, naming the field) with a
one-line message; never another exception, a panic (``InternalError``) or a hang.
``SLIPBEAM_FUZZ_EXAMPLES`` sets the number of examples (default 300), ``SLIPBEAM_FUZZ_SEED=random``
a fresh draw (the suite's draw is fixed)."""

from __future__ import annotations

import os

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import slipbeam
from slipbeam import builder as b

EXAMPLES = int(os.environ.get("SLIPBEAM_FUZZ_EXAMPLES", "300"))

anything = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(10**20), max_value=10**20),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=8),
    st.lists(st.floats(min_value=-1e4, max_value=1e4), max_size=3),
)
length = st.one_of(st.floats(min_value=-1e4, max_value=2e4), anything)
positive = st.one_of(st.floats(min_value=1e-3, max_value=1e6), anything)


def one_line(exc: BaseException) -> None:
    text = str(exc)
    assert text and "\n" not in text, repr(text)
    assert not isinstance(exc, slipbeam.InternalError), text


@settings(
    max_examples=EXAMPLES,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
    print_blob=True,
    # reproducible in the test suite; SLIPBEAM_FUZZ_SEED=random explores afresh
    derandomize=os.environ.get("SLIPBEAM_FUZZ_SEED") != "random",
)
@given(
    span=length,
    fy=positive,
    fcm=positive,
    k=positive,
    x_load=length,
    x_support=length,
    elements=st.one_of(st.integers(min_value=-3, max_value=8), anything),
    target=st.one_of(st.floats(min_value=-60, max_value=60), anything),
)
def test_the_builder_gives_a_model_or_a_clear_error(span, fy, fcm, k, x_load, x_support, elements, target):
    try:
        beam = b.Beam(spans=[span])
        beam.steel(b.IPE(400), b.steel_bilinear(E=210000.0, fy=fy, Eh=1050.0))
        beam.slab(b.rectangle(width=800.0, depth=100.0, material=b.concrete_ec2(fcm=fcm)))
        beam.connect(
            shear=b.elastic_plastic(k=k, du=1e5), uplift=b.linear(k=1e6), studs=b.stud_rows(spacing=400.0)
        )
        beam.pin(0.0)
        beam.roller(x_support)
        beam.point_load(x_load, fy=-1.0)
        beam.mesh(elements_per_span=elements)
        beam.displacement_control(x=x_load, target=target, steps=2)
        model = beam.build()
    except (b.BuilderTypeError, slipbeam.ModelError) as exc:
        one_line(exc)
        return
    try:
        model.run()
    except slipbeam.ModelError as exc:
        one_line(exc)
