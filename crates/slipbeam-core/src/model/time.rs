//! The time-dependent concrete of the slab (`layers.concrete.time`, [`TimeSpec`]), checked and
//! fitted: the code's creep compliance as a Dirichlet series ([`DirichletSeries`]) that the slab's
//! concrete fibres creep by ([`crate::section::creep`]), the age at the start and the code's
//! shrinkage.
//!
//! Time needs stages: it passes only in the stages with a `duration`, and a time-dependent
//! concrete without such a stage (or a duration without one) is refused.

use crate::check::{short, Checker};
use crate::material::creep::{CementClass, CreepCode, CreepConcrete, DirichletSeries, DirichletSpec};
use crate::section::creep::{CreepMethod, LayerCreep};
use crate::section::Section;
use crate::spec::{CementName, CodeName, CreepMethodName, ModelSpec, PartSpec, SectionSpec, TimeSpec};
use std::sync::Arc;

/// The age the slab must have when it first carries load [days] (the codes' formulas start at
/// one day).
pub const MIN_LOADING_AGE: f64 = 1.0;

/// The slab's time-dependent concrete, ready to run.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeModel {
    /// The creep of the concrete fibres.
    pub creep: Arc<LayerCreep>,
    /// Age of the concrete at the start of the first stage [days].
    pub age: f64,
    /// The code's shrinkage strains the slab in the stages with a duration.
    pub shrinkage: bool,
}

impl TimeModel {
    /// The code's free shrinkage strain ε_cs(t) − ε_cs(t_j) of the concrete at the age `t` of a
    /// slab joined at the age `t_j` [days] (negative: a shortening; 0 without shrinkage).
    pub fn shrinkage_since(&self, t_j: f64, t: f64) -> f64 {
        if !self.shrinkage || t <= t_j {
            return 0.0;
        }
        let c = self.creep.series.concrete();
        c.shrinkage(t) - c.shrinkage(t_j)
    }
}

/// Checks the `time` of the layers against the stages and fits the series; the slab's section
/// `slab` (if it was built) is the one whose concrete creeps.
pub(super) fn build(c: &mut Checker, spec: &ModelSpec, slab: Option<&Section>) -> Option<TimeModel> {
    if spec.layers.steel.time.is_some() {
        c.push(
            "layers.steel.time",
            "only the slab's concrete creeps and shrinks: give `time` under layers.concrete",
        );
    }
    let sustained: Vec<usize> = (0..spec.stages.len())
        .filter(|&k| spec.stages[k].duration.is_some())
        .collect();
    let Some(t) = &spec.layers.concrete.time else {
        for k in sustained {
            c.push(
                format!("stages[{k}].duration"),
                "time passes only for a time-dependent concrete: give layers.concrete.time (the code, rh, h0, \
                 age), or leave the duration out",
            );
        }
        return None;
    };
    let path = "layers.concrete.time";
    let before = c.issues.len();
    if sustained.is_empty() {
        c.push(
            path,
            "the concrete creeps and shrinks, but no time passes: give the stage whose loads are sustained a \
             `duration` [days] (time needs `stages`)",
        );
    }
    if matches!(spec.layers.concrete.section, SectionSpec::Elastic(_)) {
        c.push(
            path,
            "an elastic section has no concrete fibres to creep: give the slab as a rectangle (its material may be \
             elastic) or as fibres of a concrete",
        );
    }
    let default_fcm = slab.and_then(|s| match s {
        Section::Fiber(f) => (0..f.fibers().len())
            .filter(|&i| f.is_concrete(i))
            .find_map(|i| f.law_of(i).compressive_strength()),
        Section::Elastic(_) => None,
    });
    if let Some(Section::Fiber(f)) = slab {
        if !(0..f.fibers().len()).any(|i| f.is_concrete(i)) {
            c.push(
                path,
                "the slab has no concrete fibres to creep: give it a rectangle or fibres of a concrete law",
            );
        }
    }
    let fcm = match (t.fcm, default_fcm) {
        (Some(f), _) | (None, Some(f)) => f,
        (None, None) => {
            c.push(
                format!("{path}.fcm"),
                "missing: the slab's material is not a concrete law with an f_cm; give the mean strength [MPa]",
            );
            f64::NAN
        }
    };
    let mut range = |key: &str, v: f64, lo: f64, hi: f64, unit: &str| {
        if !(v.is_finite() && (lo..=hi).contains(&v)) {
            c.push(
                format!("{path}.{key}"),
                format!("must lie in {lo} to {hi}{unit}, got {}", short(v)),
            );
        }
    };
    if t.fcm.is_some() || fcm.is_finite() {
        range("fcm", fcm, 12.0, 98.0, " MPa");
    }
    range("rh", t.rh, 20.0, 100.0, " %");
    range("h0", t.h0, 10.0, 5000.0, " mm");
    range("age", t.age, 0.0, 36_500.0, " days");
    range("drying", t.drying, 0.5, 36_500.0, " days");
    let method = match (t.method, t.chi) {
        (CreepMethodName::Step, None) => CreepMethod::Step,
        (CreepMethodName::Step, Some(_)) => {
            c.push(
                format!("{path}.chi"),
                "is the ageing coefficient of method = \"age_adjusted\"; the step-by-step method needs none",
            );
            CreepMethod::Step
        }
        (CreepMethodName::AgeAdjusted, chi) => {
            let chi = chi.unwrap_or(crate::material::creep::DEFAULT_AGING_COEFFICIENT);
            range("chi", chi, 0.0, 1.0, "");
            CreepMethod::AgeAdjusted { chi }
        }
    };
    loading_age(c, spec, t);
    if c.issues.len() > before {
        return None;
    }
    let code = match t.code {
        CodeName::Ec2 => CreepCode::Ec2AnnexB,
        CodeName::Mc2010 => CreepCode::FibMc2010,
    };
    let cement = match t.cement {
        CementName::S => CementClass::S,
        CementName::N => CementClass::N,
        CementName::R => CementClass::R,
    };
    let fitted = CreepConcrete::new(code, fcm, cement, t.rh, t.h0, t.drying)
        .and_then(|concrete| DirichletSeries::fit(concrete, DirichletSpec::default()));
    match fitted {
        Ok(series) => Some(TimeModel {
            creep: Arc::new(LayerCreep { series, method }),
            age: t.age,
            shrinkage: t.shrinkage,
        }),
        Err(e) => {
            c.push(path, e.to_string());
            None
        }
    }
}

/// The slab must be [`MIN_LOADING_AGE`] old when it first carries load: at the start, or at the
/// stage that activates it (after the durations of the stages before).
fn loading_age(c: &mut Checker, spec: &ModelSpec, t: &TimeSpec) {
    let joins = |k: usize| {
        spec.stages[k]
            .activate
            .iter()
            .any(|p| matches!(p, PartSpec::Name(n) if n == "slab"))
    };
    let first = (0..spec.stages.len()).find(|&k| joins(k)).unwrap_or(0);
    let age = t.age
        + spec.stages[..first]
            .iter()
            .filter_map(|s| s.duration)
            .filter(|d| d.is_finite())
            .sum::<f64>();
    if age.is_finite() && age < MIN_LOADING_AGE && !spec.stages.is_empty() {
        let (at, what) = if first == 0 && !joins(0) {
            ("layers.concrete.time.age".to_string(), "from the start".to_string())
        } else {
            (format!("stages[{first}]"), format!("from stage {first} on"))
        };
        c.push(
            at,
            format!(
                "the slab carries load {what} at the age {} days; the creep formulas need it at least {MIN_LOADING_AGE} \
                 day old: a later age, or a longer duration of the stages before",
                short(age)
            ),
        );
    }
}
