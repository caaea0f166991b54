//! Goal: the creep of the concrete fibres of a fibre section (`section/creep.rs`) reproduces the
//! code's creep: under a constant stress the compliance J(t, t₀) of EN 1992-1-1 Annex B, under a
//! constant strain the relaxation of the Volterra equation with that J, the age-adjusted method
//! its closed forms; the section tangent is consistent through creep steps (also with cracked
//! fibres, on the branch without creep of the step's stress change); a fibre whose compression
//! creeps is not taken for a crack; commit/revert keep the committed history.
//!
//! Model: EN 1992-1-1 Annex B concrete f_cm = 38 MPa, RH = 50 %, h₀ = 150 mm, cement N, drying
//! from 7 d, its default Dirichlet series. (1)–(3) a uniform section of 4 elastic fibres
//! (100 × 100 mm) of E_law = E_c (s = 1) or E_c/2 (s = 2), counted as the concrete
//! (`with_concrete_law(0)`), under an axial strain or force only. (4)–(5) a 1000 × 150 mm slab in
//! 10 layers of EC2 concrete (f_cm = 38) with a 500 mm² bilinear rebar 30 mm above the bottom.
//!
//! References (independent of the program's output):
//! * J(t, t₀) of the code ([`CreepConcrete::compliance`]); a fibre follows s J (module doc of
//!   `section/creep.rs`: 1/E_law + s[1/E(t₀) − 1/E_c + C] = s J);
//! * R(t, t₀) by the trapezoidal solution of the Volterra equation
//!   J(t_k, t₀) R₀ + Σ ½[J(t_k, t_{i−1}) + J(t_k, t_i)](R_i − R_{i−1}) = 1 with the code's J
//!   (Bažant 1972), written here, its convergence checked (20 against 40 steps per decade);
//! * the age-adjusted effective modulus (Trost 1967; Bažant 1972) in closed form:
//!   σ(t) = σ₀ [1 − φ₀/(1 + χ φ₀)] at a constant strain, ε(t) = σ₀ J(t, t₀) at a constant stress,
//!   φ₀ = E(t₀) J(t, t₀) − 1;
//! * central finite differences of the section force for the tangent;
//! * for a fibre relaxing on the EC2 law's linear unloading line (slope E₀ = 1.05 E_cm), the
//!   age-adjusted closed form with φ′ = s E₀ C(t, t₀), and the same stress whatever the law's
//!   tension branch.
//!
//! Tolerances: 1 % for the step-by-step creep and relaxation (the Dirichlet series fits J within
//! about 0.2 %, plus the time stepping); 1e-9 relative for the age-adjusted closed forms (exact
//! algebra); 1e-6 relative (to √(k_ii k_jj)) for the tangent; bit-identical for revert.

use slipbeam_core::material::creep::{CementClass, CreepCode, CreepConcrete, DirichletSeries, DirichletSpec};
use slipbeam_core::material::{Bilinear, ConcreteEc2, Increment, TensionBranch, UniState, UniaxialLaw};
use slipbeam_core::section::builders::rectangle;
use slipbeam_core::section::creep::{CreepMethod, LayerCreep};
use slipbeam_core::section::{Fiber, FiberSection, Imposed, Section, Vec2};
use std::sync::Arc;

/// 50 years [days].
const FIFTY_YEARS: f64 = 50.0 * 365.25;
/// Area of the uniform section [mm²].
const AREA: f64 = 100.0 * 100.0;

fn concrete() -> CreepConcrete {
    concrete_by(CreepCode::Ec2AnnexB)
}

fn concrete_by(code: CreepCode) -> CreepConcrete {
    CreepConcrete::new(code, 38.0, CementClass::N, 50.0, 150.0, 7.0).expect("valid concrete")
}

fn layer(method: CreepMethod) -> Arc<LayerCreep> {
    layer_by(CreepCode::Ec2AnnexB, method)
}

fn layer_by(code: CreepCode, method: CreepMethod) -> Arc<LayerCreep> {
    let series = DirichletSeries::fit(concrete_by(code), DirichletSpec::default()).expect("fit");
    Arc::new(LayerCreep { series, method })
}

fn fibres(s: &Section) -> &FiberSection {
    match s {
        Section::Fiber(f) => f,
        Section::Elastic(_) => unreachable!("a fibre section"),
    }
}

/// 4 elastic fibres of modulus `e_law` (100 × 100 mm), the layer's concrete, creeping by `layer`.
fn uniform(e_law: f64, layer: Arc<LayerCreep>) -> Section {
    let fibers = rectangle(100.0, 100.0, 4, 0);
    Section::Fiber(
        FiberSection::new(fibers, vec![UniaxialLaw::Elastic { e: e_law }])
            .with_concrete_law(0)
            .with_creep(layer),
    )
}

/// Durations 10^(lo + k/n), k = 0 … (hi − lo) n [days] (exact powers of ten at k = multiples of
/// n).
fn log_grid(lo: i32, hi: i32, n: usize) -> Vec<f64> {
    (0..=((hi - lo) as usize * n))
        .map(|k| 10f64.powf(lo as f64 + k as f64 / n as f64))
        .collect()
}

/// Sets the trial axial strain that gives the axial force `n0` over `inc` (κ = 0), by Newton's
/// method on ε with the section tangent k₀₀ from `eps`; returns ε.
fn hold_force(s: &mut Section, n0: f64, mut eps: f64, inc: &Increment) -> f64 {
    for _ in 0..20 {
        s.set_trial([eps, 0.0], &Imposed::NONE, inc);
        let r = s.force()[0] - n0;
        if r.abs() <= 1e-13 * n0.abs() {
            return eps;
        }
        eps -= r / s.tangent()[0][0];
    }
    panic!("the axial force {n0} could not be held at {inc:?}");
}

/// σ₀ applied at `t0` (an instantaneous step) and held over steps of 6 per decade from 0.01 d to
/// 50 years; returns the largest |ε/(s σ₀ J(t, t₀)) − 1| from 1 d to 50 years after loading
/// (and checks the instantaneous strain s σ₀/E(t₀) to 1e-12).
fn creep_under_constant_stress(code: CreepCode, t0: f64, s: f64) -> f64 {
    let c = concrete_by(code);
    let sigma0 = -10.0;
    let n0 = sigma0 * AREA;
    let mut sec = uniform(c.creep_reference_modulus() / s, layer_by(code, CreepMethod::Step));
    let mut eps = hold_force(&mut sec, n0, 0.0, &Increment { t: t0, dt: 0.0 });
    sec.commit();
    let j0 = s * sigma0 * c.compliance(t0, t0);
    assert!((eps / j0 - 1.0).abs() < 1e-12, "t0 {t0} s {s}: ε₀ {eps} vs {j0}");
    let mut durations: Vec<f64> = log_grid(-2, 5, 6).into_iter().filter(|&d| d < FIFTY_YEARS).collect();
    durations.push(FIFTY_YEARS);
    let (mut t, mut worst) = (t0, 0.0f64);
    for d in durations {
        let inc = Increment { t, dt: t0 + d - t };
        eps = hold_force(&mut sec, n0, eps, &inc);
        sec.commit();
        t = t0 + d;
        for st in fibres(&sec).fiber_states() {
            assert!((st.sig / sigma0 - 1.0).abs() < 1e-12, "uniform stress held: {}", st.sig);
        }
        let reference = s * sigma0 * c.compliance(t, t0);
        let err = (eps / reference - 1.0).abs();
        if d >= 1.0 {
            worst = worst.max(err);
            assert!(err < 0.01, "t0 {t0} s {s} t − t0 = {d}: ε {eps} vs s σ₀ J {reference}");
        }
    }
    worst
}

/// (1) Creep under a constant stress: ε(t) = s σ₀ J(t, t₀) of the code within 1 % from 1 day to
/// 50 years, for s = 1 and 2 at t₀ = 28 and 7 d, by EN 1992-1-1 Annex B and by fib MC2010.
#[test]
fn creep_under_constant_stress_is_the_codes_compliance() {
    for code in [CreepCode::Ec2AnnexB, CreepCode::FibMc2010] {
        for (t0, s) in [(28.0, 1.0), (28.0, 2.0), (7.0, 1.0), (7.0, 2.0)] {
            let worst = creep_under_constant_stress(code, t0, s);
            eprintln!("{code:?}, constant stress, t0 = {t0} d, s = {s}: largest error of ε/(s σ₀ J) {worst:.3e}");
        }
    }
}

/// R(t₀ + d_k, t₀) [MPa] for the durations `d` (increasing, d₀ > 0) by the trapezoidal solution
/// of the Volterra equation with the code's J (module documentation); R at t₀ is E(t₀).
fn volterra_relaxation(c: &CreepConcrete, t0: f64, d: &[f64]) -> Vec<f64> {
    let mut t = vec![t0];
    t.extend(d.iter().map(|d| t0 + d));
    let mut r = vec![1.0 / c.compliance(t0, t0)];
    for k in 1..t.len() {
        let mut known = c.compliance(t[k], t0) * r[0];
        for i in 1..k {
            known += 0.5 * (c.compliance(t[k], t[i - 1]) + c.compliance(t[k], t[i])) * (r[i] - r[i - 1]);
        }
        let last = 0.5 * (c.compliance(t[k], t[k - 1]) + c.compliance(t[k], t[k]));
        r.push(r[k - 1] + (1.0 - known) / last);
    }
    r.remove(0);
    r
}

/// The value of `values` at the duration `d` of `grid` (which holds it).
fn at(grid: &[f64], values: &[f64], d: f64) -> f64 {
    let i = grid
        .iter()
        .position(|&g| (g / d - 1.0).abs() < 1e-12)
        .expect("the duration is on the grid");
    values[i]
}

/// (2) Relaxation under a constant strain ε₀ from t₀ = 28 d (steps of 10 per decade from 0.01 d):
/// σ(t)/ε₀ = R(t, t₀)/s within 1 % of the Volterra solution with the code's J, 1 to 10⁴ days
/// after loading, for s = 1 and 2.
#[test]
fn relaxation_under_constant_strain_is_the_volterra_solution() {
    let c = concrete();
    let t0 = 28.0;
    let checks = [1.0, 10.0, 100.0, 1000.0, 10_000.0];
    let (fine, finer) = (log_grid(-3, 4, 20), log_grid(-3, 4, 40));
    let (r20, r40) = (volterra_relaxation(&c, t0, &fine), volterra_relaxation(&c, t0, &finer));
    for &d in &checks {
        let (a, b) = (at(&fine, &r20, d), at(&finer, &r40, d));
        assert!((a / b - 1.0).abs() < 1e-3, "the reference converges: R({d}) {a} vs {b}");
    }
    let eps0 = -3e-4;
    for s in [1.0, 2.0] {
        let mut sec = uniform(c.creep_reference_modulus() / s, layer(CreepMethod::Step));
        sec.set_trial([eps0, 0.0], &Imposed::NONE, &Increment { t: t0, dt: 0.0 });
        sec.commit();
        let r0 = sec.force()[0] / AREA / eps0;
        assert!(
            (r0 * s / c.modulus(t0) - 1.0).abs() < 1e-12,
            "R(t₀, t₀) = E(t₀)/s: {r0}"
        );
        let steps = log_grid(-2, 4, 10);
        let mut sigma = Vec::new();
        let mut t = t0;
        for &d in &steps {
            sec.set_trial([eps0, 0.0], &Imposed::NONE, &Increment { t, dt: t0 + d - t });
            sec.commit();
            t = t0 + d;
            sigma.push(sec.force()[0] / AREA);
        }
        assert!(
            sigma.windows(2).all(|w| w[1] > w[0] && w[1] < 0.0),
            "the compression relaxes"
        );
        let mut worst = 0.0f64;
        for &d in &checks {
            let (r, reference) = (at(&steps, &sigma, d) / eps0, at(&finer, &r40, d) / s);
            let err = (r / reference - 1.0).abs();
            eprintln!("relaxation s = {s}, t − t0 = {d}: σ/ε₀ = {r:.2} MPa, Volterra R/s = {reference:.2} MPa");
            worst = worst.max(err);
            assert!(err < 0.01, "s {s} t − t0 = {d}: σ/ε₀ {r} vs R/s {reference}");
        }
        eprintln!("relaxation s = {s}: largest error {worst:.3e}");
    }
}

/// (3) The age-adjusted method (χ = 0.8) in one step from the committed instantaneous state at
/// t₀: at the same strain σ(t) = σ₀ [1 − φ₀/(1 + χ φ₀)], and at the same force
/// ε(t) = s σ₀ J(t, t₀), both to 1e-9; σ₀ = (E_law E(t₀)/E_c) ε₀. For t₀ = 28 and 7 d, s = 1 and 2.
#[test]
fn age_adjusted_method_gives_its_closed_forms() {
    let c = concrete();
    let chi = 0.8;
    let eps0 = -3e-4;
    let mut worst = [0.0f64; 3];
    for (t0, s) in [(28.0, 1.0), (28.0, 2.0), (7.0, 1.0), (7.0, 2.0)] {
        let e_law = c.creep_reference_modulus() / s;
        let mut sec = uniform(e_law, layer(CreepMethod::AgeAdjusted { chi }));
        sec.set_trial([eps0, 0.0], &Imposed::NONE, &Increment { t: t0, dt: 0.0 });
        sec.commit();
        let sigma0 = sec.force()[0] / AREA;
        let expected0 = e_law * c.modulus(t0) / c.creep_reference_modulus() * eps0;
        let err = (sigma0 / expected0 - 1.0).abs();
        worst[0] = worst[0].max(err);
        assert!(err < 1e-12, "t0 {t0} s {s}: σ₀ {sigma0} vs {expected0}");
        for d in [1.0, 10.0, 100.0, 1000.0, 10_000.0, FIFTY_YEARS] {
            let inc = Increment { t: t0, dt: d };
            let phi0 = c.loading_creep_coefficient(t0 + d, t0);
            sec.set_trial([eps0, 0.0], &Imposed::NONE, &inc);
            let sigma = sec.force()[0] / AREA;
            let expected = sigma0 * (1.0 - phi0 / (1.0 + chi * phi0));
            let err = (sigma / expected - 1.0).abs();
            worst[1] = worst[1].max(err);
            assert!(err < 1e-9, "t0 {t0} s {s} d {d}: σ {sigma} vs {expected}");
            sec.revert();
            let eps = hold_force(&mut sec, sigma0 * AREA, eps0, &inc);
            let expected = s * sigma0 * c.compliance(t0 + d, t0);
            let err = (eps / expected - 1.0).abs();
            worst[2] = worst[2].max(err);
            assert!(err < 1e-9, "t0 {t0} s {s} d {d}: ε {eps} vs s σ₀ J {expected}");
            sec.revert();
        }
    }
    eprintln!(
        "age-adjusted: largest errors σ₀ {:.1e}, σ(t) at constant strain {:.1e}, ε(t) at constant stress {:.1e}",
        worst[0], worst[1], worst[2]
    );
}

/// The slab of (4)–(5): 1000 × 150 mm in 10 layers of `concrete` (law 0) and a 500 mm² rebar at
/// y = −45 mm (law 1), creeping by `layer`.
fn slab(concrete: ConcreteEc2, layer: Arc<LayerCreep>) -> Section {
    let mut fibers = rectangle(1000.0, 150.0, 10, 0);
    fibers.push(Fiber {
        y: -45.0,
        area: 500.0,
        law: 1,
    });
    let laws = vec![
        UniaxialLaw::Concrete(concrete),
        UniaxialLaw::Bilinear(Bilinear {
            e: 200_000.0,
            fy: 500.0,
            eh: 2000.0,
        }),
    ];
    Section::Fiber(FiberSection::new(fibers, laws).with_creep(layer))
}

/// The largest |FD − k_ij|/√(k_ii k_jj) of the tangent at the trial `e` over `inc` against
/// central differences of the force (reverting between the probes); leaves the trial at `e`.
fn tangent_error(s: &mut Section, e: Vec2, inc: &Increment) -> f64 {
    s.revert();
    s.set_trial(e, &Imposed::NONE, inc);
    let k = s.tangent();
    let mut worst = 0.0f64;
    for (j, h) in [(0, 1e-9), (1, 1e-11)] {
        let (mut ep, mut em) = (e, e);
        ep[j] += h;
        em[j] -= h;
        s.revert();
        s.set_trial(ep, &Imposed::NONE, inc);
        let fp = s.force();
        s.revert();
        s.set_trial(em, &Imposed::NONE, inc);
        let fm = s.force();
        for i in 0..2 {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            let scale = (k[i][i] * k[j][j]).abs().sqrt();
            let err = (fd - k[i][j]).abs() / scale;
            assert!(err <= 1e-6, "k[{i}][{j}] = {} vs FD {fd} at {e:?} {inc:?}", k[i][j]);
            worst = worst.max(err);
        }
    }
    s.revert();
    s.set_trial(e, &Imposed::NONE, inc);
    worst
}

/// What the concrete fibres of the trial state are doing: (fibres on a softening branch whose
/// step is implicit, 1 + s c E_t ≥ 0.1; those that take the fallback, 1 + s c E_t < 0.1), each
/// checked to carry the tangent of its kind (module doc), with
/// E_t the law's own tangent at the fibre's law strain from its committed state `committed`,
/// c the step's compliance (module doc: 1/E(t*) − 1/E_c + Σ (1 − λ_μ)/D_μ(t*) of the series step
/// by step, 1/E(t₀) − 1/E_c + χ [J(t, t₀) − 1/E(t₀)] age-adjusted) and s = E_c/E_law.
fn softening_fibres(s: &Section, committed: &[UniState], layer: &LayerCreep, inc: &Increment) -> (usize, usize) {
    let f = fibres(s);
    let c = layer.series.concrete();
    let e_c = c.creep_reference_modulus();
    let step_c = match layer.method {
        CreepMethod::Step => {
            let k = layer.series.coefficients(inc.t, inc.dt);
            1.0 / k.modulus - 1.0 / e_c + k.compliance
        }
        CreepMethod::AgeAdjusted { chi } => {
            let e0 = c.modulus(inc.t);
            1.0 / e0 - 1.0 / e_c + chi * (c.compliance(inc.t + inc.dt, inc.t) - 1.0 / e0)
        }
    };
    let (mut implicit, mut fallback) = (0, 0);
    for (i, st) in f.fiber_states().iter().enumerate() {
        if !f.is_concrete(i) {
            continue;
        }
        let law = f.law_of(i);
        let scale = e_c / law.compression_modulus();
        let e_t = law.trial(&committed[i], st.eps, &Increment::STATIC).tan;
        if e_t < 0.0 {
            let d = 1.0 + scale * step_c * e_t;
            // the fibre's tangent: E_t/(1 + s c E_t), or E_t itself on the fallback
            let expected = if d < 0.1 { e_t } else { e_t / d };
            assert!(
                (st.tan / expected - 1.0).abs() < 1e-9,
                "fibre {i}: tan {} vs {expected}",
                st.tan
            );
            if d < 0.1 {
                fallback += 1;
            } else {
                implicit += 1;
            }
        }
    }
    (implicit, fallback)
}

/// The slab of (4)–(5) loaded at 28 d to `e1` (an instantaneous step) and, step by step, held
/// there for 10 days (committed); returns it with the age of its committed state.
fn loaded_slab(law: ConcreteEc2, layer: &Arc<LayerCreep>, e1: Vec2) -> (Section, f64) {
    let mut s = slab(law, layer.clone());
    s.set_trial(e1, &Imposed::NONE, &Increment { t: 28.0, dt: 0.0 });
    s.commit();
    match layer.method {
        CreepMethod::Step => {
            s.set_trial(e1, &Imposed::NONE, &Increment { t: 28.0, dt: 10.0 });
            s.commit();
            (s, 38.0)
        }
        // the age-adjusted method measures every step from the start of the sustained stage
        CreepMethod::AgeAdjusted { .. } => (s, 28.0),
    }
}

/// (4) The consistent tangent of the creeping slab against central differences, step by step
/// and age-adjusted, at time steps with Δt > 0 after an instantaneous loading at 28 d to
/// ε = −3·10⁻⁴ with a curvature that keeps the section compressed (κ = 2·10⁻⁶ 1/mm) or cracks its
/// bottom fibre (κ = 6.5·10⁻⁶ 1/mm, ε = 1.4·10⁻⁴ > ε_cr = f_ct/E_cm = 0.88·10⁻⁴) and a committed
/// 10-day step, or in uniform tension to 1.2 ε_cr and pulled to 2.5–3 ε_cr over 100–1000 days:
/// in compression, with fibres on the EC2 law's softening (ε_tu = 10 ε_cr; the creep step stays
/// implicit) and on a steep softening (ε_tu = 2 ε_cr, E_t = −E_cm) where it takes the fallback
/// (1 + s c E_t < 0.1). Each kind of state is checked to occur.
#[test]
fn creep_tangent_matches_finite_differences() {
    let base = ConcreteEc2::from_fcm(38.0);
    let steep = ConcreteEc2 {
        tension: TensionBranch::Softening { factor: 2.0 },
        ..base
    };
    let probes: [(Vec2, &[(Vec2, f64)]); 3] = [
        (
            [-3e-4, 2e-6],
            &[
                ([-3e-4, 2e-6], 100.0),
                ([-3.1e-4, 2.3e-6], 1.0),
                ([-1e-4, 4e-6], 100.0),
                ([-1e-4, 4e-6], 3000.0),
                ([0.0, 3e-6], 30.0),
            ],
        ),
        (
            [-3e-4, 6.5e-6],
            &[
                ([-3e-4, 6.5e-6], 100.0),
                ([-3e-4, 5e-6], 100.0),
                ([-2e-4, 6.5e-6], 1.0),
                ([-2e-4, 6.5e-6], 3000.0),
            ],
        ),
        (
            // the whole slab cracked in tension (1.2 ε_cr), then pulled further over long steps
            [1.06e-4, 0.0],
            &[
                ([2.2e-4, 0.0], 100.0),
                ([2.2e-4, 0.0], 300.0),
                ([2.64e-4, 0.0], 300.0),
                ([2.64e-4, 0.0], 1000.0),
            ],
        ),
    ];
    let mut worst = 0.0f64;
    for method in [CreepMethod::Step, CreepMethod::AgeAdjusted { chi: 0.8 }] {
        let layer = layer(method);
        for (law, name) in [(base, "EC2 softening to 10 ε_cr"), (steep, "steep softening to 2 ε_cr")] {
            let (mut implicit, mut fallback) = (0, 0);
            for (e1, states) in &probes {
                let (mut s, t1) = loaded_slab(law, &layer, *e1);
                let committed = fibres(&s).fiber_states().to_vec();
                for &(e, dt) in states.iter() {
                    let inc = Increment { t: t1, dt };
                    let err = tangent_error(&mut s, e, &inc);
                    let (i, f) = softening_fibres(&s, &committed, &layer, &inc);
                    eprintln!(
                        "{method:?}, {name}, from {e1:?}: {e:?} over {dt} d: softening fibres implicit {i}, \
                         fallback {f}; tangent error {err:.2e}"
                    );
                    (implicit, fallback) = (implicit + i, fallback + f);
                    worst = worst.max(err);
                }
            }
            if law == base {
                assert!(
                    implicit > 0,
                    "{method:?}: an implicit step on the softening branch is checked"
                );
            } else {
                assert!(fallback > 0, "{method:?}: the fallback is checked");
            }
        }
    }
    eprintln!("largest tangent error {worst:.2e}");
}

/// (4b) A fibre whose compression creeps in the step is not taken for a crack: a uniform section
/// of EC2 concrete held at ε₀ = −3·10⁻⁴ from 28 d, one step of Δt from the committed
/// instantaneous state. The fibre relaxes along the unloading line of slope E₀ = 1.05 E_cm
/// (concrete.rs) from (ε₀, σ₀) and does not crack, so the tension branch plays no part: the
/// steep softening gives the same stress as the EC2 one (1e-12). The age-adjusted method keeps it
/// compressed, at its closed form σ = σ₀ [1 − φ′/(1 + χ φ′)], φ′ = s E₀ C(t, 28) with
/// C = J(t, 28) − 1/E(28) and s = E_c/E₀ (1e-9; the module doc's equations with the linear
/// unloading, which holds while φ′(1 − χ) < 1), for steps up to 50 years; step by step, for single
/// steps up to 100 d (one step of 1000 d from the loading overshoots into tension, +1.06 MPa,
/// and one of 10⁴ d cracks the fibre, +2.7 MPa: the exponential algorithm takes σ linear in time
/// over the step, which such a step from the loading is far from).
#[test]
fn creeping_compression_is_not_taken_for_a_crack() {
    let c = concrete();
    let base = ConcreteEc2::from_fcm(38.0);
    let steep = ConcreteEc2 {
        tension: TensionBranch::Softening { factor: 2.0 },
        ..base
    };
    let (eps0, chi) = (-3e-4, 0.8);
    let law = UniaxialLaw::Concrete(base);
    let sigma0 = law.trial(&law.initial_state(), eps0, &Increment::STATIC).sig;
    let (e0, s) = (1.05 * base.e, c.creep_reference_modulus() / (1.05 * base.e));
    let mut worst = 0.0f64;
    for method in [CreepMethod::Step, CreepMethod::AgeAdjusted { chi }] {
        let layer = layer(method);
        let steps: &[f64] = match method {
            CreepMethod::Step => &[1.0, 10.0, 100.0],
            CreepMethod::AgeAdjusted { .. } => &[1.0, 10.0, 100.0, 1000.0, 10_000.0, FIFTY_YEARS],
        };
        for &d in steps {
            let inc = Increment { t: 28.0, dt: d };
            let sigma: Vec<f64> = [base, steep]
                .into_iter()
                .map(|l| {
                    let fibers = rectangle(100.0, 100.0, 4, 0);
                    let mut sec = Section::Fiber(
                        FiberSection::new(fibers, vec![UniaxialLaw::Concrete(l)]).with_creep(layer.clone()),
                    );
                    sec.set_trial([eps0, 0.0], &Imposed::NONE, &Increment { t: 28.0, dt: 0.0 });
                    sec.commit();
                    assert!((sec.force()[0] / AREA / sigma0 - 1.0).abs() < 1e-12);
                    sec.set_trial([eps0, 0.0], &Imposed::NONE, &inc);
                    sec.force()[0] / AREA
                })
                .collect();
            assert!(
                (sigma[1] / sigma[0] - 1.0).abs() < 1e-12 && sigma[0] > sigma0,
                "{method:?} Δt {d}: σ {} (EC2 softening) vs {} (steep), σ₀ {sigma0}",
                sigma[0],
                sigma[1]
            );
            if let CreepMethod::AgeAdjusted { chi } = method {
                assert!(sigma[1] < 0.0, "Δt {d}: σ {}", sigma[1]);
                let phi = s * e0 * (c.compliance(28.0 + d, 28.0) - 1.0 / c.modulus(28.0));
                let expected = sigma0 * (1.0 - phi / (1.0 + chi * phi));
                let err = (sigma[1] / expected - 1.0).abs();
                worst = worst.max(err);
                assert!(err < 1e-9, "Δt {d}: σ {} vs closed form {expected}", sigma[1]);
            }
        }
    }
    eprintln!("creeping compression: largest error of the age-adjusted closed form {worst:.1e}");
}

/// Everything a trial leaves in the section that the next trial or commit reads.
fn snapshot(s: &Section) -> (Vec2, [[f64; 2]; 2], Vec<UniState>, Vec<f64>) {
    let f = fibres(s);
    let creep = (0..f.fibers().len()).map(|i| f.creep_strain(i)).collect();
    (s.force(), s.tangent(), f.fiber_states().to_vec(), creep)
}

/// (5) Commit and revert: a trial, a revert, another trial and the first trial again give the
/// same force, tangent, fibre states and creep strains bit for bit; after a commit, a trial and
/// a revert the section is the committed one (equal as a value to a copy taken at the commit),
/// and the next trial from it is the same as from that copy.
#[test]
fn commit_and_revert_keep_the_creep_history() {
    for method in [CreepMethod::Step, CreepMethod::AgeAdjusted { chi: 0.8 }] {
        let layer = layer(method);
        let (mut s, t1) = loaded_slab(ConcreteEc2::from_fcm(38.0), &layer, [-3e-4, 6.5e-6]);
        let (ea, inc_a) = ([-2.5e-4, 5e-6], Increment { t: t1, dt: 30.0 });
        let (eb, inc_b) = ([-1e-4, 8e-6], Increment { t: t1, dt: 1000.0 });
        s.set_trial(ea, &Imposed::NONE, &inc_a);
        let first = snapshot(&s);
        assert!(first.3.iter().any(|&e| e != 0.0), "the trial creeps");
        s.revert();
        s.set_trial(eb, &Imposed::NONE, &inc_b);
        assert_ne!(snapshot(&s).0, first.0);
        s.revert();
        s.set_trial(ea, &Imposed::NONE, &inc_a);
        assert_eq!(snapshot(&s), first, "{method:?}: the same trial again");
        s.commit();
        let at_commit = s.clone();
        s.set_trial(eb, &Imposed::NONE, &inc_b);
        s.revert();
        assert_eq!(s, at_commit, "{method:?}: revert returns to the committed state");
        assert_eq!(
            snapshot(&s),
            first,
            "{method:?}: the committed state is the trial that was committed"
        );
        let mut copy = at_commit.clone();
        let inc_c = Increment {
            t: t1 + 30.0,
            dt: 300.0,
        };
        s.set_trial(eb, &Imposed::NONE, &inc_c);
        copy.set_trial(eb, &Imposed::NONE, &inc_c);
        assert_eq!(
            snapshot(&s),
            snapshot(&copy),
            "{method:?}: the next trial from the committed state"
        );
    }
}
