//! Linear elastic layer section: N = E·A·(ε − ε₀), M = E·I·(κ − κ₀) (E in MPa, A in mm², I in
//! mm⁴), with [ε₀, κ₀] the imposed strain field ([`Imposed`]; zero without one).

use super::{Imposed, Mat2, Vec2};

/// Elastic section with axial rigidity `ea` [N] and flexural rigidity `ei` [N·mm²] about the
/// reference axis (the centroid, so there is no axial–bending coupling).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ElasticSection {
    ea: f64,
    ei: f64,
    /// Mechanical generalised strain [ε − ε₀, κ − κ₀] of the trial state.
    trial: Vec2,
    committed: Vec2,
}

impl ElasticSection {
    /// Section from E [MPa], A [mm²], I [mm⁴].
    pub fn new(e: f64, a: f64, i: f64) -> Self {
        Self {
            ea: e * a,
            ei: e * i,
            trial: [0.0; 2],
            committed: [0.0; 2],
        }
    }

    /// Axial rigidity EA [N].
    pub fn ea(&self) -> f64 {
        self.ea
    }

    /// Flexural rigidity EI [N·mm²].
    pub fn ei(&self) -> f64 {
        self.ei
    }

    pub(super) fn set_trial(&mut self, e: Vec2, imposed: &Imposed) {
        let [ec, kc] = imposed.concrete;
        self.trial = [e[0] - imposed.eps - ec, e[1] - imposed.kappa - kc];
    }

    pub(super) fn force(&self) -> Vec2 {
        [self.ea * self.trial[0], self.ei * self.trial[1]]
    }

    /// ½ (EA ε² + EI κ²) of the mechanical strain at the trial state [N·mm/mm].
    pub(super) fn stored_energy(&self) -> f64 {
        let f = self.force();
        0.5 * (f[0] * self.trial[0] + f[1] * self.trial[1])
    }

    pub(super) fn tangent(&self) -> Mat2 {
        [[self.ea, 0.0], [0.0, self.ei]]
    }

    pub(super) fn commit(&mut self) {
        self.committed = self.trial;
    }

    pub(super) fn revert(&mut self) {
        self.trial = self.committed;
    }
}
