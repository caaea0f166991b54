//! Newton–Raphson for one increment under a path constraint (theory.md §7):
//! r(u, λ) = λ F_ref + F_fixed − F_int(u) on the free DOFs (F_fixed: the constant loads once they
//! are applied, else zero); each iteration solves K δu_R = r and, when λ is
//! an unknown, K δu_F = F_ref, then δu = δu_R + δλ δu_F with δλ from the constraint:
//!
//! * load control: δλ = 0 (λ is set by the caller);
//! * displacement control (Batoz & Dhatt 1979): u_c must reach its target,
//!   δλ = (u_c* − u_c − δu_R,c)/δu_F,c;
//! * indirect displacement control (de Borst 1987): a combination c·u of DOFs must reach its
//!   target, δλ = (c·u* − c·u − c·δu_R)/c·δu_F (the snap-back bridge of the path driver);
//! * arc length (Crisfield 1981, cylindrical): ‖Δu + δu‖ = Δl, the quadratic
//!   a₁δλ² + a₂δλ + a₃ = 0 with a₁ = δu_F·δu_F, a₂ = 2δu_F·(Δu + δu_R),
//!   a₃ = (Δu + δu_R)·(Δu + δu_R) − Δl²; the root whose Δu turns least is taken; the predictor
//!   δλ = ±Δl/‖δu_F‖ keeps the direction of the previous increment;
//! * dissipation (Gutiérrez 2004; Verhoosel, Remmers & Gutiérrez 2009): the energy dissipated in
//!   the increment, ΔG(Δu, Δλ) of [`super::control::dissipation`], must equal Δτ. The constraint
//!   g = ΔG − Δτ is linearised about the current iterate, g + g_u·δu + g_λ δλ = 0, so
//!   δλ = −(g + g_u·δu_R)/(g_u·δu_F + g_λ), with g_u = F_fixed + λ̄ F_ref and
//!   g_λ = ½ F_ref·Δu − a − c λ (λ̄ = (λ₀ + λ)/2; a, c the elastic compliances of the step);
//!   where the tangent of the start dissipates nothing (g_u·δu_F + g_λ = 0 in an elastic state,
//!   e.g. at the peak of a brittle structure), the first iteration moves one DOF by a given
//!   increment instead, which takes the iterate into the inelastic range.
//!
//! Units in norms: moments and rotations are weighted by the mean element length ℓ
//! (M/ℓ in force norms, θ·ℓ in displacement norms), so one norm measures N and N·mm (mm and rad)
//! alike. Without it, the round-off of the moment residuals of stiff connections (∝ ε k_v ℓ³ θ)
//! would dominate and stall the iteration.
//!
//! Convergence: ‖r‖ ≤ tol · max(‖λF_ref‖, ‖R‖, 1 N) and ‖δu‖ ≤ tol_u ‖Δu‖ (the last
//! correction against the whole increment); the second test is waived when the residual is 1000
//! times below its tolerance (a linear step is exact after one solve), and the residual test is
//! waived when the correction is 1000 times below its tolerance while the residual has stopped
//! falling (the round-off floor of a stiff, finely meshed model under a tiny load, where
//! ‖r‖ ≈ ε‖K‖‖u‖ exceeds tol · 1 N), but only while ‖r‖ stays within [`ROUND_OFF_SLACK`] times
//! its tolerance or below tol times the increment's first residual (a diverged iterate is not at
//! a round-off floor).
//!
//! Line search (Crisfield 1991, *Non-linear Finite Element Analysis of Solids and Structures*
//! vol. 1, §9.5; off by default, `newton.line_search = true`): along a correction (δu, δλ),
//! g(s) = δu·r(u + s δu, λ + s δλ), g(0) = δu·r(u, λ). Where the full correction overshoots —
//! g(1) of the other sign than g(0), |g(1)| > ψ|g(0)| with ψ = 0.8, and the residual norm grew —
//! the iterate goes back to the root of the secant, s = g(0)/(g(0) − g(1)) (at least 0.1), once
//! per correction, and the iteration goes on from there. Not after the predictor, which starts
//! from equilibrium (g(0) = 0). Where no correction overshoots (every converging step of a
//! hardening path) nothing changes: it costs the two dot products. The assemblies it takes are
//! counted in the run's work. Measured (docs/performance.md): it saves cuts and assemblies on
//! some crushing paths and costs more on others, so it is the user's choice, not the default.

use super::assembly::Structure;
use super::linear_system::LinearError;
use crate::error::SolveError;

/// Iteration after which the open/closed status of contact points is frozen (theory.md §6.5).
const FREEZE_CONTACT_AFTER: usize = 8;

/// Iteration limits and tolerances.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonSettings {
    /// Maximum corrections per increment.
    pub max_iterations: usize,
    /// Relative residual tolerance.
    pub tolerance: f64,
    /// Relative correction tolerance.
    pub displacement_tolerance: f64,
    /// Whether corrections that overshoot are shortened by a line search.
    pub line_search: bool,
}

/// How far above its tolerance the residual may stay at the round-off floor (the waiver of the
/// residual test, see the module's "Convergence"): 1000, i.e. a relative residual of 1e-3 with the
/// default tolerance 1e-6 — or, where the reference is the 1 N floor (an imposed strain on a
/// determinate beam: no load, no reactions), down to the tolerance times the residual the
/// increment started from. A stiff, finely meshed model under a tiny load stalls within a few
/// times its tolerance; an iterate that diverged (the load above what the structure carries,
/// displacements of 1e3 to 1e27 mm) stalls many orders of magnitude above both and is not taken.
pub const ROUND_OFF_SLACK: f64 = 1e3;

/// The line search's tolerance ψ: a correction is kept when |g(1)| ≤ ψ |g(0)| (Crisfield's 0.8).
const LINE_SEARCH_PSI: f64 = 0.8;

/// How an increment converged.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StepReport {
    /// Number of linear solves (corrections).
    pub iterations: usize,
    /// Relative residual ‖r‖ / max(‖λF‖, ‖R‖, 1 N) before each correction and at convergence.
    pub residuals: Vec<f64>,
    /// How many times the increment was halved before it converged.
    pub cuts: u32,
    /// Uzawa multiplier updates of the converged increment.
    pub uzawa: usize,
    /// Corrections shortened by the line search (in all the Newton passes of the converged
    /// increment, its Uzawa updates included).
    pub line_searches: usize,
}

/// A linear combination Σ c_k u_k of up to four global DOFs, as (DOF, c) pairs (unused ones
/// have c = 0): the measure of an indirect displacement control.
pub type Terms = [(usize, f64); 4];

/// The path constraint of an increment.
#[derive(Debug, Clone, Copy)]
pub enum Constraint<'a> {
    /// λ fixed.
    Load,
    /// Global DOF `dof` must reach `target`.
    Displacement {
        /// Global DOF index (free).
        dof: usize,
        /// Value to reach.
        target: f64,
    },
    /// Indirect displacement control (de Borst 1987): the linear combination Σ c_k u_k of up to
    /// four global DOFs `terms` = [(dof, c)] must reach `target`,
    /// δλ = (target − Σc(u + δu_R))/Σc δu_F (a relative rotation θ_j − θ_i, or the slip
    /// u_b − u_a + h_a θ_a + h_b θ_b at a node).
    Indirect {
        /// (global DOF, coefficient) pairs; unused ones have c = 0.
        terms: Terms,
        /// Value to reach.
        target: f64,
    },
    /// Cylindrical arc of length `dl` from the committed state; `previous` is the last converged
    /// increment (empty at the first step), `sign` the predictor direction when there is none.
    Arc {
        /// Arc length (weighted norm of Δu).
        dl: f64,
        /// Previous converged increment Δu (global DOFs) or empty.
        previous: &'a [f64],
        /// Predictor sign when `previous` is empty.
        sign: f64,
    },
    /// The energy dissipated in the increment, ΔG of [`super::control::dissipation`], must
    /// reach `target` = Δτ [N·mm].
    Dissipation {
        /// Δτ [N·mm].
        target: f64,
        /// Load factor at the start of the increment, λ₀.
        lambda0: f64,
        /// The elastic compliances of the stage (a = F_fixed·u_e, c = F_ref·u_e).
        compliance: super::control::dissipation::Compliance,
        /// (global DOF, increment): the predictor where the tangent dissipates nothing (an
        /// elastic state, where ∂ΔG/∂λ along the tangent vanishes): that DOF moves by the
        /// increment in the first iteration.
        predictor: (usize, f64),
    },
}

/// Work vectors reused across iterations and steps.
pub struct Workspace {
    f_int: Vec<f64>,
    r: Vec<f64>,
    du_f: Vec<f64>,
    fixed: Vec<f64>,
    /// The last correction δu (global DOFs), for the line search.
    step: Vec<f64>,
    /// The residual the last correction was solved for, for the line search.
    r0: Vec<f64>,
}

impl Workspace {
    /// Vectors for `n_dofs` global DOFs and `n_eq` equations.
    pub fn new(n_dofs: usize, n_eq: usize) -> Self {
        Self {
            f_int: vec![0.0; n_dofs],
            r: vec![0.0; n_eq],
            du_f: vec![0.0; n_eq],
            fixed: vec![0.0; n_dofs],
            step: vec![0.0; n_dofs],
            r0: vec![0.0; n_eq],
        }
    }

    /// Sets the load held constant in every later increment, F_fixed (global DOFs).
    pub fn set_fixed_load(&mut self, f: &[f64]) {
        self.fixed.copy_from_slice(f);
    }

    /// The load held constant, F_fixed.
    pub fn fixed_load(&self) -> &[f64] {
        &self.fixed
    }

    /// Internal forces from the last assembly.
    pub fn internal_force(&self) -> &[f64] {
        &self.f_int
    }
}

/// The committed state an increment starts from.
pub struct Start<'a> {
    /// Displacements (global DOFs).
    pub u: &'a [f64],
}

/// Solves one increment in place: `u`, `lambda` enter as the start of the iteration (for load
/// control λ is already the new value) and leave converged. On error the element trial states
/// are left as they are; the caller reverts them.
#[allow(clippy::too_many_arguments)]
pub fn solve_increment(
    st: &mut Structure,
    ws: &mut Workspace,
    start: &Start<'_>,
    u: &mut [f64],
    lambda: &mut f64,
    f_ref: &[f64],
    constraint: Constraint<'_>,
    settings: NewtonSettings,
    step: usize,
) -> Result<StepReport, SolveError> {
    let mut report = StepReport::default();
    let mut last_du = f64::INFINITY;
    // equation of the largest weighted component of the last correction
    let mut largest_correction = None;
    let mut previous_norm = f64::INFINITY;
    // the residual before the first correction: the imbalance the increment starts from
    let mut first_norm = f64::INFINITY;
    let mut it = 0;
    let mut line_search: Option<(f64, f64)> = None;
    loop {
        st.assemble(u, &mut ws.f_int, true)
            .map_err(|e| SolveError::ElementFailed {
                step,
                element: e.element,
                error: e.error,
            })?;
        let (norm, reference) = residual(st, ws, f_ref, *lambda);
        if !norm.is_finite() {
            return Err(SolveError::NonFinite {
                step,
                what: st.locate_non_finite().unwrap_or_else(|| "the residual force".into()),
            });
        }
        report.residuals.push(norm / reference);
        let total = weighted_distance(st, u, start.u);
        let small_correction = last_du <= settings.displacement_tolerance * total;
        // Round-off floor: a correction 1000 times below its tolerance while the residual has
        // stopped falling (less than ×10 in the last iteration) means the state is exact to
        // round-off; the residual of a stiff fine mesh under a tiny load cannot go lower.
        // The residual must still be small, though: within ROUND_OFF_SLACK times its tolerance,
        // or below the tolerance times the imbalance the increment started from. A diverged
        // iterate also has a correction tiny against its (huge) distance from the start, and a
        // residual that no longer falls, but far above both.
        if it == 0 {
            first_norm = norm;
        }
        let at_round_off = it >= 2
            && last_du <= 1e-3 * settings.displacement_tolerance * total
            && norm >= 0.1 * previous_norm
            && norm <= (ROUND_OFF_SLACK * settings.tolerance * reference).max(settings.tolerance * first_norm);
        if it > 0
            && ((norm <= settings.tolerance * reference
                && (small_correction || norm <= 1e-3 * settings.tolerance * reference))
                || at_round_off)
        {
            report.iterations = it;
            return Ok(report);
        }
        // line search (Crisfield 1991, §9.5): g(s) = δu·r(u₀ + s δu, λ₀ + s δλ); where the full
        // correction overshoots (g(1) of the other sign than g(0), and |g(1)| > ψ|g(0)|), go back
        // to the secant's root s = g(0)/(g(0) − g(1)) ≥ 0.1, once per iteration
        if let Some((g0, dlambda)) = line_search.take() {
            let g1: f64 = (0..ws.f_int.len())
                .filter_map(|d| st.equation(d).map(|q| ws.step[d] * ws.r[q]))
                .sum();
            if g0 * g1 < 0.0 && g1.abs() > LINE_SEARCH_PSI * g0.abs() && norm > previous_norm {
                let back = 1.0 - (g0 / (g0 - g1)).max(0.1);
                for (ud, sd) in u.iter_mut().zip(&ws.step) {
                    *ud -= back * sd;
                }
                *lambda -= back * dlambda;
                last_du *= 1.0 - back;
                report.line_searches += 1;
                continue;
            }
        }
        previous_norm = norm;
        if it == settings.max_iterations {
            let largest_residual = (0..ws.f_int.len())
                .filter_map(|d| st.equation(d).map(|q| (q, (ws.r[q] * st.norm_weight(d)).abs())))
                .max_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(q, _)| q);
            let words = |q: Option<usize>| q.map_or_else(|| "no DOF".to_string(), |q| st.describe_equation(q));
            return Err(SolveError::NotConverged {
                step,
                load_factor: *lambda,
                iterations: it,
                residual: norm,
                tolerance: settings.tolerance * reference,
                correction: last_du / total.max(f64::MIN_POSITIVE),
                correction_tolerance: settings.displacement_tolerance,
                residual_at: words(largest_residual),
                correction_at: words(largest_correction),
            });
        }
        if it == FREEZE_CONTACT_AFTER {
            st.freeze_contact(true);
        }
        st.system.factor().map_err(|e| singular(st, step, e))?;
        if settings.line_search {
            ws.r0.copy_from_slice(&ws.r);
        }
        let dlambda = match constraint {
            Constraint::Load => {
                st.system.solve_in_place(&mut ws.r).map_err(|e| singular(st, step, e))?;
                0.0
            }
            _ => {
                for (d, &f) in f_ref.iter().enumerate() {
                    if let Some(q) = st.equation(d) {
                        ws.du_f[q] = f;
                    }
                }
                st.system
                    .solve_pair_in_place(&mut ws.r, &mut ws.du_f)
                    .map_err(|e| singular(st, step, e))?;
                load_factor_correction(st, ws, start, u, *lambda, f_ref, constraint, it, step)?
            }
        };
        let mut du2 = 0.0;
        let mut du_max = -1.0;
        let mut g0 = 0.0;
        for (d, ud) in u.iter_mut().enumerate() {
            ws.step[d] = 0.0;
            if let Some(q) = st.equation(d) {
                let du = ws.r[q]
                    + dlambda
                        * if matches!(constraint, Constraint::Load) {
                            0.0
                        } else {
                            ws.du_f[q]
                        };
                *ud += du;
                ws.step[d] = du;
                g0 += du * ws.r0[q];
                let weighted = (du / st.norm_weight(d)).abs();
                du2 += weighted * weighted;
                if weighted > du_max {
                    (du_max, largest_correction) = (weighted, Some(q));
                }
            }
        }
        *lambda += dlambda;
        last_du = du2.sqrt();
        // not after the predictor: it starts from equilibrium (g(0) = 0), and where it crosses
        // into yielding the overshoot is the step's, which the corrections take back
        if settings.line_search && it >= 1 {
            line_search = Some((g0, dlambda));
        }
        it += 1;
    }
}

/// Fills `ws.r` with the free part of λF_ref + F_fixed − F_int and returns (‖r‖, reference),
/// weighted.
fn residual(st: &Structure, ws: &mut Workspace, f_ref: &[f64], lambda: f64) -> (f64, f64) {
    let (mut r2, mut fext2, mut reac2) = (0.0, 0.0, 0.0);
    for (d, ((&fi, &fr), &fc)) in ws.f_int.iter().zip(f_ref).zip(&ws.fixed).enumerate() {
        let (w, fe) = (st.norm_weight(d), lambda * fr + fc);
        fext2 += (w * fe).powi(2);
        match st.equation(d) {
            Some(q) => {
                ws.r[q] = fe - fi;
                r2 += (w * (fe - fi)).powi(2);
            }
            None => reac2 += (w * (fi - fe)).powi(2),
        }
    }
    (r2.sqrt(), fext2.sqrt().max(reac2.sqrt()).max(1.0))
}

/// Weighted ‖u − u0‖ over the free DOFs (rotations × ℓ).
fn weighted_distance(st: &Structure, u: &[f64], u0: &[f64]) -> f64 {
    u.iter()
        .zip(u0)
        .enumerate()
        .filter(|(d, _)| st.equation(*d).is_some())
        .map(|(d, (a, b))| ((a - b) / st.norm_weight(d)).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// δλ of the displacement, arc-length or dissipation constraint (ws.r = δu_R, ws.du_f = δu_F)
/// at the iterate (`u`, `lambda`).
#[allow(clippy::too_many_arguments)]
fn load_factor_correction(
    st: &Structure,
    ws: &Workspace,
    start: &Start<'_>,
    u: &[f64],
    lambda: f64,
    f_ref: &[f64],
    constraint: Constraint<'_>,
    it: usize,
    step: usize,
) -> Result<f64, SolveError> {
    match constraint {
        Constraint::Load => Ok(0.0),
        Constraint::Displacement { dof, target } => {
            let q = st.equation(dof).ok_or(SolveError::Singular {
                step,
                detail: "the controlled DOF is restrained".into(),
            })?;
            let scale = ws.du_f.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            if ws.du_f[q].is_nan() || ws.du_f[q].abs() <= 1e-12 * scale {
                return Err(SolveError::Singular {
                    step,
                    detail: format!(
                        "the controlled DOF ({}) does not move under the reference load",
                        st.describe_equation(q)
                    ),
                });
            }
            Ok((target - u[dof] - ws.r[q]) / ws.du_f[q])
        }
        Constraint::Indirect { terms, target } => {
            // scale: Σ|c δu_F|, against which a vanishing Σc δu_F is judged
            let (mut cu, mut cr, mut cf, mut scale) = (0.0, 0.0, 0.0, 0.0);
            for (dof, c) in terms {
                cu += c * u[dof];
                // a restrained DOF keeps its value: no correction
                if let Some(q) = st.equation(dof) {
                    cr += c * ws.r[q];
                    cf += c * ws.du_f[q];
                    scale += (c * ws.du_f[q]).abs();
                }
            }
            if !cf.is_finite() || cf.abs() <= 1e-12 * scale {
                return Err(SolveError::Singular {
                    step,
                    detail: "the indirectly controlled quantity does not change under the reference load".into(),
                });
            }
            Ok((target - cu - cr) / cf)
        }
        Constraint::Arc { dl, previous, sign } => {
            let (mut ff, mut fa, mut aa, mut fp, mut ap) = (0.0, 0.0, 0.0, 0.0, 0.0);
            for (d, (&ud, &u0)) in u.iter().zip(start.u).enumerate() {
                let Some(q) = st.equation(d) else { continue };
                let w2 = st.norm_weight(d).powi(-2);
                let a = ud - u0 + ws.r[q];
                let f = ws.du_f[q];
                let p = if it == 0 {
                    previous.get(d).copied().unwrap_or(0.0)
                } else {
                    ud - u0
                };
                ff += w2 * f * f;
                fa += w2 * f * a;
                aa += w2 * a * a;
                fp += w2 * f * p;
                ap += w2 * a * p;
            }
            if it == 0 {
                let dir = if previous.is_empty() || fp == 0.0 {
                    sign
                } else {
                    fp.signum()
                };
                return Ok(dir * dl / ff.sqrt());
            }
            let (a1, a2, a3) = (ff, 2.0 * fa, aa - dl * dl);
            let disc = a2 * a2 - 4.0 * a1 * a3;
            if disc < 0.0 || a1 <= 0.0 {
                return Err(SolveError::NoArcRoot { step, iteration: it });
            }
            let roots = [(-a2 + disc.sqrt()) / (2.0 * a1), (-a2 - disc.sqrt()) / (2.0 * a1)];
            // Δu_new·Δu_old = (a + δλ f)·p
            let score = |l: f64| ap + l * fp;
            Ok(if score(roots[0]) >= score(roots[1]) {
                roots[0]
            } else {
                roots[1]
            })
        }
        Constraint::Dissipation {
            target,
            lambda0,
            compliance,
            predictor,
        } => {
            let g = compliance.dissipated(f_ref, &ws.fixed, start.u, u, lambda0, lambda);
            let g_lambda = compliance.d_lambda(f_ref, start.u, u, lambda);
            let (mut gr, mut gf, mut scale) = (0.0, 0.0, 0.0_f64);
            for d in 0..u.len() {
                if let Some(q) = st.equation(d) {
                    let w = compliance.d_u(f_ref, &ws.fixed, lambda0, lambda, d);
                    gr += w * ws.r[q];
                    gf += w * ws.du_f[q];
                    scale = scale.max((w * ws.du_f[q]).abs());
                }
            }
            let denominator = gf + g_lambda;
            let degenerate = !denominator.is_finite() || denominator.abs() <= 1e-9 * scale.max(g_lambda.abs());
            if degenerate && it == 0 {
                if let Some(q) = st.equation(predictor.0) {
                    if ws.du_f[q].is_finite() && ws.du_f[q] != 0.0 {
                        return Ok((predictor.1 - ws.r[q]) / ws.du_f[q]);
                    }
                }
            }
            if degenerate {
                return Err(SolveError::Singular {
                    step,
                    detail: "the dissipation constraint does not depend on the load factor here (an elastic \
                             state: nothing dissipates)"
                        .into(),
                });
            }
            Ok(-(g - target + gr) / denominator)
        }
    }
}

fn singular(st: &Structure, step: usize, e: LinearError) -> SolveError {
    SolveError::Singular {
        step,
        detail: match e {
            LinearError::Singular(q) => format!("no stiffness against {}", st.describe_equation(q)),
            LinearError::NonFinite | LinearError::ZeroPivot(_) => match st.weakest_equation() {
                Some(w) => format!("numerically singular: the weakest is {w}"),
                None => "the solution is not finite (a numerically singular tangent)".into(),
            },
            LinearError::Other(m) => m,
        },
    }
}
