//! Detection of rigid-body mechanisms before solving, reported in words.
//!
//! Without supports the two-layer beam moves rigidly in at most six ways, each layer translating
//! (T_x, T_y) and rotating (ω) about a point of the interface line at x = 0:
//!
//! steel: u_a = T_xa + ω_a h_a, v_a = T_ya + ω_a x, θ_a = ω_a;
//! slab:  u_b = T_xb − ω_b h_b, v_b = T_yb + ω_b x, θ_b = ω_b.
//!
//! These give slip s = T_xb − T_xa and gap g(x) = (T_yb − T_ya) + (ω_b − ω_a) x, so a shear
//! stiffness ties T_xa = T_xb and an uplift stiffness acting along the beam (smeared, or discrete
//! rows at two or more positions) ties T_ya = T_yb, ω_a = ω_b. A single discrete row at x_r only
//! ties g(x_r) = 0: the layers can still rotate relative to each other about that row. Each
//! restrained DOF adds one linear condition on z = [T_xa, T_ya, ω_a, T_xb, T_yb, ω_b]; the model
//! is a mechanism exactly when these conditions leave a non-zero z (the element is free of
//! spurious zero-energy modes: EA, EI > 0 in both layers).

use super::dofs::describe;
use crate::element::shape::{DofName, LayerName};

/// Relative tolerance of the rank test.
const RANK_TOL: f64 = 1e-9;

/// What couples the two layers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coupling {
    /// Some shear stiffness acts (k_s > 0).
    pub shear: bool,
    /// Where a normal stiffness (k_v > 0) ties the gap.
    pub normal: NormalTie,
    /// Number of discrete connector rows; `None` for a smeared connection. Only used to say why
    /// a tie is missing.
    pub rows: Option<usize>,
}

/// Where the uplift stiffness ties the gap g(x) = (T_yb − T_ya) + (ω_b − ω_a) x to zero.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NormalTie {
    /// Nowhere (k_v = 0, or no connector row).
    None,
    /// At a single discrete row x_r [mm]: one condition, the relative rotation about x_r is free.
    OneRow(f64),
    /// Along the beam (smeared, or rows at two or more positions): g ≡ 0, two conditions.
    Everywhere,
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
    match coupling.normal {
        NormalTie::Everywhere => {
            rows.push([0.0, 0.0, -1.0, 1.0, 0.0, 0.0]);
            rows.push([-1.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
        }
        // g(x_r) = (T_yb − T_ya) + (ω_b − ω_a) x_r = 0
        NormalTie::OneRow(x) => rows.push([-x / l, x / l, -1.0, 1.0, 0.0, 0.0]),
        NormalTie::None => {}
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

/// Null space of the row set by reduced row echelon form with partial pivoting. Each row is first
/// scaled to a largest entry of 1, so that the rank tolerance is relative to the row (a lever arm
/// h/L ≫ 1 in a row must not hide its other entry).
fn null_space(mut rows: Vec<[f64; 6]>) -> Vec<[f64; 6]> {
    for r in rows.iter_mut() {
        let m = r.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        if m > 0.0 {
            r.iter_mut().for_each(|v| *v /= m);
        }
    }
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
    let (layer, other) = if steel {
        ("steel", "slab")
    } else {
        ("concrete", "steel")
    };
    if steel != slab && !small(w) {
        if let NormalTie::OneRow(xr) = coupling.normal {
            // one layer turns about the only row that ties it to the other: x0 = x_r
            let x0 = -ty / w * l + 0.0; // + 0.0 turns −0 into 0
            return format!(
                "{subject} can rotate rigidly about x = {x0:.1} mm: it is tied to the {other} at only one \
                 connector row (x = {xr:.1} mm) and can rotate about that row; add a second row \
                 (connection.studs) or a support restraining v on the {layer}"
            );
        }
    }
    let mut text = if !small(w) {
        let x0 = -ty / w * l + 0.0; // + 0.0 turns −0 into 0
        format!("{subject} can rotate rigidly about x = {x0:.1} mm: restrain v at a second point")
    } else if !small(ty) {
        format!("{subject} can move vertically: add a support restraining v")
    } else {
        format!("{subject} can move horizontally: add a support restraining u")
    };
    if steel != slab {
        let no_rows = coupling.rows == Some(0);
        if !small(w) || !small(ty) {
            if coupling.normal == NormalTie::None {
                let why = if no_rows {
                    "the layers are not tied vertically: no connector row lies on the beam (connection.studs)"
                } else {
                    "the layers are not tied vertically: connection.uplift.k = 0"
                };
                text.push_str(&format!(" on the {layer} ({why})"));
            }
        } else if !coupling.shear {
            let why = if no_rows {
                "the layers are not tied in shear: no connector row lies on the beam (connection.studs)"
            } else {
                "the layers are not tied in shear: connection.shear.k = 0"
            };
            text.push_str(&format!(" on the {layer} ({why})"));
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
        normal: NormalTie::Everywhere,
        rows: None,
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
        let c = Coupling { shear: false, ..BOTH };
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

    /// One discrete row at x_r = 2500 mm ties only g(x_r): with the steel simply supported the
    /// slab turns about the row (ω_b free, T_yb = −ω_b x_r), and the message says so.
    #[test]
    fn single_row_lets_the_slab_rotate_about_it() {
        let r = dofs(&[
            (0, LayerName::Steel, DofName::U),
            (0, LayerName::Steel, DofName::V),
            (1, LayerName::Steel, DofName::V),
        ]);
        let one = Coupling {
            normal: NormalTie::OneRow(2500.0),
            rows: Some(1),
            ..BOTH
        };
        let m = find(&r, &[0.0, 5000.0], 200.0, 50.0, one, 5000.0).unwrap_or_default();
        assert_eq!(
            m,
            "the concrete slab can rotate rigidly about x = 2500.0 mm: it is tied to the steel at only one \
             connector row (x = 2500.0 mm) and can rotate about that row; add a second row \
             (connection.studs) or a support restraining v on the concrete"
        );
        // a roller on the slab away from the row restrains that rotation
        let mut r2 = r.clone();
        r2.push(index(1, LayerName::Concrete, DofName::V));
        assert_eq!(find(&r2, &[0.0, 5000.0], 200.0, 50.0, one, 5000.0), None);
    }

    /// Lever arms at the ends of the supported range (h = 1e7 mm on a 1 mm beam, h/L = 1e7): no
    /// false mechanism, and a real one is still found.
    #[test]
    fn long_lever_arms_keep_the_rank() {
        let pin_roller = dofs(&[
            (0, LayerName::Steel, DofName::U),
            (0, LayerName::Steel, DofName::V),
            (1, LayerName::Steel, DofName::V),
        ]);
        for (h, length) in [(1e7, 1.0), (1e7, 1e7), (0.0, 1e-3), (200.0, 1e7)] {
            let nodes = [0.0, length];
            assert_eq!(
                find(&pin_roller, &nodes, h, h, BOTH, length),
                None,
                "h = {h}, L = {length}"
            );
            let rollers = dofs(&[(0, LayerName::Steel, DofName::V), (1, LayerName::Steel, DofName::V)]);
            let m = find(&rollers, &nodes, h, h, BOTH, length).unwrap_or_default();
            assert!(
                m.contains("the beam can move horizontally"),
                "h = {h}, L = {length}: {m}"
            );
        }
    }
}
