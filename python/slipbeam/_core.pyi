"""Type stubs of the compiled extension `slipbeam._core` (checked by mypy.stubtest in CI)."""

from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt

__all__ = [
    "InternalError",
    "ModelError",
    "SlipbeamError",
    "__version__",
    "catalogue_key",
    "catalogue_rows",
    "catalogue_section",
    "check",
    "columns",
    "design_check",
    "ec2_table_3_1",
    "fields_at",
    "json_to_toml",
    "model_design",
    "normalize_json",
    "position_tolerance",
    "resume",
    "run",
    "schema",
    "stud_aashto",
    "stud_aci_pullout",
    "stud_ec4",
    "stud_kim",
    "toml_to_json",
]

__version__: str

class SlipbeamError(Exception): ...

class ModelError(SlipbeamError):
    issues: list[tuple[str, str]]

class InternalError(SlipbeamError): ...

def toml_to_json(text: str) -> str: ...
def normalize_json(spec_json: str) -> str: ...
def json_to_toml(spec_json: str) -> str: ...
def schema() -> str: ...
def check(spec_json: str) -> dict[str, Any]: ...
def position_tolerance(length: float) -> float: ...
def columns() -> dict[str, list[str]]: ...
def fields_at(
    kinematics: str,
    layer_distance: float,
    geometry: npt.NDArray[np.float64],
    elements: npt.NDArray[np.float64],
    nodes: npt.NDArray[np.float64],
    bubbles: npt.NDArray[np.float64],
    element: npt.NDArray[np.float64],
    xi: npt.NDArray[np.float64],
) -> npt.NDArray[np.float64]: ...
def run(
    spec_json: str,
    progress: Callable[[int, float, int, float], object] | None = None,
    save_after: int | None = None,
) -> dict[str, Any]: ...
def resume(
    checkpoint: bytes,
    spec_json: str | None = None,
    progress: Callable[[int, float, int, float], object] | None = None,
) -> dict[str, Any]: ...
def ec2_table_3_1(fcm: float) -> dict[str, float]: ...
def catalogue_key(name: str) -> str: ...
def catalogue_rows() -> list[dict[str, Any]]: ...
def catalogue_section(name: str) -> dict[str, Any] | None: ...
def design_check(request: str) -> str: ...
def model_design(spec_json: str, region: tuple[float, float, float, float] | None = None) -> str: ...
def stud_kim(d: float, fu: float) -> float: ...
def stud_ec4(d: float, h_sc: float, fu: float, fck: float, ecm: float, gamma_v: float = 1.0) -> float: ...
def stud_aashto(d: float, fc: float, ec: float, fu: float) -> float: ...
def stud_aci_pullout(d: float, dh: float, fc: float, psi: float = 1.4) -> float: ...
