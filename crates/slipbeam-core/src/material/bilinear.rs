//! Elastic–plastic law with linear kinematic hardening, 1-D return mapping (theory.md §4.3):
//!
//! σ_tr = E(ε − ε_p), ξ = σ_tr − q, f = |ξ| − f_y; if f > 0: Δγ = f/(E + H),
//! ε_p += Δγ sign ξ, q += H Δγ sign ξ, E_t = E H/(E + H), with H = E E_h/(E − E_h) the plastic
//! modulus that gives the post-yield slope E_h. E_h = 0 is perfect plasticity.
//!
//! Internal variables: v[0] = ε_p (plastic strain); the back stress is q = H ε_p.
//! Used for structural steel, reinforcement and elastic–plastic connectors (then ε = slip,
//! σ = shear flow or stud force).

use super::{Increment, UniState};

/// Bilinear law.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Bilinear {
    /// Elastic modulus E.
    pub e: f64,
    /// Yield stress f_y (> 0).
    pub fy: f64,
    /// Post-yield slope E_h (0 ≤ E_h < E).
    pub eh: f64,
}

impl Bilinear {
    fn plastic_modulus(&self) -> f64 {
        self.e * self.eh / (self.e - self.eh)
    }

    pub(super) fn trial(&self, c: &UniState, eps: f64, _inc: &Increment) -> UniState {
        let h = self.plastic_modulus();
        let ep = c.v[0];
        let sig_tr = self.e * (eps - ep);
        let xi = sig_tr - h * ep;
        let f = xi.abs() - self.fy;
        if f <= 0.0 {
            return UniState {
                eps,
                sig: sig_tr,
                tan: self.e,
                v: c.v,
            };
        }
        let dg = f / (self.e + h);
        let ep_new = ep + dg * xi.signum();
        UniState {
            eps,
            sig: self.e * (eps - ep_new),
            tan: self.e * h / (self.e + h),
            v: [ep_new, c.v[1], c.v[2]],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{check_path, check_revert};
    use super::super::UniaxialLaw;
    use super::*;

    const PATH: [f64; 12] = [
        0.0005, 0.001, 0.002, 0.004, 0.003, 0.0, -0.002, -0.005, -0.003, 0.001, 0.006, 0.0055,
    ];

    #[test]
    fn tangent_matches_finite_differences_with_reversals() {
        for eh in [0.0, 2100.0] {
            let law = UniaxialLaw::Bilinear(Bilinear {
                e: 210000.0,
                fy: 355.0,
                eh,
            });
            check_path(&law, &PATH, 1e-9, 1e-6);
            check_revert(&law, &PATH);
        }
    }

    /// Hand calculation: E = 200 GPa, f_y = 400, E_h = 2 GPa. At ε = 0.01 (monotonic):
    /// σ = f_y + E_h (ε − ε_y) = 400 + 2000·(0.01 − 0.002) = 416 MPa, back stress q = 16 MPa.
    /// Unloading by Δε = −0.004 is elastic and ends exactly at reverse yield, σ = 416 − 800 =
    /// −384 = q − f_y (kinematic hardening: the elastic range stays 2 f_y wide); a further −0.001
    /// follows the hardening slope: σ = −384 − 2000·0.001 = −386 MPa.
    #[test]
    fn hand_calculation_with_kinematic_hardening() {
        let law = Bilinear {
            e: 200000.0,
            fy: 400.0,
            eh: 2000.0,
        };
        let s = law.trial(&UniState::default(), 0.01, &Increment::STATIC);
        assert!((s.sig - 416.0).abs() < 1e-9, "{}", s.sig);
        assert!((s.tan - 2000.0).abs() < 1e-9);
        let u = law.trial(&s, 0.006, &Increment::STATIC);
        assert!((u.sig + 384.0).abs() < 1e-9, "{}", u.sig);
        assert_eq!(u.tan, 200000.0);
        let y = law.trial(&s, 0.005, &Increment::STATIC);
        assert!(
            (y.sig + 386.0).abs() < 1e-9 && (y.tan - 2000.0).abs() < 1e-9,
            "{}",
            y.sig
        );
    }
}
