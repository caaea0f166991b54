//! Kinematic transforms between global element displacements p and the local displacements
//! d_l of the geometrically linear formulation (the OpenSees `CrdTransf` idea):
//! f_g = Bᵀ f_l, K_g = Bᵀ K_l B + Σ f_l,m H_m.

use super::corotational;
use super::{Mat12, Vec12};

/// Kinematics of an element.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Transform {
    /// Small displacements: the beam axis is the global x axis, local = global.
    #[default]
    Linear,
    /// Large displacements and rotations (theory.md §2); `d` = h_a + h_b.
    Corotational {
        /// Distance between the layer reference axes [mm].
        d: f64,
    },
}

impl Transform {
    /// Local displacements from global ones (element of initial length `l0`).
    pub fn local_displacements(&self, l0: f64, p: &Vec12, d_l: &mut Vec12) {
        match self {
            Self::Linear => *d_l = *p,
            Self::Corotational { d } => *d_l = corotational::frame(l0, *d, p).d_l,
        }
    }

    /// Maps the local force and tangent to global ones, in place.
    pub fn to_global(&self, l0: f64, p: &Vec12, f: &mut Vec12, k: &mut Mat12) {
        match self {
            Self::Linear => {}
            Self::Corotational { d } => corotational::to_global(&corotational::frame(l0, *d, p), f, k),
        }
    }
}
