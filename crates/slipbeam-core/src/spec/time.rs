//! Time-dependent concrete: the creep and shrinkage of the slab (`[layers.concrete.time]`).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Creep and shrinkage of the slab's concrete by a design code, integrated in the stages that
/// have a `duration` (theory.md §4.1). Times are ages of the concrete in days.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TimeSpec {
    /// The code of the creep coefficient, the development of the modulus and the shrinkage:
    /// `"ec2"` (EN 1992-1-1:2004 §3.1 and Annex B, the default) or `"mc2010"` (fib Model Code
    /// 2010 §5.1.9).
    #[serde(default)]
    pub code: CodeName,
    /// Mean cylinder strength f_cm at 28 days [MPa], 12 to 98 (default: the f_cm of the slab's
    /// concrete law).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fcm: Option<f64>,
    /// Relative humidity of the environment RH [%], 20 to 100.
    pub rh: f64,
    /// Notional size h₀ = 2 A_c/u [mm] (A_c the slab's area, u the perimeter exposed to drying:
    /// a slab drying from its top face only has h₀ = 2 × depth), 10 to 5000 mm.
    pub h0: f64,
    /// Cement class: `"S"` (slow), `"N"` (normal, the default) or `"R"` (rapid).
    #[serde(default)]
    pub cement: CementName,
    /// Age of the concrete at the start of the first stage [days], 0 to 36 500; the slab must be
    /// at least 1 day old when it first carries load.
    pub age: f64,
    /// Age at the end of curing, when drying starts, t_s [days] (default 7), at least 0.5.
    #[serde(default = "seven")]
    pub drying: f64,
    /// The code's shrinkage strains the slab's concrete during the stages with a duration, from
    /// the age at which the slab is joined (default true; the rebars do not shrink).
    #[serde(default = "yes")]
    pub shrinkage: bool,
    /// How creep is integrated: `"step"` (step by step with the rate-type form of the code's
    /// compliance, the default) or `"age_adjusted"` (the age-adjusted effective modulus of
    /// Trost and Bažant: each time step from the start of its stage, the stress of the start as
    /// applied then, its change with the ageing coefficient `chi`).
    #[serde(default)]
    pub method: CreepMethodName,
    /// Ageing coefficient χ of the `"age_adjusted"` method, 0 to 1 (default 0.8).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub chi: Option<f64>,
}

/// The code of the time-dependent concrete.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CodeName {
    /// EN 1992-1-1:2004 Annex B.
    #[default]
    Ec2,
    /// fib Model Code 2010.
    Mc2010,
}

/// The cement class (EN 1992-1-1 §3.1.2(6)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
pub enum CementName {
    /// Slow: CEM 32.5 N.
    S,
    /// Normal: CEM 32.5 R, CEM 42.5 N.
    #[default]
    N,
    /// Rapid: CEM 42.5 R, CEM 52.5 N and R.
    R,
}

/// How creep is integrated in time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CreepMethodName {
    /// Step by step (Dirichlet series, exponential algorithm).
    #[default]
    Step,
    /// Age-adjusted effective modulus.
    AgeAdjusted,
}

fn seven() -> f64 {
    7.0
}

fn yes() -> bool {
    true
}
