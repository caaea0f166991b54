//! Kinematic transforms between global element displacements p and the local displacements
//! d_l of the geometrically linear formulation (the OpenSees `CrdTransf` idea):
//! f_g = Bᵀ f_l, K_g = Bᵀ K_l B + Σ f_l,m H_m. Co-rotational kinematics (theory.md §2) come as a
//! second variant.

use super::{Mat12, Vec12};

/// Kinematics of an element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Transform {
    /// Small displacements: the beam axis is the global x axis, local = global.
    #[default]
    Linear,
}

impl Transform {
    /// Local displacements from global ones.
    pub fn local_displacements(&self, p: &Vec12, d_l: &mut Vec12) {
        match self {
            Self::Linear => *d_l = *p,
        }
    }

    /// Maps the local force and tangent to global ones, in place.
    pub fn to_global(&self, _p: &Vec12, _f: &mut Vec12, _k: &mut Mat12) {
        match self {
            Self::Linear => {}
        }
    }
}
