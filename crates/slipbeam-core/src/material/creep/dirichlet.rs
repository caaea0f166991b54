//! The rate-type (Kelvin chain) form of the ageing creep compliance of a [`CreepConcrete`]: the
//! Dirichlet series with its fit, the state of one point and the exponential step integrator,
//! and the relaxation function that the integrator gives. The maths and the sources are in the
//! parent module's section "Rate-type form (Dirichlet series)" and on each item.

use super::nnls::nnls;
use super::{CreepConcrete, CreepError};
use faer::{Col, Mat};

/// The most Kelvin units a [`DirichletSeries`] may have (the size of the fixed arrays of a
/// point's state [`ChainState`]).
pub const MAX_UNITS: usize = 16;

/// The layout of a Dirichlet series and of its fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirichletSpec {
    /// The shortest retardation time τ₁ [days].
    pub tau_1: f64,
    /// Units per decade n_d: τ_μ = τ₁ 10^((μ−1)/n_d). 1 is the decade spacing of Bažant & Wu
    /// (1973); it leaves ripples of about 1.3 % in J(t, t′) of EN 1992-1-1 (the shape near
    /// t − t′ ≈ β_H), against 0.2 % with 1.5 per decade.
    pub units_per_decade: f64,
    /// Number of units M (1 ≤ M ≤ [`MAX_UNITS`]).
    pub units: usize,
    /// Load durations t − t′ [days] over which the series is fitted, (shortest, longest).
    pub durations: (f64, f64),
    /// Fit points per decade of duration.
    pub points_per_decade: usize,
    /// Ages at loading t′ [days] of the table of D_μ(t′), (youngest, oldest); between them
    /// 1/D_μ is linear in ln t′, outside it is held at the end values.
    pub ages: (f64, f64),
    /// Table ages per decade.
    pub ages_per_decade: usize,
}

impl Default for DirichletSpec {
    /// τ₁ = 0.05 d, 1.5 units per decade, M = 10 (τ_M = 5·10⁴ d ≈ 137 years); fitted over
    /// 0.1 d ≤ t − t′ ≤ 10⁵ d at 10 points per decade; table ages 0.5 d–10⁵ d at 10 per decade.
    fn default() -> Self {
        Self {
            tau_1: 0.05,
            units_per_decade: 1.5,
            units: 10,
            durations: (0.1, 1e5),
            points_per_decade: 10,
            ages: (0.5, 1e5),
            ages_per_decade: 10,
        }
    }
}

/// The state of one point of an ageing linear viscoelastic material in the Dirichlet-series
/// (Kelvin chain) form: its stress and one internal variable per unit (plain data; keep a
/// committed and a trial copy, [`ChainPoint`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ChainState {
    /// Stress σ [MPa].
    pub sig: f64,
    /// h_μ = ∫ e^{−(t−t′)/τ_μ} dσ(t′)/D_μ(t′) [-]: the part of unit μ's creep strain still to
    /// come under the past stress changes (units beyond the series' M stay 0).
    pub h: [f64; MAX_UNITS],
}

/// What a step of the exponential algorithm gives ([`DirichletSeries::step`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainStep {
    /// Stress increment Δσ [MPa].
    pub d_sig: f64,
    /// Incremental modulus E″ = dΔσ/dΔε [MPa], the consistent tangent.
    pub modulus: f64,
    /// Creep strain increment of the step under the past stresses, Δε″ = Σ (1 − β_μ) h_μ,n.
    pub d_eps_creep: f64,
    /// The state at the end of the step.
    pub state: ChainState,
}

/// The coefficients of one step of the exponential algorithm ([`DirichletSeries::coefficients`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainCoefficients {
    /// Units M of the series.
    pub units: usize,
    /// β_μ = e^{−Δt/τ_μ}.
    pub beta: [f64; MAX_UNITS],
    /// 1 − β_μ, computed as such (exact for short steps).
    pub one_minus_beta: [f64; MAX_UNITS],
    /// λ_μ/D_μ(t*) [1/MPa], λ_μ = (1 − β_μ)/(Δt/τ_μ) (1 for Δt = 0).
    pub lambda_a: [f64; MAX_UNITS],
    /// The creep compliance of the step, Σ_μ (1 − λ_μ)/D_μ(t*) [1/MPa] (0 for Δt = 0).
    pub compliance: f64,
    /// The modulus E(t*) at the mid-step age [MPa].
    pub modulus: f64,
}

impl ChainCoefficients {
    /// The creep strain of the step under the past stresses, Δε″ = Σ_μ (1 − β_μ) h_μ.
    pub fn creep_to_come(&self, h: &[f64]) -> f64 {
        (0..self.units).map(|mu| self.one_minus_beta[mu] * h[mu]).sum()
    }

    /// The internal variables at the end of the step with the stress increment `d_sig` [MPa]:
    /// h_μ ← β_μ h_μ + λ_μ Δσ/D_μ(t*).
    pub fn advance(&self, h: &mut [f64], d_sig: f64) {
        for mu in 0..self.units {
            h[mu] = self.beta[mu] * h[mu] + self.lambda_a[mu] * d_sig;
        }
    }
}

/// The committed and trial states of one point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ChainPoint {
    /// The state at the end of the last committed step.
    pub committed: ChainState,
    /// The state of the last trial.
    pub trial: ChainState,
}

impl ChainPoint {
    /// Trial step from the committed state ([`DirichletSeries::step`]); the trial state is kept,
    /// the committed one untouched.
    pub fn trial(&mut self, series: &DirichletSeries, t: f64, dt: f64, d_eps: f64, d_eps_imposed: f64) -> ChainStep {
        let s = series.step(&self.committed, t, dt, d_eps, d_eps_imposed);
        self.trial = s.state;
        s
    }

    /// Accepts the trial state.
    pub fn commit(&mut self) {
        self.committed = self.trial;
    }

    /// Drops the trial state.
    pub fn revert(&mut self) {
        self.trial = self.committed;
    }
}

/// The ageing compliance of a [`CreepConcrete`] as a Dirichlet series, with its step integrator.
#[derive(Debug, Clone, PartialEq)]
pub struct DirichletSeries {
    concrete: CreepConcrete,
    spec: DirichletSpec,
    tau: [f64; MAX_UNITS],
    /// ln of the youngest table age and the step of ln t′ between table ages.
    ln_age0: f64,
    d_ln_age: f64,
    /// 1/D_μ(t′) [1/MPa] at the table ages.
    inverse_moduli: Vec<[f64; MAX_UNITS]>,
}

impl DirichletSeries {
    /// Fits the series to J(t, t′) of `concrete`: at each table age t′ the inverse moduli
    /// A_μ = 1/D_μ(t′) ≥ 0 minimise Σ_k [(J_s(t′ + d_k, t′) − J(t′ + d_k, t′))/J(t′ + d_k, t′)]²
    /// (relative errors of the compliance) over log-spaced durations d_k, by the non-negative
    /// least squares of Lawson & Hanson (1974, *Solving Least Squares Problems*, ch. 23).
    pub fn fit(concrete: CreepConcrete, spec: DirichletSpec) -> Result<Self, CreepError> {
        check_spec(&spec)?;
        let mut tau = [0.0; MAX_UNITS];
        for (mu, t) in tau.iter_mut().enumerate().take(spec.units) {
            *t = spec.tau_1 * 10f64.powf(mu as f64 / spec.units_per_decade);
        }
        let durations = log_points(spec.durations.0, spec.durations.1, spec.points_per_decade);
        let ages = log_points(spec.ages.0, spec.ages.1, spec.ages_per_decade);
        let mut inverse_moduli = Vec::with_capacity(ages.len());
        for &age in &ages {
            inverse_moduli.push(fit_at_age(&concrete, &tau[..spec.units], age, &durations)?);
        }
        let ln_age0 = spec.ages.0.ln();
        let d_ln_age = (spec.ages.1.ln() - ln_age0) / (ages.len() - 1) as f64;
        Ok(Self {
            concrete,
            spec,
            tau,
            ln_age0,
            d_ln_age,
            inverse_moduli,
        })
    }

    /// The concrete the series was fitted to.
    pub fn concrete(&self) -> &CreepConcrete {
        &self.concrete
    }

    /// The layout of the series.
    pub fn spec(&self) -> &DirichletSpec {
        &self.spec
    }

    /// The retardation times τ_μ [days].
    pub fn retardation_times(&self) -> &[f64] {
        &self.tau[..self.spec.units]
    }

    /// The inverse moduli 1/D_μ(t′) [1/MPa] at the age `t_prime` [days], linear in ln t′
    /// between the table ages, held constant outside the table (units beyond M are 0).
    pub fn inverse_moduli(&self, t_prime: f64) -> [f64; MAX_UNITS] {
        let n = self.inverse_moduli.len();
        let u = ((t_prime.ln() - self.ln_age0) / self.d_ln_age).clamp(0.0, (n - 1) as f64);
        let i = (u.floor() as usize).min(n - 2);
        let w = u - i as f64;
        let (a, b) = (&self.inverse_moduli[i], &self.inverse_moduli[i + 1]);
        let mut out = [0.0; MAX_UNITS];
        for mu in 0..self.spec.units {
            out[mu] = (1.0 - w) * a[mu] + w * b[mu];
        }
        out
    }

    /// The series compliance J_s(t, t′) = 1/E(t′) + Σ_μ (1 − e^{−(t−t′)/τ_μ})/D_μ(t′) [1/MPa]
    /// (0 for t < t′).
    pub fn compliance(&self, t: f64, t_prime: f64) -> f64 {
        if t < t_prime {
            return 0.0;
        }
        let a = self.inverse_moduli(t_prime);
        let creep: f64 = (0..self.spec.units)
            .map(|mu| -(-(t - t_prime) / self.tau[mu]).exp_m1() * a[mu])
            .sum();
        1.0 / self.concrete.modulus(t_prime) + creep
    }

    /// One step of the exponential algorithm (Bažant 1982) over [t, t + Δt] from the
    /// committed state `c`, for the strain increment `d_eps` of which `d_eps_imposed` is
    /// stress-free (shrinkage, [`CreepConcrete::shrinkage_increment`]; thermal strain):
    ///
    /// with t* = t + Δt/2 (the mid-step age, where E and D_μ are taken), x_μ = Δt/τ_μ,
    /// β_μ = e^{−x_μ}, λ_μ = (1 − β_μ)/x_μ (1 for Δt = 0),
    ///
    /// 1/E″ = 1/E(t*) + Σ_μ (1 − λ_μ)/D_μ(t*),  Δε″ = Σ_μ (1 − β_μ) h_μ,
    /// Δσ = E″ (Δε − Δε_imposed − Δε″),  h_μ ← β_μ h_μ + λ_μ Δσ/D_μ(t*).
    ///
    /// Exact for the Dirichlet series when σ is linear in time over the step and D_μ, E are
    /// constant at their mid-step values; Δt = 0 is the elastic step Δσ = E(t) Δε. The tangent
    /// dΔσ/dΔε is E″. No allocation.
    pub fn step(&self, c: &ChainState, t: f64, dt: f64, d_eps: f64, d_eps_imposed: f64) -> ChainStep {
        let k = self.coefficients(t, dt);
        let d_eps_creep = k.creep_to_come(&c.h);
        // Δt = 0: no creep compliance (λ = 1), and E″ is E itself, bit for bit
        let modulus = if k.compliance > 0.0 {
            1.0 / (1.0 / k.modulus + k.compliance)
        } else {
            k.modulus
        };
        let d_sig = modulus * (d_eps - d_eps_imposed - d_eps_creep);
        let mut state = ChainState {
            sig: c.sig + d_sig,
            h: c.h,
        };
        k.advance(&mut state.h, d_sig);
        ChainStep {
            d_sig,
            modulus,
            d_eps_creep,
            state,
        }
    }

    /// The coefficients of a step of the exponential algorithm over [t, t + Δt] ([`Self::step`]):
    /// β_μ, λ_μ/D_μ(t*), Σ (1 − λ_μ)/D_μ(t*) and E(t*) at the mid-step age t* = t + Δt/2. The
    /// same for every point of one concrete in one step. No allocation.
    pub fn coefficients(&self, t: f64, dt: f64) -> ChainCoefficients {
        let t_mid = t + 0.5 * dt;
        let a = self.inverse_moduli(t_mid);
        let mut k = ChainCoefficients {
            units: self.spec.units,
            beta: [1.0; MAX_UNITS],
            one_minus_beta: [0.0; MAX_UNITS],
            lambda_a: [0.0; MAX_UNITS],
            compliance: 0.0,
            modulus: self.concrete.modulus(t_mid),
        };
        for mu in 0..self.spec.units {
            let x = dt / self.tau[mu];
            let one_minus_beta = -(-x).exp_m1();
            k.beta[mu] = 1.0 - one_minus_beta;
            k.one_minus_beta[mu] = one_minus_beta;
            let lambda = if x > 0.0 { one_minus_beta / x } else { 1.0 };
            k.lambda_a[mu] = lambda * a[mu];
            k.compliance += (1.0 - lambda) * a[mu];
        }
        k
    }

    /// The relaxation function R(t, t₀) [MPa], the stress under a unit strain imposed at `t0`
    /// [days], by the step integrator: the elastic step at t₀, then steps whose durations
    /// t − t₀ grow from τ₁/10 by `steps_per_decade` per decade up to `t_end` [days]. Returns
    /// (t, R(t, t₀)) from (t₀, E(t₀)) to t_end (only the first point if t_end ≤ t₀ or is not
    /// finite).
    pub fn relaxation(&self, t0: f64, t_end: f64, steps_per_decade: usize) -> Vec<(f64, f64)> {
        let mut s = self.step(&ChainState::default(), t0, 0.0, 1.0, 0.0).state;
        let mut out = vec![(t0, s.sig)];
        if !(t_end.is_finite() && t0.is_finite()) {
            return out;
        }
        let (first, n) = (0.1 * self.tau[0], steps_per_decade.max(1) as f64);
        let mut t = t0;
        let mut k = 0.0;
        while t < t_end {
            let t_next = (t0 + first * 10f64.powf(k / n)).min(t_end);
            s = self.step(&s, t, t_next - t, 0.0, 0.0).state;
            t = t_next;
            k += 1.0;
            out.push((t, s.sig));
        }
        out
    }
}

fn check_spec(s: &DirichletSpec) -> Result<(), CreepError> {
    let input = |name, value, expected| Err(CreepError::Input { name, value, expected });
    if !(s.tau_1.is_finite() && s.tau_1 > 0.0) {
        return input("tau_1", s.tau_1, "a positive retardation time [days]");
    }
    if !(s.units_per_decade.is_finite() && s.units_per_decade > 0.0) {
        return input("units_per_decade", s.units_per_decade, "a positive number");
    }
    if !(1..=MAX_UNITS).contains(&s.units) {
        return input("units", s.units as f64, "1 to MAX_UNITS = 16 units");
    }
    let (d0, d1) = s.durations;
    if !(d0 > 0.0 && d1 > d0 && d1.is_finite()) {
        return input("durations", d1, "0 < shortest < longest duration");
    }
    let (a0, a1) = s.ages;
    if !(a0 > 0.0 && a1 > a0 && a1.is_finite()) {
        return input("ages", a1, "0 < youngest < oldest age");
    }
    if s.points_per_decade == 0 || s.ages_per_decade == 0 {
        return input("points_per_decade", 0.0, "at least one point and one age per decade");
    }
    Ok(())
}

/// Points from `lo` to `hi` evenly spaced in log, `per_decade` a decade (at least 2 points;
/// both ends included).
pub(super) fn log_points(lo: f64, hi: f64, per_decade: usize) -> Vec<f64> {
    let decades = (hi / lo).log10();
    let n = ((decades * per_decade as f64).ceil() as usize).max(1);
    (0..=n).map(|i| lo * (hi / lo).powf(i as f64 / n as f64)).collect()
}

/// The inverse moduli A_μ = 1/D_μ(t′) ≥ 0 at one age t′ (see [`DirichletSeries::fit`]): rows
/// g_kμ = (1 − e^{−d_k/τ_μ})/(J_k E(t′)), right-hand side b_k = (J_k − 1/E(t′))/J_k with
/// J_k = J(t′ + d_k, t′), unknowns x_μ = E(t′) A_μ (of the order of φ).
fn fit_at_age(
    concrete: &CreepConcrete,
    tau: &[f64],
    age: f64,
    durations: &[f64],
) -> Result<[f64; MAX_UNITS], CreepError> {
    let e = concrete.modulus(age);
    let j: Vec<f64> = durations.iter().map(|&d| concrete.compliance(age + d, age)).collect();
    let g = Mat::<f64>::from_fn(durations.len(), tau.len(), |k, mu| {
        -(-durations[k] / tau[mu]).exp_m1() / (j[k] * e)
    });
    let b = Col::<f64>::from_fn(durations.len(), |k| (j[k] - 1.0 / e) / j[k]);
    let x = nnls(&g, &b);
    let mut out = [0.0; MAX_UNITS];
    for (o, xi) in out.iter_mut().zip(&x) {
        *o = xi / e;
    }
    if out.iter().all(|a| a.is_finite()) {
        Ok(out)
    } else {
        Err(CreepError::Fit { age })
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{close, concretes, ec2, series};
    use super::super::CementClass;
    use super::*;

    /// Durations from 1 day to 50 years, 20 per decade.
    fn durations() -> Vec<f64> {
        log_points(1.0, 50.0 * 365.25, 20)
    }

    /// (b) The Dirichlet series reproduces J(t, t₀) of the code within 1 % from 1 day to
    /// 50 years after loading, for t₀ = 3, 7, 28, 90, 365 d (none of them a table age, so the
    /// interpolation in t′ is tested too), RH = 50 and 80 %, EN 1992-1-1 (two concretes) and
    /// MC2010; the inverse moduli are non-negative.
    #[test]
    fn series_reproduces_the_compliance() {
        let mut worst: f64 = 0.0;
        for c in concretes() {
            let s = series(c);
            for t0 in [3.0, 7.0, 28.0, 90.0, 365.0] {
                assert!(s.inverse_moduli(t0).iter().all(|&a| a >= 0.0));
                for d in durations() {
                    let (js, j) = (s.compliance(t0 + d, t0), c.compliance(t0 + d, t0));
                    let err = (js / j - 1.0).abs();
                    worst = worst.max(err);
                    assert!(err < 0.01, "{c:?} t0 {t0} d {d}: series {js} vs J {j}");
                }
            }
        }
        eprintln!("largest relative error of the Dirichlet series: {worst:.3e}");
    }

    /// Advances a point by `dt` under stress control: the strain increment that keeps Δσ = 0
    /// from the step's own tangent, Δε = Δε_imposed + Δε″ (one step: the law is linear).
    fn hold_stress(s: &DirichletSeries, c: &ChainState, t: f64, dt: f64) -> (f64, ChainState) {
        let probe = s.step(c, t, dt, 0.0, 0.0);
        let d_eps = -probe.d_sig / probe.modulus;
        let step = s.step(c, t, dt, d_eps, 0.0);
        assert!(step.d_sig.abs() <= 1e-9 * c.sig.abs(), "stress held: Δσ {}", step.d_sig);
        (d_eps, step.state)
    }

    /// (c) Under a constant stress σ₀ applied at t₀ the integrator gives ε(t) = σ₀ J(t, t₀)
    /// within 1 % from 1 day to 50 years (steps of 10 per decade from 1 day), and a step with
    /// Δt = 0 is the elastic step with E(t₀) exactly.
    #[test]
    fn integrator_creep_under_constant_stress() {
        let sigma0 = -10.0;
        let mut worst: f64 = 0.0;
        for c in concretes() {
            let s = series(c);
            for t0 in [3.0, 7.0, 28.0, 90.0, 365.0] {
                let first = s.step(&ChainState::default(), t0, 0.0, sigma0 / c.modulus(t0), 0.0);
                assert_eq!(first.modulus, c.modulus(t0), "Δt = 0: E(t₀)");
                assert!(close(first.state.sig, sigma0, 1e-14) && first.d_eps_creep == 0.0);
                let (mut eps, mut state, mut t) = (sigma0 / c.modulus(t0), first.state, t0);
                for d in log_points(1.0, 50.0 * 365.25, 10) {
                    let (de, st) = hold_stress(&s, &state, t, t0 + d - t);
                    (eps, state, t) = (eps + de, st, t0 + d);
                    let j = c.compliance(t, t0);
                    let err = (eps / (sigma0 * j) - 1.0).abs();
                    worst = worst.max(err);
                    assert!(err < 0.01, "{c:?} t0 {t0} t {t}: ε {eps} vs σ₀J {}", sigma0 * j);
                }
            }
        }
        eprintln!("largest relative error of the integrated creep strain: {worst:.3e}");
    }

    /// (d) Under a constant unit strain from t₀ the integrator's relaxation function R(t, t₀)
    /// satisfies the Volterra equation J(t, t₀) R(t₀, t₀) + ∫_{t₀⁺}^t J(t, t′) dR(t′, t₀) = 1
    /// (J of the code, not the series), checked by the trapezoidal rule on the integrator's own
    /// ages, at every age from 1 day to 50 years after loading; R falls monotonically from
    /// E(t₀) and stays positive.
    #[test]
    fn relaxation_satisfies_the_volterra_equation() {
        let mut worst: f64 = 0.0;
        for c in concretes() {
            let s = series(c);
            for t0 in [3.0, 7.0, 28.0, 90.0, 365.0] {
                let r = s.relaxation(t0, t0 + 50.0 * 365.25, 20);
                assert_eq!(r[0].1, c.modulus(t0));
                assert!(r.windows(2).all(|w| w[1].1 < w[0].1 && w[1].1 > 0.0), "{c:?} t0 {t0}");
                for k in 1..r.len() {
                    let tk = r[k].0;
                    if tk - t0 < 1.0 {
                        continue;
                    }
                    let mut volterra = c.compliance(tk, t0) * r[0].1;
                    for i in 1..=k {
                        let (ja, jb) = (c.compliance(tk, r[i - 1].0), c.compliance(tk, r[i].0));
                        volterra += 0.5 * (ja + jb) * (r[i].1 - r[i - 1].1);
                    }
                    worst = worst.max((volterra - 1.0).abs());
                    assert!(
                        (volterra - 1.0).abs() < 0.01,
                        "{c:?} t0 {t0} t {tk}: ∫J dR = {volterra}"
                    );
                }
            }
        }
        eprintln!("largest deviation of the Volterra integral from 1: {worst:.3e}");
    }

    /// The step's tangent is its incremental modulus (central differences), E″ < E(t*) over a
    /// step with time, an imposed (shrinkage) strain increment shifts Δσ by −E″ Δε_sh, and trial
    /// steps leave the committed state as it was (commit/revert of [`ChainPoint`]).
    #[test]
    fn step_tangent_imposed_strain_and_revert() {
        let s = series(ec2(38.0, CementClass::N, 50.0));
        let mut p = ChainPoint::default();
        p.trial(&s, 28.0, 0.0, -3e-4, 0.0);
        p.commit();
        let before = p;
        let (t, dt, h) = (28.0, 5.0, 1e-7);
        let mid = p.trial(&s, t, dt, -1e-4, 0.0);
        let plus = p.trial(&s, t, dt, -1e-4 + h, 0.0).d_sig;
        let minus = p.trial(&s, t, dt, -1e-4 - h, 0.0).d_sig;
        assert!(close((plus - minus) / (2.0 * h), mid.modulus, 1e-6));
        assert!(
            mid.modulus < s.concrete().modulus(t + 0.5 * dt),
            "E″ < E: creep softens the step"
        );
        assert_eq!(p.committed, before.committed);
        // the same step with a shrinkage increment: Δσ shifts by −E″ Δε_sh
        let sh = s.concrete().shrinkage_increment(t, dt);
        let with = p.trial(&s, t, dt, -1e-4, sh);
        assert!(close(with.d_sig, mid.d_sig - mid.modulus * sh, 1e-12));
        p.revert();
        assert_eq!(p.trial, p.committed);
        assert_eq!(p, before);
    }
}
