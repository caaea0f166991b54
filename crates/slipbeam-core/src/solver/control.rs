//! Path control. Load control: λ_n = target · n / steps, each increment solved by Newton from the
//! last converged state; element states are committed only after convergence. A failed
//! increment reverts every trial state and stops the analysis, keeping the converged steps.

use super::assembly::Structure;
use super::newton::{solve_step, NewtonSettings, Workspace};
use crate::element::Transform;
use crate::error::SolveError;
use crate::model::Model;
use crate::results::{Results, StepResult};
use crate::spec::{AnalysisSpec, LoadControlSpec};

/// Runs the analysis of `model`. Always returns the converged part of the path; `stopped`
/// says why it ended early, if it did.
pub fn analyse(model: &Model) -> Results {
    let mut results = Results::new(model);
    let mut st = match Structure::new(model, Transform::Linear) {
        Ok(st) => st,
        Err(e) => {
            results.stopped = Some(SolveError::Singular {
                step: 0,
                detail: format!("{e:?}"),
            });
            return results;
        }
    };
    let AnalysisSpec::LoadControl(LoadControlSpec {
        steps,
        target,
        max_iterations,
        tolerance,
    }) = model.analysis;
    let settings = NewtonSettings {
        max_iterations,
        tolerance,
    };
    let n = model.n_dofs();
    let mut ws = Workspace::new(n, st.n_equations());
    let mut u = vec![0.0; n];
    let mut f_ext = vec![0.0; n];
    for step in 1..=steps {
        let lambda = target * step as f64 / steps as f64;
        for (fe, &fr) in f_ext.iter_mut().zip(&model.load) {
            *fe = lambda * fr;
        }
        let mut trial = u.clone();
        match solve_step(&mut st, &mut trial, &f_ext, settings, &mut ws, step, lambda) {
            Ok(report) => {
                st.commit();
                u = trial;
                results.steps.push(StepResult::capture(
                    &st,
                    model,
                    lambda,
                    report,
                    &u,
                    ws.internal_force(),
                    &f_ext,
                ));
            }
            Err(e) => {
                st.revert();
                results.stopped = Some(e);
                break;
            }
        }
    }
    results
}
