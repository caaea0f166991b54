//! Newton–Raphson for one increment with a fixed external load:
//! r(u) = F_ext − F_int(u) on the free DOFs, K δu = r, u ← u + δu, until
//! ‖r‖ ≤ tol · max(‖F_ext‖, ‖R‖, 1 N) (R = support reactions; theory.md §7).
//!
//! Moments enter every norm divided by the mean element length ℓ (a nodal moment M is worth a
//! couple of forces M/ℓ over an element), so that forces [N] and moments [N·mm] are measured in
//! one unit. Without it, the round-off floor of the moment residuals of stiff connections
//! (∝ ε_machine · k_v ℓ³ θ) would dominate and stall the iteration.

use super::assembly::Structure;
use super::linear_system::LinearError;
use crate::error::SolveError;

/// Iteration limits and tolerance.
#[derive(Debug, Clone, Copy)]
pub struct NewtonSettings {
    /// Maximum corrections per increment.
    pub max_iterations: usize,
    /// Relative residual tolerance.
    pub tolerance: f64,
}

/// How an increment converged.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StepReport {
    /// Number of linear solves (corrections).
    pub iterations: usize,
    /// Relative residual ‖r‖ / max(‖F_ext‖, ‖R‖, 1 N) before each correction and at convergence.
    pub residuals: Vec<f64>,
}

/// Work vectors reused across iterations and steps.
pub struct Workspace {
    f_int: Vec<f64>,
    rhs: Vec<f64>,
}

impl Workspace {
    /// Vectors for `n_dofs` global DOFs and `n_eq` equations.
    pub fn new(n_dofs: usize, n_eq: usize) -> Self {
        Self {
            f_int: vec![0.0; n_dofs],
            rhs: vec![0.0; n_eq],
        }
    }

    /// Internal forces from the last assembly.
    pub fn internal_force(&self) -> &[f64] {
        &self.f_int
    }
}

/// Solves one increment in place. On error the element trial states are left as they are; the
/// caller reverts them.
pub fn solve_step(
    st: &mut Structure,
    u: &mut [f64],
    f_ext: &[f64],
    settings: NewtonSettings,
    ws: &mut Workspace,
    step: usize,
    load_factor: f64,
) -> Result<StepReport, SolveError> {
    let mut report = StepReport::default();
    let mut it = 0;
    loop {
        st.assemble(u, &mut ws.f_int, true).map_err(|e| SolveError::Singular {
            step,
            detail: format!("element {} failed: {}", e.element + 1, e.reason),
        })?;
        let (mut r2, mut fext2, mut reac2) = (0.0, 0.0, 0.0);
        for (d, (&fi, &fe)) in ws.f_int.iter().zip(f_ext).enumerate() {
            let w = st.norm_weight(d);
            fext2 += (w * fe).powi(2);
            match st.equation(d) {
                Some(q) => {
                    ws.rhs[q] = fe - fi;
                    r2 += (w * (fe - fi)).powi(2);
                }
                None => reac2 += (w * (fi - fe)).powi(2),
            }
        }
        let reference = fext2.sqrt().max(reac2.sqrt()).max(1.0);
        let norm = r2.sqrt();
        if !norm.is_finite() {
            return Err(SolveError::NonFinite {
                step,
                what: "the residual force".into(),
            });
        }
        report.residuals.push(norm / reference);
        if norm <= settings.tolerance * reference {
            report.iterations = it;
            return Ok(report);
        }
        if it == settings.max_iterations {
            return Err(SolveError::NotConverged {
                step,
                load_factor,
                iterations: it,
                residual: norm,
                tolerance: settings.tolerance * reference,
            });
        }
        st.system.solve(&mut ws.rhs).map_err(|e| SolveError::Singular {
            step,
            detail: match e {
                LinearError::Singular(q) => {
                    format!("no stiffness against {}", st.describe_equation(q))
                }
                LinearError::NonFinite => "the solution is not finite".into(),
                LinearError::Other(m) => m,
            },
        })?;
        for (d, ud) in u.iter_mut().enumerate() {
            if let Some(q) = st.equation(d) {
                *ud += ws.rhs[q];
            }
        }
        it += 1;
    }
}
