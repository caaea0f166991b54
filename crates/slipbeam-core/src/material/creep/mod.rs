//! Time-dependent concrete: creep, shrinkage and the ageing modulus by EN 1992-1-1:2004 (§3.1.2,
//! §3.1.3, §3.1.4 and Annex B) or by the *fib* Model Code 2010 (§5.1.9.4), a rate-type (Kelvin
//! chain) form of the ageing creep compliance with its exponential step integrator, and the
//! age-adjusted effective modulus of Trost and Bažant.
//!
//! Standalone: nothing else in the program uses it yet; a later change plugs it into the fibres.
//!
//! Units and conventions: stresses and moduli in MPa, lengths in mm, times and ages in days
//! (the age t of the concrete counts from casting; t₀ or t′ is the age at loading), strains
//! dimensionless, extension positive: shrinkage is a negative strain. The formulas are the
//! 20 °C ("temperature-free") ones: the ages are not adjusted for temperature (EN 1992-1-1 (B.10)
//! and MC2010's maturity are left out; the factor functions take the temperature-adjusted age of
//! loading t₀,T as an argument so that a caller may supply it).
//!
//! # Creep compliance
//!
//! Both codes refer the creep coefficient φ(t, t₀) to the 28-day *tangent* modulus (EN 1992-1-1
//! §3.1.4(2): "φ(t,t₀) is related to E_c, the tangent modulus, which may be taken as 1,05 E_cm";
//! MC2010 §5.1.9.4.3: φ is referred to E_ci), so the strain under a unit stress applied at t₀ is
//! the compliance
//!
//! J(t, t₀) = 1/E(t₀) + φ(t, t₀)/E_c,
//!
//! with E(t₀) the tangent modulus at the age of loading: for EN 1992-1-1 E(t) = 1.05 E_cm(t)
//! (E_cm(t) by §3.1.3(3), Eq. 3.5; this is also the initial slope of the σ–ε curve of §3.1.5,
//! the unloading modulus of [`super::ConcreteEc2`]), for MC2010 E(t) = E_ci(t). See
//! [`CreepConcrete::compliance`].
//!
//! # Rate-type form (Dirichlet series)
//!
//! J(t, t′) ≈ 1/E(t′) + Σ_μ (1 − e^{−(t−t′)/τ_μ}) / D_μ(t′), μ = 1…M (Bažant & Wu 1973,
//! "Dirichlet series creep function for aging concrete", J. Eng. Mech. Div. ASCE 99(EM2),
//! 367–387), with retardation times τ_μ = τ₁ 10^((μ−1)/n_d) and the moduli D_μ(t′) fitted at
//! each age t′ of a logarithmic table by non-negative least squares ([`DirichletSeries::fit`]).
//! Because the kernel e^{−(t−t′)/τ} = e^{−t/τ} e^{t′/τ} separates, the superposition integral
//! ε(t) = ∫ J(t, t′) dσ(t′) is carried by one internal variable per unit,
//! h_μ(t) = ∫ e^{−(t−t′)/τ_μ} dσ(t′)/D_μ(t′), and the exponential algorithm (Zienkiewicz,
//! Watson & King 1968; Bažant 1982, "Mathematical models for creep and shrinkage of concrete",
//! in Bažant & Wittmann (eds.), *Creep and Shrinkage in Concrete Structures*, Wiley, ch. 7)
//! integrates it exactly for a stress linear in time over the step and D_μ constant at its
//! mid-step value ([`DirichletSeries::step`]).
//!
//! # Age-adjusted effective modulus
//!
//! E″(t, t₀) = E(t₀)/(1 + χ φ₀(t, t₀)) with φ₀ = E(t₀) J(t, t₀) − 1 the creep coefficient
//! referred to the modulus at loading, and the ageing coefficient χ (Trost 1967; Bažant 1972,
//! "Prediction of concrete creep effects using age-adjusted effective modulus method", ACI J.
//! 69(4), 212–217; Gilbert & Ranzi 2011, *Time-Dependent Behaviour of Concrete Structures*,
//! Spon): [`CreepConcrete::age_adjusted_modulus`], [`aging_coefficient`],
//! [`DirichletSeries::aging_coefficient`].

mod aemm;
mod dirichlet;
mod ec2;
mod mc2010;
mod nnls;

pub use aemm::{aging_coefficient, DEFAULT_AGING_COEFFICIENT};
pub use dirichlet::{ChainCoefficients, ChainPoint, ChainState, ChainStep, DirichletSeries, DirichletSpec, MAX_UNITS};
pub use ec2::{
    adjusted_loading_age, ec2_creep_factors, ec2_kh, ec2_shrinkage_factors, strength_development, Ec2CreepFactors,
    Ec2ShrinkageFactors,
};
pub use mc2010::{mc2010_creep_factors, mc2010_shrinkage_factors, Mc2010CreepFactors, Mc2010ShrinkageFactors};

use super::ec2_table_3_1;

/// Bad input to the time-dependent concrete, or a series that could not be fitted.
#[derive(Debug, Clone, PartialEq, thiserror::Error, serde::Serialize, serde::Deserialize)]
pub enum CreepError {
    /// A parameter out of its range.
    #[error("time-dependent concrete: {name} = {value} is invalid, expected {expected}")]
    Input {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it should be.
        expected: &'static str,
    },
    /// The least-squares fit of the Dirichlet series gave a non-finite result.
    #[error("time-dependent concrete: the Dirichlet series could not be fitted at the age {age} d")]
    Fit {
        /// The age t′ [days] of the failed fit.
        age: f64,
    },
}

/// The code whose formulas give the creep coefficient, the moduli and the shrinkage.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum CreepCode {
    /// EN 1992-1-1:2004 §3.1.2(6), §3.1.3(3), §3.1.4 and Annex B.
    #[default]
    Ec2AnnexB,
    /// *fib* Model Code 2010 §5.1.4, §5.1.9.4.3 (creep) and §5.1.9.4.4 (shrinkage).
    FibMc2010,
}

/// The class of cement by its rate of strength development (EN 1992-1-1 §3.1.2(6)); MC2010 uses
/// the same three groups under the names of the cement strength classes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum CementClass {
    /// Slow: CEM 32.5 N.
    S,
    /// Normal: CEM 32.5 R, CEM 42.5 N.
    #[default]
    N,
    /// Rapid: CEM 42.5 R, CEM 52.5 N, CEM 52.5 R.
    R,
}

impl CementClass {
    /// The exponent α of the adjusted age at loading, EN 1992-1-1 (B.9) and MC2010 §5.1.9.4.3:
    /// −1 (S), 0 (N), 1 (R).
    pub fn age_exponent(self) -> f64 {
        match self {
            Self::S => -1.0,
            Self::N => 0.0,
            Self::R => 1.0,
        }
    }

    /// s of β_cc(t), EN 1992-1-1 §3.1.2(6), Eq. 3.2: 0.38 (S), 0.25 (N), 0.20 (R).
    pub fn ec2_s(self) -> f64 {
        match self {
            Self::S => 0.38,
            Self::N => 0.25,
            Self::R => 0.20,
        }
    }

    /// (α_ds1, α_ds2) of the drying shrinkage, EN 1992-1-1 Annex B.2 (B.11): (3, 0.13) (S),
    /// (4, 0.12) (N), (6, 0.11) (R).
    pub fn ec2_alpha_ds(self) -> (f64, f64) {
        match self {
            Self::S => (3.0, 0.13),
            Self::N => (4.0, 0.12),
            Self::R => (6.0, 0.11),
        }
    }

    /// s of β_cc(t), MC2010 §5.1.9.1: 0.6 (S), 0.5 (N), 0.25 (R) for f_cm ≤ 60 MPa, 0.20 above.
    pub fn mc2010_s(self, f_cm: f64) -> f64 {
        if f_cm > 60.0 {
            return 0.20;
        }
        match self {
            Self::S => 0.6,
            Self::N => 0.5,
            Self::R => 0.25,
        }
    }

    /// (α_bs, α_ds1, α_ds2) of the shrinkage, MC2010 §5.1.9.4.4: (800, 3, 0.013) (S),
    /// (700, 4, 0.012) (N), (600, 6, 0.012) (R).
    pub fn mc2010_alpha_shrinkage(self) -> (f64, f64, f64) {
        match self {
            Self::S => (800.0, 3.0, 0.013),
            Self::N => (700.0, 4.0, 0.012),
            Self::R => (600.0, 6.0, 0.012),
        }
    }
}

/// A concrete with its environment: the parameters of creep and shrinkage (immutable data).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CreepConcrete {
    /// Which code's formulas.
    pub code: CreepCode,
    /// Mean cylinder strength at 28 days f_cm [MPa] (f_ck = f_cm − 8).
    pub f_cm: f64,
    /// Cement class.
    pub cement: CementClass,
    /// Relative humidity of the environment RH [%].
    pub rh: f64,
    /// Notional size h₀ = 2A_c/u [mm] (EN 1992-1-1 (B.6)): A_c the area of the concrete section,
    /// u the perimeter exposed to drying.
    pub h0: f64,
    /// Age at the start of drying t_s (end of curing) [days].
    pub t_s: f64,
}

impl CreepConcrete {
    /// A concrete by `code` with mean strength `f_cm` [MPa] (> 8), cement class `cement`,
    /// relative humidity `rh` [%] (0–100), notional size `h0` [mm] (> 0), drying from the age
    /// `t_s` [days] (> 0).
    pub fn new(
        code: CreepCode,
        f_cm: f64,
        cement: CementClass,
        rh: f64,
        h0: f64,
        t_s: f64,
    ) -> Result<Self, CreepError> {
        let check = |ok: bool, name, value, expected| {
            if ok {
                Ok(())
            } else {
                Err(CreepError::Input { name, value, expected })
            }
        };
        check(
            f_cm.is_finite() && f_cm > 8.0,
            "f_cm",
            f_cm,
            "a mean strength above 8 MPa",
        )?;
        check((0.0..=100.0).contains(&rh), "rh", rh, "a relative humidity in 0–100 %")?;
        check(h0.is_finite() && h0 > 0.0, "h0", h0, "a positive notional size [mm]")?;
        check(t_s.is_finite() && t_s > 0.0, "t_s", t_s, "a positive age [days]")?;
        Ok(Self {
            code,
            f_cm,
            cement,
            rh,
            h0,
            t_s,
        })
    }

    /// β_cc(t) = f_cm(t)/f_cm (EN 1992-1-1 Eq. 3.2 or MC2010 §5.1.9.1, each with its s).
    pub fn strength_ratio(&self, t: f64) -> f64 {
        let s = match self.code {
            CreepCode::Ec2AnnexB => self.cement.ec2_s(),
            CreepCode::FibMc2010 => self.cement.mc2010_s(self.f_cm),
        };
        strength_development(s, t)
    }

    /// Mean strength at the age `t` [days], f_cm(t) = β_cc(t) f_cm [MPa] (EN 1992-1-1 Eq. 3.1).
    pub fn f_cm_at(&self, t: f64) -> f64 {
        self.strength_ratio(t) * self.f_cm
    }

    /// The modulus the creep coefficient is referred to [MPa]: the 28-day tangent modulus, E_c =
    /// 1.05 E_cm (EN 1992-1-1 §3.1.4(2), E_cm of Table 3.1) or E_ci = 21 500 (f_cm/10)^⅓
    /// (MC2010 §5.1.7.2, quartzite aggregate, α_E = 1; its development in time §5.1.9.3).
    pub fn creep_reference_modulus(&self) -> f64 {
        match self.code {
            CreepCode::Ec2AnnexB => 1.05 * ec2_table_3_1(self.f_cm).e_cm,
            CreepCode::FibMc2010 => 21_500.0 * (self.f_cm / 10.0).cbrt(),
        }
    }

    /// The instantaneous (tangent) modulus at the age `t` [days], E(t) [MPa]: EN 1992-1-1
    /// 1.05 E_cm(t) with E_cm(t) = (f_cm(t)/f_cm)^0.3 E_cm (§3.1.3(3), Eq. 3.5); MC2010
    /// E_ci(t) = β_cc(t)^0.5 E_ci. E(28) = [`Self::creep_reference_modulus`].
    pub fn modulus(&self, t: f64) -> f64 {
        let exponent = match self.code {
            CreepCode::Ec2AnnexB => 0.3,
            CreepCode::FibMc2010 => 0.5,
        };
        self.strength_ratio(t).powf(exponent) * self.creep_reference_modulus()
    }

    /// The creep coefficient φ(t, t₀) of the code for a load applied at the age `t0` [days],
    /// at the age `t` [days] (0 for t ≤ t₀), referred to [`Self::creep_reference_modulus`].
    pub fn creep_coefficient(&self, t: f64, t0: f64) -> f64 {
        let (f, rh, h) = (self.f_cm, self.rh, self.h0);
        match self.code {
            CreepCode::Ec2AnnexB => ec2_creep_factors(f, rh, h, self.cement, t, t0, t0).phi,
            CreepCode::FibMc2010 => mc2010_creep_factors(f, rh, h, self.cement, t, t0, t0).phi,
        }
    }

    /// The creep compliance J(t, t₀) = 1/E(t₀) + φ(t, t₀)/E_c [1/MPa]: the strain at the age
    /// `t` under a unit stress applied at `t0` [days] (0 for t < t₀).
    pub fn compliance(&self, t: f64, t0: f64) -> f64 {
        if t < t0 {
            return 0.0;
        }
        1.0 / self.modulus(t0) + self.creep_coefficient(t, t0) / self.creep_reference_modulus()
    }

    /// Total shrinkage strain ε_cs(t) at the age `t` [days] (negative: a shortening), by
    /// EN 1992-1-1 §3.1.4(6)/B.2 ([`ec2_shrinkage_factors`]) or MC2010 §5.1.9.4.4
    /// ([`mc2010_shrinkage_factors`]).
    pub fn shrinkage(&self, t: f64) -> f64 {
        let (f, rh, h, c, ts) = (self.f_cm, self.rh, self.h0, self.cement, self.t_s);
        match self.code {
            CreepCode::Ec2AnnexB => -ec2_shrinkage_factors(f, rh, h, c, t, ts).eps_cs,
            CreepCode::FibMc2010 => mc2010_shrinkage_factors(f, rh, h, c, t, ts).eps_cs,
        }
    }

    /// The imposed (stress-free) strain increment of shrinkage over [t, t + Δt],
    /// ε_cs(t + Δt) − ε_cs(t): the `d_eps_imposed` of [`DirichletSeries::step`].
    pub fn shrinkage_increment(&self, t: f64, dt: f64) -> f64 {
        self.shrinkage(t + dt) - self.shrinkage(t)
    }
}

#[cfg(test)]
mod testing {
    //! Shared helpers of the creep tests: a relative comparison, and the concretes and series
    //! that the tests of several files use.

    use super::{CementClass, CreepCode, CreepConcrete, DirichletSeries, DirichletSpec};

    /// |a − b| ≤ rel |b|.
    pub fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs()
    }

    pub fn ec2(f_cm: f64, cement: CementClass, rh: f64) -> CreepConcrete {
        CreepConcrete::new(CreepCode::Ec2AnnexB, f_cm, cement, rh, 150.0, 7.0).expect("valid concrete")
    }

    pub fn mc2010(f_cm: f64, cement: CementClass, rh: f64) -> CreepConcrete {
        CreepConcrete::new(CreepCode::FibMc2010, f_cm, cement, rh, 150.0, 7.0).expect("valid concrete")
    }

    /// The concretes of the series and integrator tests: EN 1992-1-1 C30/37 class N and C40/50
    /// class R (f_cm > 35: α₁…α₃), MC2010 C30/37 class N; RH = 50 % and 80 %.
    pub fn concretes() -> Vec<CreepConcrete> {
        let mut v = Vec::new();
        for rh in [50.0, 80.0] {
            v.push(ec2(38.0, CementClass::N, rh));
            v.push(ec2(48.0, CementClass::R, rh));
            v.push(mc2010(38.0, CementClass::N, rh));
        }
        v
    }

    pub fn series(c: CreepConcrete) -> DirichletSeries {
        DirichletSeries::fit(c, DirichletSpec::default()).expect("fit")
    }
}

#[cfg(test)]
mod tests {
    use super::testing::{close, ec2, mc2010};
    use super::*;

    /// EN 1992-1-1 §3.1.2(6) and §3.1.3(3) by hand: β_cc(7) = e^{0.25(1 − 2)} = 0.7788008 (N),
    /// E_cm(7) = 0.7788008^0.3 · 22 000 · 3.8^0.3 = 30 463.91 MPa, E(7) = 1.05 E_cm(7); MC2010:
    /// E_ci = 21 500 · 3.8^⅓ = 33 550.55 MPa, E_ci(7) = e^{0.5(1 − 2)·0.5} E_ci = 26 129.20 MPa.
    #[test]
    fn moduli_by_hand() {
        let c = ec2(38.0, CementClass::N, 50.0);
        assert!(close(c.strength_ratio(7.0), 0.7788008, 1e-7));
        assert!(close(c.f_cm_at(7.0), 0.7788008 * 38.0, 1e-7));
        assert!(close(c.modulus(7.0), 1.05 * 30_463.91, 1e-6));
        assert!(close(c.modulus(28.0), c.creep_reference_modulus(), 1e-14));
        assert!(c.modulus(365.0) > c.modulus(28.0), "E grows after 28 days");
        let m = mc2010(38.0, CementClass::N, 50.0);
        assert!(close(m.creep_reference_modulus(), 33_550.55, 1e-6));
        assert!(close(m.modulus(7.0), 26_129.20, 1e-6));
        // s = 0.20 for every class above f_cm = 60 MPa
        assert_eq!(CementClass::S.mc2010_s(68.0), 0.20);
    }

    /// Bad input is refused with the parameter's name.
    #[test]
    fn bad_input() {
        let bad = CreepConcrete::new(CreepCode::Ec2AnnexB, 38.0, CementClass::N, 120.0, 150.0, 7.0);
        assert!(matches!(bad, Err(CreepError::Input { name: "rh", .. })), "{bad:?}");
        let bad = CreepConcrete::new(CreepCode::FibMc2010, 38.0, CementClass::N, 50.0, 0.0, 7.0);
        assert!(matches!(bad, Err(CreepError::Input { name: "h0", .. })), "{bad:?}");
        let spec = DirichletSpec {
            units: MAX_UNITS + 1,
            ..DirichletSpec::default()
        };
        let bad = DirichletSeries::fit(ec2(38.0, CementClass::N, 50.0), spec);
        assert!(matches!(bad, Err(CreepError::Input { name: "units", .. })), "{bad:?}");
    }
}
