//! Concrete: EN 1992-1-1 §3.1.5 (Eq. 3.14) in compression, linear in tension to f_ct followed
//! by linear softening or nothing. Compression negative.
//!
//! After the peak the law softens in one of two ways:
//! * crack band ([`super::crack_band`], the default of the model file): a line from the peak
//!   (ε_c1, f_cm) to the residual r·f_cm and a tension line, both sized by the fracture energies
//!   and the point's crack band, the length of its element ([`ConcreteEc2::at_length`]);
//! * unregularised: the envelopes below, whatever the mesh.
//!
//! Unregularised envelope in compression (c = −ε > 0, η = c/ε_c1, k = 1.05 E_cm ε_c1/f_cm):
//! p(c) = f_cm (kη − η²)/(1 + (k − 2)η) for c ≤ ε_cu1; beyond, the line continuing with the slope
//! at ε_cu1 down to a residual r·f_cm, then constant (if ε_cu1 = ε_c1, where the slope is zero,
//! the peak stress is held).
//! Envelope in tension (e = ε − ε_pl): σ = E_cm e up to ε_cr = f_ct/E_cm, then
//! f_ct (ε_tu − e)/(ε_tu − ε_cr) to zero at ε_tu = n·ε_cr ("softening"; with the crack band ε_tu
//! follows from G_F), or to zero at ε_ts ("stiffening", the tension stiffening of reinforced
//! concrete, never regularised), or 0 ("none").
//!
//! Why tension stiffening for a reinforced slab: the rebars spread the cracks at the crack
//! spacing, so the mean stress of the concrete between them falls with the mean strain, over any
//! element length (Gilbert & Warner 1978; EN 1994-1-1 §7.4.3(3) counts the same effect for the
//! rebar stresses). A crack band over a reinforced element longer than the crack spacing instead
//! softens the whole element at once: where the concrete's softening slope f_ct/(ε_tu − ε_cr)
//! exceeds the rebars' E_s ρ, the element's tension stiffness turns negative and each element
//! that cracks is a local snap-back (measured on the two-span CTB1: docs/validation.md).
//!
//! Unloading and reloading (stated rules):
//! * from the compression envelope: linear with the initial slope E₀ = k f_cm/ε_c1 of the EC2
//!   curve (= 1.05 E_cm) to zero stress at ε_pl = ε_min − σ(ε_min)/E₀ (≤ 0), and back along the
//!   same line until the envelope is met again;
//! * in tension, strains are measured from ε_pl; once cracked, unloading and reloading follow the
//!   secant to ε_pl (the crack closes at ε_pl, no tensile stress is recovered);
//! * below ε_pl the tension history does not matter (cracks are closed).
//!
//! Internal variables: v[0] = ε_min (most compressive strain reached, ≤ 0), v[1] = largest
//! tensile strain e reached (≥ 0).
//!
//! The unloading/reloading rules and the tension branch are shared by the concrete laws
//! ([`hysteresis`] with a [`ConcreteTension`]): another concrete law gives its compression
//! envelope, its unloading modulus E₀ and its tension parameters.

use super::crack_band::{softening_line, CrackBand, Limited, SofteningLaw};
use super::{ec2_k, ec2_table_3_1, Increment, Status, UniState};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Concrete in tension after cracking.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum TensionSpec {
    /// Linear softening to zero: by the fracture energy over the crack band (the default
    /// regularisation), or at `softening_factor` × the cracking strain without it. The law of
    /// plain concrete, where one crack forms.
    #[default]
    Softening,
    /// Tension stiffening of reinforced concrete: the mean tensile stress of the concrete between
    /// the cracks falls linearly from f_ct at cracking to zero at `stiffening_strain` (default:
    /// the yield strain of the section's rebars), whatever the mesh: the rebars spread the
    /// cracks, so nothing localises in one element.
    Stiffening,
    /// No tensile stress at all.
    None,
}

impl TensionSpec {
    /// The branch of the law: softening to zero at `factor` × the cracking strain, or stiffening
    /// to zero at the strain `stiffening_end` (NaN until the section's rebars give it,
    /// [`TensionBranch::with_stiffening_end`]).
    pub fn branch(self, factor: f64, stiffening_end: f64) -> TensionBranch {
        match self {
            Self::Softening => TensionBranch::Softening { factor },
            Self::Stiffening => TensionBranch::Stiffening { end: stiffening_end },
            Self::None => TensionBranch::None,
        }
    }

    /// The name in a model file.
    pub fn name(self) -> &'static str {
        match self {
            Self::Softening => "softening",
            Self::Stiffening => "stiffening",
            Self::None => "none",
        }
    }
}

/// Behaviour after cracking.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum TensionBranch {
    /// No tensile strength after cracking (and none before if `fct` is 0).
    None,
    /// Linear softening to zero at ε_tu = `factor` · ε_cr.
    Softening {
        /// ε_tu / ε_cr (> 1).
        factor: f64,
    },
    /// Tension stiffening: linear from f_ct at ε_cr to zero at ε_ts = `end`, not regularised
    /// (a descending branch of the concrete law for the concrete between the cracks: Gilbert &
    /// Warner 1978; Stramandinoli & La Rovere 2008 for its dependence on the reinforcement). The
    /// default end, the rebars' yield strain (beyond it a rebar yields at the cracks and the bond
    /// no longer loads the concrete between them), is this program's choice.
    Stiffening {
        /// ε_ts (> ε_cr); NaN until it is known.
        end: f64,
    },
}

impl TensionBranch {
    /// Stiffening whose end was left to the section's rebars (NaN) gets `end`; any other
    /// branch is returned as it is.
    pub fn with_stiffening_end(self, end: f64) -> Self {
        match self {
            Self::Stiffening { end: e } if e.is_nan() => Self::Stiffening { end },
            other => other,
        }
    }

    /// Whether the branch is stiffening with its end still to be given by the rebars.
    pub fn needs_stiffening_end(&self) -> bool {
        matches!(self, Self::Stiffening { end } if end.is_nan())
    }
}

/// EC2 concrete parameters.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ConcreteEc2 {
    /// Mean compressive strength f_cm [MPa] (> 0).
    pub fcm: f64,
    /// Secant modulus E_cm [MPa].
    pub e: f64,
    /// Strain at peak stress ε_c1 (magnitude, > 0).
    pub eps_c1: f64,
    /// Nominal ultimate strain ε_cu1 (magnitude, ≥ ε_c1).
    pub eps_cu1: f64,
    /// Tensile strength f_ct [MPa] (≥ 0).
    pub fct: f64,
    /// Post-cracking behaviour.
    pub tension: TensionBranch,
    /// Residual compressive stress after crushing, as a fraction of f_cm (0 ≤ r < 1).
    pub residual: f64,
    /// Crack-band regularisation (`None`: the unregularised envelopes).
    pub crack_band: Option<CrackBand>,
    /// ε_r of the regularised compression line at this point ([`ConcreteEc2::at_length`]);
    /// `None` until the law is placed at a point (and always without a crack band), when the
    /// unregularised envelope applies.
    pub softening_end: Option<f64>,
}

impl ConcreteEc2 {
    /// EN 1992-1-1 Table 3.1 from f_cm alone ([`ec2_table_3_1`]): E_cm, ε_c1, ε_cu1 and
    /// f_ct = f_ctm of the table; tension softening to 10 ε_cr, residual 0.2 f_cm.
    pub fn from_fcm(fcm: f64) -> Self {
        let t = ec2_table_3_1(fcm);
        Self {
            fcm,
            e: t.e_cm,
            eps_c1: t.eps_c1,
            eps_cu1: t.eps_cu1,
            fct: t.f_ctm,
            tension: TensionBranch::Softening { factor: 10.0 },
            residual: 0.2,
            crack_band: None,
            softening_end: None,
        }
    }

    /// The law at a point whose crack band is `lp` [mm] long: with a crack band,
    /// the compression line and the tension softening that dissipate G_fc/L_p and G_F/L_p
    /// ([`super::crack_band`]), and which of them had to be limited; unchanged without one.
    pub fn at_length(&self, lp: f64) -> (Self, Limited) {
        let Some(cb) = self.crack_band else {
            return (*self, Limited::default());
        };
        let law = SofteningLaw {
            eps_p: self.eps_c1,
            fc: self.fcm,
            residual: self.residual,
            e0: self.e0(),
            fct: self.fct,
            e: self.e,
        };
        regularised(&cb, &law, lp, self.tension, |end, tension| Self {
            softening_end: Some(end),
            tension,
            ..*self
        })
    }

    /// k = 1.05 E_cm ε_c1/f_cm of Eq. 3.14 ([`ec2_k`]) for these (possibly overridden) values.
    pub fn k(&self) -> f64 {
        ec2_k(self.e, self.eps_c1, self.fcm)
    }

    /// Initial slope of the compression curve E₀ = k f_cm/ε_c1.
    pub fn e0(&self) -> f64 {
        self.k() * self.fcm / self.eps_c1
    }

    /// Compressive envelope: (p, dp/dc) for c = −ε ≥ 0.
    fn compression(&self, c: f64) -> (f64, f64) {
        if let (Some(end), true) = (self.softening_end, c > self.eps_c1) {
            return softening_line(c, self.eps_c1, self.fcm, self.residual, end);
        }
        let k = self.k();
        let curve = |c: f64| {
            let eta = c / self.eps_c1;
            let den = 1.0 + (k - 2.0) * eta;
            let p = self.fcm * (k * eta - eta * eta) / den;
            let dp = self.fcm / self.eps_c1 * ((k - 2.0 * eta) * den - (k * eta - eta * eta) * (k - 2.0)) / (den * den);
            (p, dp)
        };
        if c <= self.eps_cu1 {
            return curve(c);
        }
        let (pu, dpu) = curve(self.eps_cu1);
        let slope = dpu.min(0.0);
        let floor = self.residual * self.fcm;
        let p = pu + slope * (c - self.eps_cu1);
        if p > floor && slope < 0.0 {
            (p, slope)
        } else if slope < 0.0 {
            (floor.min(pu), 0.0)
        } else {
            // ε_cu1 at the peak (ε_cu1 = ε_c1): hold the peak stress instead of dropping it
            (pu, 0.0)
        }
    }

    /// The tension branch: E_cm up to f_ct, then the post-cracking behaviour.
    pub(super) fn tension_branch(&self) -> ConcreteTension {
        ConcreteTension {
            e: self.e,
            fct: self.fct,
            branch: self.tension,
        }
    }

    pub(super) fn trial(&self, c: &UniState, eps: f64, _inc: &Increment) -> UniState {
        hysteresis(c, eps, |x| self.compression(x), self.e0(), &self.tension_branch())
    }

    pub(super) fn status(&self, s: &UniState) -> Status {
        concrete_status(s, self.eps_cu1, self.tension_branch().cracking_strain())
    }

    pub(super) fn stored_energy(&self, s: &UniState) -> f64 {
        stored_energy(s, |x| self.compression(x), self.e0())
    }
}

/// A regularised law at a point of length `lp`: the branches of `cb` for `law`, with the tension
/// softening replaced only where the law softens in tension; `make(ε_r, tension)` builds it.
pub(super) fn regularised<L>(
    cb: &CrackBand,
    law: &SofteningLaw,
    lp: f64,
    tension: TensionBranch,
    make: impl FnOnce(f64, TensionBranch) -> L,
) -> (L, Limited) {
    let (p, mut limited) = cb.at(law, lp);
    let tension = match tension {
        TensionBranch::Softening { .. } => TensionBranch::Softening {
            factor: p.tension_factor,
        },
        // the rebars spread the cracks of a stiffening law: no band
        TensionBranch::None | TensionBranch::Stiffening { .. } => {
            limited.tension = false;
            tension
        }
    };
    (make(p.compression_end, tension), limited)
}

/// The tension side of a concrete law: linear with modulus `e` up to the tensile strength `fct`,
/// then `branch`; strains measured from ε_pl (module documentation).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub(super) struct ConcreteTension {
    /// Modulus up to cracking [MPa] (E_cm for EC2).
    pub e: f64,
    /// Tensile strength f_ct [MPa] (≥ 0).
    pub fct: f64,
    /// Behaviour after cracking.
    pub branch: TensionBranch,
}

impl ConcreteTension {
    /// ε_cr = f_ct/E.
    pub fn cracking_strain(&self) -> f64 {
        self.fct / self.e
    }

    /// Tension envelope: (σ, dσ/de) for e ≥ 0 measured from ε_pl.
    fn envelope(&self, e: f64) -> (f64, f64) {
        let ecr = self.cracking_strain();
        if e <= ecr {
            return (self.e * e, self.e);
        }
        let end = match self.branch {
            TensionBranch::None => return (0.0, 0.0),
            TensionBranch::Softening { factor } => factor * ecr,
            TensionBranch::Stiffening { end } => end,
        };
        if e >= end {
            (0.0, 0.0)
        } else {
            let slope = -self.fct / (end - ecr);
            (self.fct + slope * (e - ecr), slope)
        }
    }
}

/// The trial state of a concrete law at strain `eps` from the committed state `c`, with the
/// unloading/reloading rules of the module documentation: `compression(c)` is the compression
/// envelope (p, dp/dc) for c = −ε ≥ 0 (p ≥ 0 a stress magnitude), `e0` the modulus of unloading
/// and reloading from it (so ε_pl = ε_min − σ(ε_min)/E₀; E₀ ≥ the envelope's secant keeps
/// ε_pl ≤ 0), `tension` the tension side. Internal variables v[0] = ε_min, v[1] = largest tensile
/// strain from ε_pl; v[2] is carried over.
pub(super) fn hysteresis(
    c: &UniState,
    eps: f64,
    compression: impl Fn(f64) -> (f64, f64),
    e0: f64,
    tension: &ConcreteTension,
) -> UniState {
    let (eps_min, et_max) = (c.v[0], c.v[1]);
    let eps_pl = plastic_strain(eps_min, &compression, e0);
    let state = |sig: f64, tan: f64, v0: f64, v1: f64| UniState {
        eps,
        sig,
        tan,
        v: [v0, v1, c.v[2]],
    };
    if eps <= eps_min {
        let (p, dp) = compression(-eps);
        return state(-p, dp, eps, et_max);
    }
    if eps <= eps_pl {
        return state(e0 * (eps - eps_pl), e0, eps_min, et_max);
    }
    let e = eps - eps_pl;
    if e >= et_max || et_max <= tension.cracking_strain() {
        if e >= et_max {
            let (s, ds) = tension.envelope(e);
            return state(s, ds, eps_min, e);
        }
        return state(tension.e * e, tension.e, eps_min, et_max);
    }
    let secant = tension.envelope(et_max).0 / et_max;
    state(secant * e, secant, eps_min, et_max)
}

/// ε_pl = ε_min − σ(ε_min)/E₀: where unloading from the most compressive strain reached,
/// `eps_min`, with E₀ reaches zero stress (`compression` as in [`hysteresis`]).
fn plastic_strain(eps_min: f64, compression: impl Fn(f64) -> (f64, f64), e0: f64) -> f64 {
    eps_min + compression(-eps_min).0 / e0
}

/// The energy a concrete point gives back unloading from the trial state `s` to zero stress,
/// ψ [MPa] ([`super::UniaxialLaw::stored_energy`]): σ²/(2E₀) in compression, ½ σ (ε − ε_pl)
/// along the secant in tension (`compression`, `e0` as in [`hysteresis`]).
pub(super) fn stored_energy(s: &UniState, compression: impl Fn(f64) -> (f64, f64), e0: f64) -> f64 {
    if s.sig <= 0.0 {
        return 0.5 * s.sig * s.sig / e0;
    }
    0.5 * s.sig * (s.eps - plastic_strain(s.v[0], compression, e0))
}

/// Status of a concrete history: crushed once the most compressive strain passes `eps_cu`
/// (a magnitude), cracked once the tensile strain from ε_pl passes `cracking_strain`.
pub(super) fn concrete_status(s: &UniState, eps_cu: f64, cracking_strain: f64) -> Status {
    if -s.v[0] > eps_cu {
        Status::Crushed
    } else if s.v[1] > cracking_strain {
        Status::Cracked
    } else {
        Status::Elastic
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{check_path, check_revert, work};
    use super::super::UniaxialLaw;
    use super::*;

    /// EN 1992-1-1 Table 3.1 for C30/37 (f_cm = 38): E_cm = 33 GPa (32.84), ε_c1 = 2.2 ‰
    /// (0.7·38^0.31 = 2.1619), f_ctm = 2.9 MPa; the stress at ε_c1 is f_cm.
    #[test]
    fn ec2_parameters_and_peak() {
        let c = ConcreteEc2::from_fcm(38.0);
        assert!((c.e - 32836.6).abs() < 1.0, "{}", c.e);
        assert!((c.eps_c1 - 2.1619e-3).abs() < 1e-6, "{}", c.eps_c1);
        assert!((c.fct - 2.896).abs() < 1e-3, "{}", c.fct);
        assert_eq!(c.eps_cu1, 3.5e-3);
        let s = c.trial(&UniState::default(), -c.eps_c1, &Increment::STATIC);
        assert!((s.sig + 38.0).abs() < 1e-9 && s.tan.abs() < 1e-6, "{} {}", s.sig, s.tan);
        // cracking at f_ct, zero beyond 10 ε_cr
        let t = c.trial(&UniState::default(), c.fct / c.e, &Increment::STATIC);
        assert!((t.sig - c.fct).abs() < 1e-12);
        assert_eq!(
            c.trial(&UniState::default(), 11.0 * c.fct / c.e, &Increment::STATIC)
                .sig,
            0.0
        );
    }

    #[test]
    fn tangent_matches_finite_differences_with_unloading_and_softening() {
        let c = ConcreteEc2::from_fcm(35.0);
        let ecr = c.fct / c.e;
        let path = [
            -0.0005,
            -0.0015,
            -0.0025,
            -0.0030,
            -0.0015,
            -0.0008,
            -0.0025,
            -0.0038,
            -0.0045,
            -0.006,
            -0.004,
            -0.0045 + 0.5 * ecr,
            -0.0045 + 3.0 * ecr,
            -0.0045 + 2.0 * ecr,
            -0.0045 + 5.0 * ecr,
            -0.0045 + 12.0 * ecr,
            -0.0049,
            -0.012,
        ];
        let law = UniaxialLaw::Concrete(c);
        check_path(&law, &path, 1e-10, 1e-5);
        check_revert(&law, &path);
        let t = [
            0.5 * ecr,
            1.5 * ecr,
            3.0 * ecr,
            2.0 * ecr,
            0.5 * ecr,
            4.0 * ecr,
            11.0 * ecr,
            -0.001,
            -0.0005,
            0.0002,
        ];
        check_path(&law, &t, 1e-10, 1e-5);
        let brittle = UniaxialLaw::Concrete(ConcreteEc2 {
            tension: TensionBranch::None,
            ..c
        });
        check_path(
            &brittle,
            &[0.5 * ecr, 2.0 * ecr, 0.5 * ecr, -0.001, -0.0005],
            1e-10,
            1e-5,
        );
    }

    /// Unloading from ε_min = −3 ‰ reaches zero stress at ε_pl = ε_min − σ(ε_min)/E₀ and cracks
    /// after that do not recover tensile stress.
    #[test]
    fn unloading_rule() {
        let c = ConcreteEc2::from_fcm(35.0);
        let s = c.trial(&UniState::default(), -0.003, &Increment::STATIC);
        let eps_pl = -0.003 - s.sig / c.e0();
        let z = c.trial(&s, eps_pl, &Increment::STATIC);
        assert!(z.sig.abs() < 1e-12, "{}", z.sig);
        assert!(eps_pl < 0.0);
        assert!(
            c.status(&s) == Status::Elastic && c.status(&c.trial(&s, -0.004, &Increment::STATIC)) == Status::Crushed
        );
    }

    /// With ε_cu1 = ε_c1 the stress holds f_cm beyond the peak (no sudden drop to the residual).
    #[test]
    fn crushing_at_the_peak_holds_the_stress() {
        let c = ConcreteEc2 {
            eps_cu1: ConcreteEc2::from_fcm(30.0).eps_c1,
            ..ConcreteEc2::from_fcm(30.0)
        };
        let s = c.trial(&UniState::default(), -2.0 * c.eps_c1, &Increment::STATIC);
        assert!((s.sig + c.fcm).abs() < 1e-9 * c.fcm, "{}", s.sig);
    }

    /// The EC2 law with the default crack band of f_cm = 38 (G_F = 0.1405, G_fc = 54.25 N/mm).
    fn regularised(lp: f64) -> ConcreteEc2 {
        let fcm = 38.0;
        ConcreteEc2 {
            crack_band: Some(CrackBand {
                gf: CrackBand::mc2010_gf(fcm),
                gfc: CrackBand::nakamura_higai_gfc(fcm),
            }),
            ..ConcreteEc2::from_fcm(fcm)
        }
        .at_length(lp)
        .0
    }

    /// The energy dissipated by the regularised law, integrated from its computed stress–strain
    /// curve, is G/L_p: in compression from the peak to the residual (loading to ε_r and
    /// unloading to zero stress, less the same at the peak), in tension the whole area to ε_tu.
    #[test]
    fn regularised_branches_dissipate_the_fracture_energy_over_the_point_length() {
        for lp in [25.0, 100.0, 400.0] {
            let l = regularised(lp);
            let cb = l.crack_band.expect("regularised");
            let er = l.softening_end.expect("placed at a point");
            let law = UniaxialLaw::Concrete(l);
            let dissipated = |to: f64| {
                let (w1, s) = work(&law, UniState::default(), -to, 200_000);
                let eps_pl = s.eps - s.sig / l.e0();
                let (w2, z) = work(&law, s, eps_pl, 10);
                assert!(z.sig.abs() < 1e-9, "{}", z.sig);
                w1 + w2
            };
            let g = dissipated(er) - dissipated(l.eps_c1);
            assert!(
                (g * lp / cb.gfc - 1.0).abs() < 1e-6,
                "lp {lp}: {} vs {}",
                g * lp,
                cb.gfc
            );
            let TensionBranch::Softening { factor } = l.tension else {
                panic!("softening expected")
            };
            let etu = factor * l.fct / l.e;
            let (w, s) = work(&law, UniState::default(), etu, 200_000);
            assert!(
                s.sig.abs() < 1e-9 && (w * lp / cb.gf - 1.0).abs() < 1e-6,
                "lp {lp}: {w}"
            );
            // the residual is held beyond ε_r
            let r = l.trial(&UniState::default(), -1.5 * er, &Increment::STATIC);
            assert!((r.sig + l.residual * l.fcm).abs() < 1e-12 && r.tan == 0.0);
        }
    }

    /// Finite-difference tangents on every branch of the regularised law: the curve, the
    /// softening line, the residual, unloading and reloading, cracking, the tension line and
    /// the secant, and the limited branches of a point too long for its energies.
    #[test]
    fn regularised_tangents_match_finite_differences() {
        for lp in [50.0, 300.0, 5000.0] {
            let l = regularised(lp);
            let er = l.softening_end.expect("placed at a point");
            let ecr = l.fct / l.e;
            let path = [
                -0.001,
                -0.002,
                -0.5 * (l.eps_c1 + er),
                -0.3 * (l.eps_c1 + er),
                -0.6 * (l.eps_c1 + er),
                -er - 0.001,
                -er,
                -0.4 * er,
                -1.2 * er,
            ];
            let law = UniaxialLaw::Concrete(l);
            check_path(&law, &path, 1e-10, 1e-5);
            check_revert(&law, &path);
            let t = [
                0.5 * ecr,
                1.2 * ecr,
                1.6 * ecr,
                0.7 * ecr,
                1.9 * ecr,
                40.0 * ecr,
                -0.001,
            ];
            check_path(&law, &t, 1e-11, 1e-5);
        }
        // 5 m points are too long for both energies: the branches are as steep as unloading
        let (l, lim) = regularised(1.0).at_length(5000.0);
        assert!(lim.compression && lim.tension);
        assert!((l.softening_end.expect("placed") - l.eps_c1 - 0.8 * l.fcm / l.e0()).abs() < 1e-15);
    }

    /// Tension stiffening: hand values on the line from (ε_cr, f_ct) to (ε_ts, 0), the crack
    /// band leaves it as it is at any length (and still regularises the compression), finite-
    /// difference tangents on every branch, and the energy dissipated to ε_ts is the area
    /// ½ f_ct ε_ts (the whole triangle: unloading goes along the secant).
    #[test]
    fn tension_stiffening_line_and_no_band() {
        let base = ConcreteEc2::from_fcm(29.0);
        let (fct, e) = (2.5, 30_300.0);
        let ets = 430.0 / 200_000.0;
        let c = ConcreteEc2 {
            fct,
            e,
            tension: TensionSpec::Stiffening.branch(10.0, ets),
            crack_band: Some(CrackBand { gf: 0.134, gfc: 47.4 }),
            ..base
        };
        let ecr = fct / e;
        // hand: halfway along the line σ = f_ct/2, slope −f_ct/(ε_ts − ε_cr)
        let mid = c.trial(&UniState::default(), 0.5 * (ecr + ets), &Increment::STATIC);
        assert!((mid.sig - 1.25).abs() < 1e-12, "{}", mid.sig);
        assert!((mid.tan + fct / (ets - ecr)).abs() < 1e-9, "{}", mid.tan);
        for lp in [30.0, 625.0, 5000.0] {
            let (at, lim) = c.at_length(lp);
            assert_eq!(at.tension, c.tension, "band {lp} mm changed the stiffening");
            assert!(!lim.tension && at.softening_end.is_some());
        }
        let law = UniaxialLaw::Concrete(c.at_length(625.0).0);
        let t = [
            0.5 * ecr,
            3.0 * ecr,
            1.5 * ecr,
            10.0 * ecr,
            0.5 * ets,
            1.2 * ets,
            -0.001,
            0.0002,
        ];
        check_path(&law, &t, 1e-11, 1e-5);
        check_revert(&law, &t);
        let (w, s) = work(&law, UniState::default(), ets, 200_000);
        assert!(s.sig.abs() < 1e-12 && (w / (0.5 * fct * ets) - 1.0).abs() < 1e-6, "{w}");
        // the default end: left open (NaN) until the section's rebars give it
        let open = TensionSpec::Stiffening.branch(10.0, f64::NAN);
        assert!(open.needs_stiffening_end());
        assert_eq!(open.with_stiffening_end(ets), TensionBranch::Stiffening { end: ets });
        assert_eq!(c.tension.with_stiffening_end(1.0), c.tension);
    }

    /// Without a crack band the law does not depend on the point's length (the unregularised
    /// option is the law of before, bit for bit).
    #[test]
    fn unregularised_law_ignores_the_length() {
        let c = ConcreteEc2::from_fcm(30.0);
        assert_eq!(c.at_length(10.0).0, c);
        assert!(UniaxialLaw::Concrete(c).at_length(10.0).is_none());
    }
}
