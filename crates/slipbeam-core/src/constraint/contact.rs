//! Non-penetration of the layers, a constraint on the interface (theory.md §6): at contact points
//! along each element the gap g ≥ 0 is enforced by the augmented Lagrangian (Uzawa updates of the
//! multipliers λ between Newton solves, theory.md §6.4) or by a pure penalty.
//!
//! At a point of tributary length w with penalty p and multiplier λ, let t = λ − p g (the trial
//! normal force per unit length). **One rule decides open or closed:** the point is closed when
//! t ≥ 0, unless its status is frozen (the late iterations of a Newton solve, §6.5). A closed
//! point adds f_l += −w t ∇g and K_l += w p ∇g∇gᵀ − w t ∇²g to the element's local problem
//! ([`crate::element::Transform::add_normal_force`]); an open one adds nothing. The gap and its
//! derivatives belong to the element's transform ([`crate::element::Transform::gap`]).
//!
//! State: the committed multiplier λ and the trial one of the current Uzawa iteration; commit
//! copies the trial into the committed, revert the other way.
//!
//! Between its points the gap of every element is sampled at each stored step
//! ([`Contact::sampled_min_gap`], [`PENETRATION_SAMPLES`] + 1 equidistant points) and the
//! deepest penetration of each element over the analysis is kept. With `points = "adaptive"` (the
//! default, augmented Lagrangian) an analysis starts with the node points; the elements where
//! that depth exceeded the tolerance ([`Contact::to_refine`]) get a point at every sample in the
//! next run ([`Contact::refine`], tributary lengths by the trapezoidal rule), so that there the
//! sampled gap is the enforced one. The driver repeats the run from the start with them.

use crate::element::quadrature::Quadrature;
use crate::element::shape::{GapRows, ALL};
use crate::element::{ElementGeometry, InterfaceTerms, Transform};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Contact settings of a model (`contact` of the model file, with the penalty resolved).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactSettings {
    /// Enforcement.
    pub method: ContactMethod,
    /// Penalty [N/mm²].
    pub penalty: f64,
    /// Penetration tolerance [mm].
    pub tolerance: f64,
    /// Uzawa updates per increment.
    pub max_updates: usize,
    /// Where.
    pub points: ContactPoints,
}

/// Enforcement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ContactMethod {
    /// Augmented Lagrangian with Uzawa multiplier updates.
    #[default]
    AugmentedLagrangian,
    /// Pure penalty (penetration = force / p).
    Penalty,
}

/// Where contact is enforced.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ContactPoints {
    /// At the element ends; in every element where the gap sampled between them penetrates by
    /// more than the tolerance, at its [`PENETRATION_SAMPLES`] + 1 sample points, the analysis
    /// then being run again (see the module doc); as `Nodes` with a pure penalty.
    #[default]
    Adaptive,
    /// At the element ends (weight L/2 each).
    Nodes,
    /// At the integration points (weight w·L).
    IntegrationPoints,
}

/// A non-penetration contact point.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactPoint {
    /// Position ξ ∈ [0, 1] in its element.
    pub xi: f64,
    /// Tributary length w [mm].
    pub weight: f64,
    /// Penalty p [N/mm²].
    pub penalty: f64,
    /// Committed multiplier λ [N/mm] (compressive contact force per unit length, ≥ 0).
    pub lambda: f64,
    /// Multiplier of the current Uzawa iteration.
    pub lambda_trial: f64,
    /// Gap at the last evaluation [mm].
    pub gap: f64,
    /// Status frozen during the late iterations of a Newton solve (avoids open/closed chatter,
    /// theory.md §6.5); `None` when free.
    pub frozen: Option<bool>,
}

impl ContactPoint {
    /// A point at ξ with tributary length `weight` [mm] and penalty [N/mm²], no force yet.
    pub fn new(xi: f64, weight: f64, penalty: f64) -> Self {
        Self {
            xi,
            weight,
            penalty,
            lambda: 0.0,
            lambda_trial: 0.0,
            gap: 0.0,
            frozen: None,
        }
    }

    /// t = λ − p g [N/mm]: the trial normal force at the last evaluation.
    fn trial_force(&self) -> f64 {
        self.lambda_trial - self.penalty * self.gap
    }

    /// The open/closed rule, unfrozen: closed when t ≥ 0.
    fn would_close(&self) -> bool {
        self.trial_force() >= 0.0
    }

    /// Closed at the last evaluation (the frozen status if frozen, else the rule).
    pub fn closed(&self) -> bool {
        self.frozen.unwrap_or_else(|| self.would_close())
    }

    /// Contact force per unit length ⟨λ − p g⟩ [N/mm] at the last evaluation.
    pub fn force(&self) -> f64 {
        self.trial_force().max(0.0)
    }
}

/// The contact points of one element; as [`InterfaceTerms`] it adds their terms inside the
/// element's local problem.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct ElementContact {
    /// The points.
    pub points: Vec<ContactPoint>,
}

impl InterfaceTerms for ElementContact {
    fn add(
        &mut self,
        transform: &Transform,
        length: f64,
        q: &[f64; ALL],
        ncol: usize,
        f: &mut [f64; ALL],
        k: &mut [[f64; ALL]; ALL],
    ) {
        for c in self.points.iter_mut() {
            let rows = GapRows::new(c.xi, length);
            let gap = transform.gap(&rows, q, ncol);
            c.gap = gap.g;
            if c.closed() {
                transform.add_normal_force(&rows, &gap, (c.weight, c.trial_force(), c.penalty), ncol, f, k);
            }
        }
    }
}

/// Whether the Uzawa loop of an increment is done.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum UzawaStatus {
    /// No update needed: the penetration is within tolerance and no frozen point pulls.
    Done,
    /// The multipliers need an update.
    Update {
        /// Largest penetration at the contact points [mm].
        penetration: f64,
        /// The penetration tolerance [mm].
        tolerance: f64,
        /// Updates allowed per increment.
        max_updates: usize,
    },
}

/// Non-penetration over the whole beam: the points of every element, the settings, and the
/// Uzawa loop's test and update.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Contact {
    elements: Vec<ElementContact>,
    settings: Option<ContactSettings>,
    /// Deepest penetration sampled between the points of every element over the stored steps
    /// [mm] (0 when none).
    deepest: Vec<f64>,
}

/// Intervals along each element at which the gap between contact points is sampled (for the
/// reported penetration and the adaptive points).
pub const PENETRATION_SAMPLES: usize = 20;

impl Contact {
    /// The contact points of the elements with geometries `geoms`: at their ends (weight L/2
    /// each) or at their integration points (w·L); none without contact.
    pub fn new(settings: Option<ContactSettings>, geoms: &[ElementGeometry], quad: &Quadrature) -> Self {
        let elements = geoms
            .iter()
            .map(|g| {
                let Some(c) = settings else {
                    return ElementContact::default();
                };
                let points = match c.points {
                    ContactPoints::Nodes | ContactPoints::Adaptive => vec![
                        ContactPoint::new(0.0, g.length / 2.0, c.penalty),
                        ContactPoint::new(1.0, g.length / 2.0, c.penalty),
                    ],
                    ContactPoints::IntegrationPoints => quad
                        .xi
                        .iter()
                        .zip(&quad.weight)
                        .map(|(&xi, &w)| ContactPoint::new(xi, w * g.length, c.penalty))
                        .collect(),
                };
                ElementContact { points }
            })
            .collect();
        Self {
            deepest: vec![0.0; geoms.len()],
            elements,
            settings,
        }
    }

    /// The settings, `None` without contact.
    pub fn settings(&self) -> Option<&ContactSettings> {
        self.settings.as_ref()
    }

    /// The points of element `e`, to evaluate it with.
    pub fn of_element(&mut self, e: usize) -> &mut ElementContact {
        &mut self.elements[e]
    }

    /// The points of every element, element by element (to evaluate the elements in parallel).
    pub fn per_element_mut(&mut self) -> &mut [ElementContact] {
        &mut self.elements
    }

    /// The points of element `e`.
    pub fn points(&self, e: usize) -> &[ContactPoint] {
        &self.elements[e].points
    }

    fn all(&self) -> impl Iterator<Item = &ContactPoint> {
        self.elements.iter().flat_map(|e| e.points.iter())
    }

    fn all_mut(&mut self) -> impl Iterator<Item = &mut ContactPoint> {
        self.elements.iter_mut().flat_map(|e| e.points.iter_mut())
    }

    /// Largest penetration max(0, −g) at the contact points [mm].
    pub fn max_penetration(&self) -> f64 {
        self.all().fold(0.0_f64, |m, c| m.max(-c.gap))
    }

    /// True if a point held closed by the freeze carries tension (t < 0).
    pub fn in_tension(&self) -> bool {
        self.all().any(|c| c.frozen == Some(true) && !c.would_close())
    }

    /// Freezes (`true`) the open/closed status of every point as the rule gives it now, or
    /// frees it.
    pub fn freeze(&mut self, freeze: bool) {
        for c in self.all_mut() {
            c.frozen = freeze.then(|| c.would_close());
        }
    }

    /// After a converged Newton solve: whether the multipliers need an update (augmented
    /// Lagrangian only; a penalty is done at once). Frees the frozen statuses.
    pub fn uzawa_status(&mut self) -> UzawaStatus {
        let penetration = self.max_penetration();
        let tension = self.in_tension();
        self.freeze(false);
        match self.settings {
            Some(c) if c.method == ContactMethod::AugmentedLagrangian && (penetration > c.tolerance || tension) => {
                UzawaStatus::Update {
                    penetration,
                    tolerance: c.tolerance,
                    max_updates: c.max_updates,
                }
            }
            _ => UzawaStatus::Done,
        }
    }

    /// Uzawa update λ ← ⟨λ − p g⟩ of every trial multiplier; unfreezes.
    pub fn uzawa_update(&mut self) {
        for c in self.all_mut() {
            c.lambda_trial = c.force();
            c.frozen = None;
        }
    }

    /// Accepts the trial multipliers.
    pub fn commit(&mut self) {
        for c in self.all_mut() {
            c.lambda = c.lambda_trial;
            c.frozen = None;
        }
    }

    /// Returns the multipliers to the committed ones.
    pub fn revert(&mut self) {
        for c in self.all_mut() {
            c.lambda_trial = c.lambda;
            c.frozen = None;
        }
    }

    /// Smallest gap along element `e` [mm], sampled at [`PENETRATION_SAMPLES`] + 1 equidistant
    /// points with its local displacements `q` (with the bubbles), at a stored step; +∞ without
    /// contact points there. Keeps the deepest penetration of the element ([`Self::to_refine`]).
    pub fn sampled_min_gap(&mut self, e: usize, transform: &Transform, length: f64, q: &[f64; ALL]) -> f64 {
        if self.elements[e].points.is_empty() {
            return f64::INFINITY;
        }
        let n = PENETRATION_SAMPLES;
        let gap = (0..=n).fold(f64::INFINITY, |m, k| {
            let rows = GapRows::new(k as f64 / n as f64, length);
            m.min(transform.gap(&rows, q, ALL).g)
        });
        self.deepest[e] = self.deepest[e].max(-gap);
        gap
    }

    /// With adaptive points (and the augmented Lagrangian): the elements, not refined yet, whose
    /// gap sampled between the points penetrated by more than the tolerance at a stored step,
    /// and their neighbours (the contact zone spreads to them once it is enforced: refining them
    /// at once saves a run), in increasing order.
    /// Empty for the other choices of points and with a pure penalty (whose penetration at the
    /// points is force / p, not within a tolerance).
    pub fn to_refine(&self) -> Vec<usize> {
        let adaptive =
            |c: &ContactSettings| c.points == ContactPoints::Adaptive && c.method == ContactMethod::AugmentedLagrangian;
        let Some(c) = self.settings.filter(adaptive) else {
            return Vec::new();
        };
        let n = self.elements.len();
        let mut out: Vec<usize> = (0..n)
            .filter(|&e| self.deepest[e] > c.tolerance)
            .flat_map(|e| [e.saturating_sub(1), e, (e + 1).min(n - 1)])
            .filter(|&e| self.elements[e].points.len() <= 2)
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }

    /// Deepest penetration sampled between the points over the stored steps [mm], and the
    /// element where it is.
    pub fn deepest(&self) -> (f64, usize) {
        self.deepest
            .iter()
            .enumerate()
            .fold((0.0, 0), |best, (e, &d)| if d > best.0 { (d, e) } else { best })
    }

    /// Puts the contact points of element `e` of `length` [mm] at its [`PENETRATION_SAMPLES`] + 1
    /// sample points, ξ = k / n, with the tributary lengths of the trapezoidal rule (L / 2n at
    /// the ends, L / n between) and no force yet; before the analysis starts.
    pub fn refine(&mut self, e: usize, length: f64) {
        let Some(c) = self.settings else { return };
        let n = PENETRATION_SAMPLES;
        self.elements[e].points = (0..=n)
            .map(|k| {
                let w = if k == 0 || k == n { 0.5 } else { 1.0 };
                ContactPoint::new(k as f64 / n as f64, w * length / n as f64, c.penalty)
            })
            .collect();
    }
}
