"""The distributions of a parameter for ``lhs`` and ``random`` sampling (:class:`Normal`,
:class:`LogNormal`, :class:`Uniform`), read from a sweep file and checked.
"""

from __future__ import annotations

import math
import statistics
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from slipbeam.sweep.errors import SweepError, _is_number, _known_keys, _number, _show, _table


class Distribution(ABC):
    """A continuous distribution of one parameter (see :class:`Normal`, :class:`LogNormal`,
    :class:`Uniform`).

    Subclasses give the inverse CDF :meth:`ppf` (used by Latin hypercube sampling), the
    :meth:`cdf`, direct sampling :meth:`draw` (used by random sampling) and :meth:`to_dict`
    (the sweep-file form).
    """

    kind: ClassVar[str] = ""

    @abstractmethod
    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Inverse CDF at probabilities ``u`` in (0, 1)."""

    @abstractmethod
    def cdf(self, x: np.ndarray) -> np.ndarray:
        """CDF at ``x``."""

    @abstractmethod
    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` independent samples drawn with ``rng``."""

    def median(self) -> float:
        """The median (the value used to check the parameter path against the model)."""
        return float(self.ppf(np.array([0.5]))[0])

    @abstractmethod
    def to_dict(self) -> dict[str, Any]:
        """The distribution as in the sweep file."""


@dataclass(frozen=True)
class Normal(Distribution):
    """Normal distribution ``{ type = "normal", mean, std }`` (std > 0)."""

    mean: float
    std: float
    kind: ClassVar[str] = "normal"

    def ppf(self, u: np.ndarray) -> np.ndarray:
        d = statistics.NormalDist(self.mean, self.std)
        return np.array([d.inv_cdf(float(p)) for p in np.ravel(u)]).reshape(np.shape(u))

    def cdf(self, x: np.ndarray) -> np.ndarray:
        d = statistics.NormalDist(self.mean, self.std)
        return np.array([d.cdf(float(v)) for v in np.ravel(x)]).reshape(np.shape(x))

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.normal(self.mean, self.std, n)

    def to_dict(self) -> dict[str, Any]:
        return {"type": "normal", "mean": self.mean, "std": self.std}


@dataclass(frozen=True)
class LogNormal(Distribution):
    """Lognormal distribution: ln X is normal with mean ``mu`` and standard deviation ``sigma``.

    In a sweep file (:meth:`from_moments`) give exactly one of ``median`` and ``mean`` (> 0) and
    exactly one of ``cov`` (coefficient of variation of X, > 0) and ``sigma`` (standard deviation
    of ln X, > 0): σ = √(ln(1 + cov²)), μ = ln(median) or ln(mean) − σ²/2.
    """

    mu: float
    sigma: float
    given: tuple[tuple[str, float], ...] = ()
    kind: ClassVar[str] = "lognormal"

    @classmethod
    def from_moments(
        cls,
        *,
        median: float | None = None,
        mean: float | None = None,
        cov: float | None = None,
        sigma: float | None = None,
    ) -> LogNormal:
        """From the median or the mean of X, and the CoV of X or the σ of ln X."""
        if (median is None) == (mean is None) or (cov is None) == (sigma is None):
            raise ValueError("give one of median and mean, and one of cov and sigma")
        if sigma is not None:
            s = sigma
        else:
            c = float(cov)  # type: ignore[arg-type]
            # beyond 1e150 cov² would overflow: ln(1 + cov²) = 2 ln cov + ln(1 + cov⁻²)
            s = math.sqrt(math.log1p(c * c) if c < 1e150 else 2 * math.log(c) + math.log1p(c**-2))
        mu = math.log(median) if median is not None else math.log(mean) - s * s / 2  # type: ignore[arg-type]
        given = {"median": median, "mean": mean, "cov": cov, "sigma": sigma}
        return cls(mu, s, tuple((k, v) for k, v in given.items() if v is not None))

    def ppf(self, u: np.ndarray) -> np.ndarray:
        return np.exp(self.mu + self.sigma * Normal(0.0, 1.0).ppf(u))

    def cdf(self, x: np.ndarray) -> np.ndarray:
        return Normal(self.mu, self.sigma).cdf(np.log(np.asarray(x, dtype=float)))

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.lognormal(self.mu, self.sigma, n)

    def median(self) -> float:
        return math.exp(self.mu)

    def to_dict(self) -> dict[str, Any]:
        given = dict(self.given) if self.given else {"median": math.exp(self.mu), "sigma": self.sigma}
        return {"type": "lognormal", **given}


@dataclass(frozen=True)
class Uniform(Distribution):
    """Uniform distribution ``{ type = "uniform", low, high }`` (low < high)."""

    low: float
    high: float
    kind: ClassVar[str] = "uniform"

    def ppf(self, u: np.ndarray) -> np.ndarray:
        return self.low + (self.high - self.low) * np.asarray(u, dtype=float)

    def cdf(self, x: np.ndarray) -> np.ndarray:
        return np.clip((np.asarray(x, dtype=float) - self.low) / (self.high - self.low), 0.0, 1.0)

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.uniform(self.low, self.high, n)

    def to_dict(self) -> dict[str, Any]:
        return {"type": "uniform", "low": self.low, "high": self.high}


_DISTRIBUTION_KEYS = {
    "normal": ("type", "mean", "std"),
    "lognormal": ("type", "median", "mean", "cov", "sigma"),
    "uniform": ("type", "low", "high"),
}


def _parse_distribution(value: Any, where: str) -> Distribution:
    if isinstance(value, Distribution):
        return _check_distribution(value, where)
    table = _table(value, where, '{ type = "normal", mean = 240, std = 12 }')
    kind = table.get("type")
    if kind not in _DISTRIBUTION_KEYS:
        expected = ", ".join(f'"{k}"' for k in _DISTRIBUTION_KEYS)
        got = "nothing" if kind is None else _show(kind)
        raise SweepError(f"{where}.type", f"must be one of {expected}, got {got}")
    _known_keys(table, _DISTRIBUTION_KEYS[kind], where)

    def need(key: str, positive: bool = False) -> float:
        if key not in table:
            raise SweepError(f"{where}.{key}", f"required for a {kind} distribution")
        return _number(table, key, where, positive=positive)

    if kind == "normal":
        return _check_distribution(Normal(need("mean"), need("std", positive=True)), where)
    if kind == "uniform":
        low, high = need("low"), need("high")
        if not high > low:
            raise SweepError(f"{where}.high", f"must be > low = {_show(low)}, got {_show(high)}")
        return _check_distribution(Uniform(low, high), where)
    centre = [k for k in ("median", "mean") if k in table]
    spread = [k for k in ("cov", "sigma") if k in table]
    if len(centre) != 1:
        raise SweepError(where, "a lognormal distribution needs exactly one of `median` and `mean`")
    if len(spread) != 1:
        raise SweepError(where, "a lognormal distribution needs exactly one of `cov` and `sigma`")
    c = _number(table, centre[0], where, positive=True)
    s = _number(table, spread[0], where, positive=True)
    return _check_distribution(LogNormal.from_moments(**{centre[0]: c, spread[0]: s}), where)


def _check_distribution(dist: Distribution, where: str) -> Distribution:
    """Refuses a distribution that floating point cannot sample: parameters that are not finite
    numbers, a uniform width ``high − low`` that overflows, a lognormal whose ln X parameters
    overflow. (Samples that are not finite are refused when they are drawn, :meth:`Sweep._draw`.)"""
    if isinstance(dist, Normal):
        fields: dict[str, Any] = {"mean": dist.mean, "std": dist.std}
    elif isinstance(dist, Uniform):
        fields = {"low": dist.low, "high": dist.high}
    elif isinstance(dist, LogNormal):
        fields = {"mu": dist.mu, "sigma": dist.sigma}
    else:
        return dist  # a user's own Distribution: its samples are checked when drawn
    for key, value in fields.items():
        if not _is_number(value) or not math.isfinite(value):
            if isinstance(dist, LogNormal) and key == "mu" and dist.given:
                given = dict(dist.given)  # μ = ln(mean) − σ²/2 overflowed: name what was given
                spread = "sigma" if "sigma" in given else "cov"
                raise SweepError(
                    f"{where}.{spread}",
                    f"too large for a lognormal: μ = ln(mean) − σ²/2 with σ = {dist.sigma!r} is not a "
                    f"finite number, got {_show(given[spread])}",
                )
            raise SweepError(f"{where}.{key}", f"must be a finite number, got {_show(value)}")
    if isinstance(dist, Normal | LogNormal) and fields["std" if isinstance(dist, Normal) else "sigma"] <= 0:
        key = "std" if isinstance(dist, Normal) else "sigma"
        raise SweepError(f"{where}.{key}", f"must be > 0, got {_show(fields[key])}")
    if isinstance(dist, Uniform):
        if not dist.high > dist.low:
            raise SweepError(f"{where}.high", f"must be > low = {_show(dist.low)}, got {_show(dist.high)}")
        if not math.isfinite(dist.high - dist.low):
            raise SweepError(
                where,
                f"high − low must be finite, got {_show(dist.high)} − ({_show(dist.low)}) = "
                f"{dist.high - dist.low!r}: narrow the range",
            )
    return dist
