//! Uplift law of a stud row: linear in compression (bilateral, until contact replaces it),
//! elastic–perfectly plastic in tension: V = k (g − g_p) ≤ V_u.
//! Internal variable: v[0] = g_p (plastic gap, ≥ 0).

use super::{Increment, UniState};

/// Tension-plastic spring.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TensionPlastic {
    /// Stiffness k (per unit length or per stud).
    pub k: f64,
    /// Tensile strength V_u (> 0; infinity for a linear tension spring).
    pub vu: f64,
    /// Stiffness in compression: k (bilateral) or 0 (tension only, contact carries compression).
    pub kc: f64,
}

impl TensionPlastic {
    pub(super) fn trial(&self, c: &UniState, g: f64, _inc: &Increment) -> UniState {
        let gp = c.v[0];
        if g - gp <= 0.0 {
            return UniState {
                eps: g,
                sig: self.kc * (g - gp),
                tan: self.kc,
                v: c.v,
            };
        }
        let v_tr = self.k * (g - gp);
        if v_tr <= self.vu {
            UniState {
                eps: g,
                sig: v_tr,
                tan: self.k,
                v: c.v,
            }
        } else {
            UniState {
                eps: g,
                sig: self.vu,
                tan: 0.0,
                v: [g - self.vu / self.k, c.v[1], c.v[2]],
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{check_path, check_revert};
    use super::super::UniaxialLaw;
    use super::*;

    #[test]
    fn tangent_and_history() {
        let law = UniaxialLaw::TensionPlastic(TensionPlastic {
            k: 100.0,
            vu: 30.0,
            kc: 100.0,
        });
        let path = [0.1, 0.25, 0.4, 0.6, 0.5, 0.2, -0.1, 0.3, 0.55, 0.7];
        check_path(&law, &path, 1e-7, 1e-6);
        check_revert(&law, &path);
        // hand: yield at g = 0.3; at 0.6 plastic gap 0.3; back to 0.5 → V = 100·0.2 = 20
        let l = TensionPlastic {
            k: 100.0,
            vu: 30.0,
            kc: 100.0,
        };
        let s = l.trial(&UniState::default(), 0.6, &Increment::STATIC);
        assert_eq!((s.sig, s.v[0]), (30.0, 0.3));
        assert!((l.trial(&s, 0.5, &Increment::STATIC).sig - 20.0).abs() < 1e-12);
    }
}
