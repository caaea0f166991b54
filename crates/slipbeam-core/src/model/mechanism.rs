//! Detection of rigid-body mechanisms before solving, reported in words.
//!
//! Without supports the two-layer beam moves rigidly in at most six ways, each layer translating
//! (T_x, T_y) and rotating (ω) about a point of the interface line at x = 0:
//!
//! steel: u_a = T_xa + ω_a h_a, v_a = T_ya + ω_a x, θ_a = ω_a;
//! slab:  u_b = T_xb − ω_b h_b, v_b = T_yb + ω_b x, θ_b = ω_b.
//!
//! These give slip s = T_xb − T_xa and gap g = (T_yb − T_ya) + (ω_b − ω_a) x, so a shear
//! stiffness ties T_xa = T_xb and an uplift stiffness ties T_ya = T_yb, ω_a = ω_b. Each restrained
//! DOF adds one linear condition on z = [T_xa, T_ya, ω_a, T_xb, T_yb, ω_b]; the model is a
//! mechanism exactly when these conditions leave a non-zero z (the element is free of
//! spurious zero-energy modes: EA, EI > 0 in both layers).

use super::dofs::describe;
use crate::spec::{DofName, LayerName};

/// Relative tolerance of the rank test.
const RANK_TOL: f64 = 1e-9;

/// What couples the two layers.
#[derive(Debug, Clone, Copy)]
pub struct Coupling {
    /// Some shear stiffness acts (k_s > 0).
    pub shear: bool,
    /// Some normal stiffness acts (k_v > 0).
    pub normal: bool,
}

/// Returns a description of every free rigid motion, or `None` if there is none.
/// `restrained` are global DOF indices; `nodes` their node positions; `length` scales rotations.
pub fn find(
    restrained: &[usize],
    nodes: &[f64],
    h_a: f64,
    h_b: f64,
    coupling: Coupling,
    length: f64,
) -> Option<String> {
    let l = length.max(1.0);
    // Columns (rotations first so that free variables come out as translations):
    // 0 ω_a·L, 1 ω_b·L, 2 T_ya, 3 T_yb, 4 T_xa, 5 T_xb
    let mut rows: Vec<[f64; 6]> = Vec::new();
    if coupling.shear {
        rows.push([0.0, 0.0, 0.0, 0.0, -1.0, 1.0]);
    }
    if coupling.normal {
        rows.push([0.0, 0.0, -1.0, 1.0, 0.0, 0.0]);
        rows.push([-1.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
    }
    for &g in restrained {
        let (node, layer, dof) = describe(g);
        let x = nodes[node];
        let mut r = [0.0; 6];
        match (layer, dof) {
            (LayerName::Steel, DofName::U) => (r[4], r[0]) = (1.0, h_a / l),
            (LayerName::Steel, DofName::V) => (r[2], r[0]) = (1.0, x / l),
            (LayerName::Steel, DofName::Theta) => r[0] = 1.0,
            (LayerName::Concrete, DofName::U) => (r[5], r[1]) = (1.0, -h_b / l),
            (LayerName::Concrete, DofName::V) => (r[3], r[1]) = (1.0, x / l),
            (LayerName::Concrete, DofName::Theta) => r[1] = 1.0,
        }
        rows.push(r);
    }
    let basis = null_space(rows);
    if basis.is_empty() {
        return None;
    }
    let words: Vec<String> = basis.iter().map(|z| describe_motion(z, coupling, l)).collect();
    Some(words.join("; "))
}

/// Null space of the row set by reduced row echelon form with partial pivoting.
fn null_space(mut rows: Vec<[f64; 6]>) -> Vec<[f64; 6]> {
    let mut pivots: Vec<usize> = Vec::new();
    let mut r = 0;
    for col in 0..6 {
        let best = (r..rows.len()).max_by(|&a, &b| rows[a][col].abs().total_cmp(&rows[b][col].abs()));
        let Some(p) = best else { break };
        if rows[p][col].abs() <= RANK_TOL {
            continue;
        }
        rows.swap(r, p);
        let piv = rows[r][col];
        rows[r].iter_mut().for_each(|v| *v /= piv);
        for i in 0..rows.len() {
            if i != r {
                let factor = rows[i][col];
                if factor != 0.0 {
                    let pr = rows[r];
                    rows[i].iter_mut().zip(pr).for_each(|(v, pv)| *v -= factor * pv);
                }
            }
        }
        pivots.push(col);
        r += 1;
    }
    (0..6)
        .filter(|c| !pivots.contains(c))
        .map(|free| {
            let mut z = [0.0; 6];
            z[free] = 1.0;
            for (k, &pc) in pivots.iter().enumerate() {
                z[pc] = -rows[k][free];
            }
            z
        })
        .collect()
}

fn describe_motion(z: &[f64; 6], coupling: Coupling, l: f64) -> String {
    let small = |v: f64| v.abs() <= 1e-9;
    let steel = !(small(z[0]) && small(z[2]) && small(z[4]));
    let slab = !(small(z[1]) && small(z[3]) && small(z[5]));
    let subject = match (steel, slab) {
        (true, true) => "the beam",
        (true, false) => "the steel layer",
        _ => "the concrete slab",
    };
    let (w, ty) = if steel { (z[0], z[2]) } else { (z[1], z[3]) };
    let mut text = if !small(w) {
        let x0 = -ty / w * l + 0.0; // + 0.0 turns −0 into 0
        format!("{subject} can rotate rigidly about x = {x0:.1} mm: restrain v at a second point")
    } else if !small(ty) {
        format!("{subject} can move vertically: add a support restraining v")
    } else {
        format!("{subject} can move horizontally: add a support restraining u")
    };
    if steel != slab {
        let layer = if steel { "steel" } else { "concrete" };
        if !small(w) || !small(ty) {
            if !coupling.normal {
                text.push_str(&format!(
                    " on the {layer} (the layers are not tied vertically: connection.uplift.k = 0)"
                ));
            }
        } else if !coupling.shear {
            text.push_str(&format!(
                " on the {layer} (the layers are not tied in shear: connection.shear.k = 0)"
            ));
        }
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::dofs::index;

    const BOTH: Coupling = Coupling {
        shear: true,
        normal: true,
    };

    fn dofs(list: &[(usize, LayerName, DofName)]) -> Vec<usize> {
        list.iter().map(|&(n, l, d)| index(n, l, d)).collect()
    }

    #[test]
    fn pin_and_roller_on_steel_is_stable() {
        let r = dofs(&[
            (0, LayerName::Steel, DofName::U),
            (0, LayerName::Steel, DofName::V),
            (1, LayerName::Steel, DofName::V),
        ]);
        assert_eq!(find(&r, &[0.0, 5000.0], 200.0, 50.0, BOTH, 5000.0), None);
    }

    #[test]
    fn two_rollers_leave_horizontal_motion() {
        let r = dofs(&[(0, LayerName::Steel, DofName::V), (1, LayerName::Steel, DofName::V)]);
        let m = find(&r, &[0.0, 5000.0], 200.0, 50.0, BOTH, 5000.0).unwrap_or_default();
        assert!(
            m.contains("the beam can move horizontally: add a support restraining u"),
            "{m}"
        );
    }

    #[test]
    fn no_shear_connection_leaves_steel_sliding() {
        let r = dofs(&[
            (0, LayerName::Concrete, DofName::U),
            (0, LayerName::Steel, DofName::V),
            (1, LayerName::Steel, DofName::V),
        ]);
        let c = Coupling {
            shear: false,
            normal: true,
        };
        let m = find(&r, &[0.0, 5000.0], 200.0, 50.0, c, 5000.0).unwrap_or_default();
        assert!(
            m.starts_with("the steel layer can move horizontally: add a support restraining u"),
            "{m}"
        );
    }

    #[test]
    fn single_pin_lets_the_beam_rotate_about_it() {
        let r = dofs(&[(0, LayerName::Steel, DofName::U), (0, LayerName::Steel, DofName::V)]);
        let m = find(&r, &[1000.0, 5000.0], 200.0, 50.0, BOTH, 5000.0).unwrap_or_default();
        assert!(m.contains("rotate rigidly about x = 1000.0 mm"), "{m}");
    }

    #[test]
    fn cantilever_clamped_steel_is_stable() {
        let r = dofs(&[
            (0, LayerName::Steel, DofName::U),
            (0, LayerName::Steel, DofName::V),
            (0, LayerName::Steel, DofName::Theta),
        ]);
        assert_eq!(find(&r, &[0.0, 5000.0], 200.0, 50.0, BOTH, 5000.0), None);
    }
}
