//! Linear connector law F = k·δ (δ = slip or gap [mm], k [N/mm²], F [N/mm]).

/// Linear spring per unit length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearLaw {
    k: f64,
    trial: f64,
    committed: f64,
}

impl LinearLaw {
    /// Law with stiffness `k` [N/mm²].
    pub fn new(k: f64) -> Self {
        Self {
            k,
            trial: 0.0,
            committed: 0.0,
        }
    }

    /// Stiffness [N/mm²].
    pub fn stiffness(&self) -> f64 {
        self.k
    }

    pub(super) fn set_trial(&mut self, delta: f64) {
        self.trial = delta;
    }

    pub(super) fn force(&self) -> f64 {
        self.k * self.trial
    }

    pub(super) fn tangent(&self) -> f64 {
        self.k
    }

    pub(super) fn commit(&mut self) {
        self.committed = self.trial;
    }

    pub(super) fn revert(&mut self) {
        self.trial = self.committed;
    }
}
