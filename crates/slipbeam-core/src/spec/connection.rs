//! The shear connection between the layers.

use super::tagged::tagged_enum;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The connection: a slip law D(s) and an uplift law V(g), either per unit length of interface
/// (smeared; D, V in N/mm, k in N/mm²) or, when `studs` is given, per stud (D, V in N, k in N/mm).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ConnectionSpec {
    /// Law of the shear flow (or stud shear force) against the slip s [mm].
    pub shear: ShearLawSpec,
    /// Law of the normal (uplift) force against the gap g [mm].
    pub uplift: UpliftLawSpec,
    /// Stud layout; the laws above are then per stud.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub studs: Option<StudsSpec>,
    /// `uncoupled` (independent laws, the default) or `coupled` (circular shear–tension
    /// interaction; needs `shear = elastic_plastic` and `uplift = tension_plastic`).
    #[serde(default)]
    pub model: ConnectorModel,
    /// Isotropic hardening of the coupled model: r = min(1, r0 + hr γ) (γ in force × slip units
    /// of the laws: N for smeared laws, N·mm per stud); none = perfect plasticity.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hardening: Option<InteractionHardening>,
    /// Fracture of the connectors beyond an ultimate slip: a table `{ slip?, drop?, residual? }`
    /// (`{}`: the defaults); omitted: off (the connectors never break).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fracture: Option<FractureParams>,
}

/// Parameters of connector fracture.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FractureParams {
    /// Ultimate slip s_u [mm] where the force starts to drop (default 6 mm, the characteristic
    /// slip capacity of a ductile stud, EN 1994-1-1 §6.6.1.1; for a multilinear shear law the
    /// slip of its last point). Coupled model: the slip measure √(s² + ⟨g⟩²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub slip: Option<f64>,
    /// Slip width Δs of the linear drop [mm] (default s_u / 10).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drop: Option<f64>,
    /// Fraction of the force kept after the drop, 0 ≤ r < 1 (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub residual: Option<f64>,
}

/// Connector model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ConnectorModel {
    /// Independent shear and uplift laws.
    #[default]
    Uncoupled,
    /// (D/D_u)² + (V/V_u)² ≤ 1 (Takami et al. 1999), return mapping (theory.md §5).
    Coupled,
}

/// Hardening of the coupled model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InteractionHardening {
    /// Initial radius r₀ (0 < r₀ ≤ 1).
    pub r0: f64,
    /// Slope H_r ≥ 0.
    pub hr: f64,
}

/// Headed studs in rows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StudsSpec {
    /// Studs per row (default 1).
    #[serde(default = "one")]
    pub per_row: usize,
    /// Row spacing [mm] (uniform layout).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spacing: Option<f64>,
    /// Position of the first row [mm] (uniform layout; default spacing / 2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub first: Option<f64>,
    /// Explicit row positions [mm] (instead of a spacing; discrete placement only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub positions: Option<Vec<f64>>,
    /// `smeared` (per_row / spacing along the whole beam, the default) or `discrete` (each row
    /// integrated at its own position).
    #[serde(default)]
    pub placement: Placement,
    /// Stud geometry and strengths: when given, a law's missing `du` (shear) and `vu` (uplift)
    /// are derived from the stud strength formulas (theory.md §4.6).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stud: Option<StudSpec>,
}

/// A headed stud: geometry, steel and concrete strengths, and the formulas that give its
/// shear strength D_u and tensile strength V_u [N per stud].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StudSpec {
    /// Shank diameter d [mm].
    pub d: f64,
    /// Height after welding h_sc [mm] (needed by `ec4`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub h: Option<f64>,
    /// Head diameter d_h [mm] (needed by the ACI pull-out strength, i.e. to derive `vu`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dh: Option<f64>,
    /// Ultimate tensile strength of the stud steel f_u [MPa].
    pub fu: f64,
    /// Concrete compressive strength [MPa], used as f_ck (EC4) and f'_c (AASHTO, ACI); default
    /// the compressive strength of the slab's concrete law (f_cm of `concrete_ec2`: mean values,
    /// as when comparing with tests; give f_ck for design).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fc: Option<f64>,
    /// Concrete modulus [MPa]; default the secant modulus E_cm of the slab's concrete law (that of
    /// `concrete_ec2`), else 22 000 ((f_c + 8)/10)^0.3 (EC2) for `ec4` and 4700 √f_c (ACI 318) for
    /// `aashto`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ec: Option<f64>,
    /// Shear strength formula: `ec4` (default), `kim` or `aashto`.
    #[serde(default)]
    pub shear_strength: StudShearFormula,
    /// Partial factor γ_V of EC4 (default 1: mean resistance).
    #[serde(default = "one_f")]
    pub gamma_v: f64,
    /// ψ_c,P of the ACI pull-out strength (default 1.4, uncracked concrete).
    #[serde(default = "psi")]
    pub psi: f64,
    /// The stud stands in the rib of profiled steel decking: the derived D_u (`ec4` only) is
    /// multiplied by the reduction factor of EN 1994-1-1 §6.6.4, k_l (ribs parallel) or k_t
    /// (ribs transverse, with f_u ≤ 450 MPa).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub deck: Option<StudDeckSpec>,
}

/// Profiled steel decking at a stud (EN 1994-1-1 §6.6.4, Figures 6.12 and 6.13).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StudDeckSpec {
    /// Direction of the ribs relative to the beam: `parallel` (k_l, Eq. 6.22) or `transverse`
    /// (k_t, Eq. 6.23).
    pub ribs: super::RibDirection,
    /// Width b_0 of the rib [mm]: the mean width of a trapezoidal rib, the minimum of a
    /// re-entrant one.
    pub b0: f64,
    /// Depth h_p of the sheeting [mm] (transverse: at most 85 mm, and b_0 ≥ h_p).
    pub hp: f64,
    /// Studs per rib n_r (transverse; default 1; at most 2 count in the formula).
    #[serde(default = "one_u32")]
    pub nr: u32,
    /// k_t,max of EN 1994-1-1 Table 6.2 (transverse ribs; required there): for studs welded
    /// through the sheeting, d ≤ 20 mm, 0.85 (n_r = 1, t ≤ 1 mm) or 1.0 (t > 1 mm), 0.70 or
    /// 0.80 (n_r = 2); for sheeting with holes, 19 or 22 mm studs, 0.75 (n_r = 1) or 0.60 (2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kt_max: Option<f64>,
}

/// Shear strength formula of a stud.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum StudShearFormula {
    /// EN 1994-1-1 §6.6.3.1: min(0.8 f_u π d²/4, 0.29 α d² √(f_ck E_cm)) / γ_V.
    #[default]
    Ec4,
    /// Kim et al.: 0.725 A_sc f_u.
    Kim,
    /// AASHTO LRFD 6.10.10.4.3: 0.5 A_sc √(f'_c E_c) ≤ A_sc f_u.
    Aashto,
}

/// How studs enter the element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Placement {
    /// Smeared along the interface: per unit length = per stud × per_row / spacing.
    #[default]
    Smeared,
    /// At the actual stud positions.
    Discrete,
}

/// Connector shear law.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ShearLawSpec {
    /// D = k s.
    Linear(LinearLawSpec),
    /// Elastic–perfectly plastic: D = k s up to ±D_u.
    ElasticPlastic(ElasticPlasticSpec),
    /// Elastic–plastic with linear (kinematic) hardening of slope k_h.
    Hardening(HardeningSpec),
    /// Ollgaard, Slutter & Fisher (1971): D = D_u (1 − e^{−β s})^α, linear start to s₀.
    Ollgaard(OllgaardSpec),
    /// Backbone through points [s, D] (push-out curve, as measured), symmetric, isotropic
    /// hardening, unloading with the steepest slope.
    Multilinear(PointsSpec),
}

impl ShearLawSpec {
    /// The strength D_u of the law, if it has one and it is given.
    pub fn du(&self) -> Option<f64> {
        match self {
            Self::ElasticPlastic(s) => s.du,
            Self::Hardening(s) => s.du,
            Self::Ollgaard(s) => s.du,
            Self::Linear(_) | Self::Multilinear(_) => None,
        }
    }

    /// The slot of D_u of the law (`None` for laws without one).
    pub fn du_mut(&mut self) -> Option<&mut Option<f64>> {
        match self {
            Self::ElasticPlastic(s) => Some(&mut s.du),
            Self::Hardening(s) => Some(&mut s.du),
            Self::Ollgaard(s) => Some(&mut s.du),
            Self::Linear(_) | Self::Multilinear(_) => None,
        }
    }
}

tagged_enum!(ShearLawSpec {
    "linear" => Linear(LinearLawSpec),
    "elastic_plastic" => ElasticPlastic(ElasticPlasticSpec),
    "hardening" => Hardening(HardeningSpec),
    "ollgaard" => Ollgaard(OllgaardSpec),
    "multilinear" => Multilinear(PointsSpec),
});

/// Connector uplift law.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum UpliftLawSpec {
    /// V = k g, in tension and in compression (bilateral: the layers neither separate freely nor
    /// penetrate without resistance).
    Linear(LinearLawSpec),
    /// Linear in compression; in tension linear up to V_u, then plastic.
    TensionPlastic(TensionPlasticSpec),
}

tagged_enum!(UpliftLawSpec {
    "linear" => Linear(LinearLawSpec),
    "tension_plastic" => TensionPlastic(TensionPlasticSpec),
});

/// A linear law.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LinearLawSpec {
    /// Stiffness, ≥ 0.
    pub k: f64,
}

/// Elastic–perfectly plastic shear.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ElasticPlasticSpec {
    /// Stiffness (> 0).
    pub k: f64,
    /// Strength D_u (> 0; derived from `studs.stud` when omitted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub du: Option<f64>,
}

/// Elastic–plastic shear with hardening.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct HardeningSpec {
    /// Stiffness (> 0).
    pub k: f64,
    /// Elastic limit D_u (> 0; derived from `studs.stud` when omitted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub du: Option<f64>,
    /// Post-yield stiffness (0 ≤ k_h < k).
    pub kh: f64,
}

/// Ollgaard law.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OllgaardSpec {
    /// Strength D_u (> 0; derived from `studs.stud` when omitted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub du: Option<f64>,
    /// β [1/mm] (default 0.709 = 18/25.4, Ollgaard's 18 in⁻¹).
    #[serde(default = "beta")]
    pub beta: f64,
    /// Exponent α (default 0.4).
    #[serde(default = "alpha")]
    pub alpha: f64,
    /// End of the linear start [mm] (default 0.03).
    #[serde(default = "s0")]
    pub s0: f64,
}

/// Points of a backbone.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PointsSpec {
    /// Points [x, y] with increasing x > 0, y ≥ 0, as measured: the law unloads with the steepest
    /// slope of the curve (a concave curve is elastic up to its first point).
    pub points: Vec<[f64; 2]>,
}

/// Tension-plastic uplift.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TensionPlasticSpec {
    /// Stiffness (> 0).
    pub k: f64,
    /// Tensile strength V_u (> 0; derived from `studs.stud` by the ACI pull-out formula when
    /// omitted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vu: Option<f64>,
}

fn one() -> usize {
    1
}
fn one_u32() -> u32 {
    1
}
fn one_f() -> f64 {
    1.0
}
fn psi() -> f64 {
    1.4
}
fn beta() -> f64 {
    18.0 / 25.4
}
fn alpha() -> f64 {
    0.4
}
fn s0() -> f64 {
    0.03
}
