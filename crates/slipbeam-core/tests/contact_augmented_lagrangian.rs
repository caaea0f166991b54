//! Goal: non-penetration by augmented Lagrangian with Uzawa updates (theory.md §6).
//! Model: the Newmark beam (theory.md §8.4), 16 quadratic-u elements, k_s = 100 N/mm², studs
//! tension-only k_v = 50 N/mm², P = 100 kN at mid-span on the slab, node-to-node contact.
//! References: the Signorini conditions (penetration ≤ tolerance, contact force ≥ 0, zero where
//! open); vertical equilibrium of the slab (hand: P = Σ contact force − ∫V dx); the prototype of
//! theory.md §6.4 (Uzawa updates 13 / 3 / 2 / 1 for p = 1e3 … 1e6, displacements independent of p,
//! ≈ 102 kN through contact).

mod common;
use common::*;

fn contact_model(p: f64, tolerance: f64) -> String {
    newmark_toml(100.0, 50.0, 16, "quadratic", "gauss_lobatto", 5, Load::Point(100e3))
        + &format!("\n[contact]\npenalty = {p}\ntolerance = {tolerance}\nmax_updates = 60\n")
}

#[test]
fn penetration_within_tolerance_and_displacements_independent_of_p() {
    let mut reference: Option<Vec<f64>> = None;
    let mut updates = Vec::new();
    for p in [1e3, 1e4, 1e5, 1e6] {
        let r = run_toml(&contact_model(p, 1e-7));
        let s = r.steps.last().expect("step");
        assert!(
            s.max_penetration <= 1e-7 * 1.0001 + 1e-12,
            "p = {p}: penetration {}",
            s.max_penetration
        );
        let v: Vec<f64> = s.nodes.iter().map(|n| n.v_a).collect();
        if let Some(v0) = &reference {
            let vmax = v0.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            let dmax = v.iter().zip(v0).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(dmax <= 1e-6 * vmax, "p = {p}: displacements differ by {dmax}");
        } else {
            reference = Some(v);
        }
        // slab equilibrium: the load goes through contact and studs, P = Σ w λ_N − ∫ V dx
        let contact: f64 = s.contact.iter().map(|c| c.force * c.weight).sum();
        let tension: f64 = integrate_v(&r);
        println!(
            "p = {p:e}: Uzawa updates {}, w(L/2) = {:.5} mm, contact {:.1} kN, stud tension {:.2} kN",
            s.newton.uzawa,
            deflection_at(&r, L / 2.0),
            contact / 1e3,
            tension / 1e3
        );
        assert!(
            ((contact - tension) / 100e3 - 1.0).abs() < 1e-6,
            "slab equilibrium: {contact} − {tension}"
        );
        updates.push(s.newton.uzawa);
    }
    assert!(
        updates.windows(2).all(|w| w[1] <= w[0]) && updates[0] > updates[3],
        "{updates:?}"
    );
}

/// ∫ V dx over the beam from the integration points (smeared studs).
fn integrate_v(r: &slipbeam_core::Results) -> f64 {
    let s = r.steps.last().expect("step");
    let n = s.points.len() / 16;
    let w = slipbeam_core::element::quadrature::Quadrature::new(slipbeam_core::spec::QuadratureRule::GaussLobatto, n);
    s.points
        .iter()
        .enumerate()
        .map(|(i, p)| p.state.force[5] * w.weight[i % n] * (L / 16.0))
        .sum()
}

/// Both mechanisms in one run: under the load the layers are closed (contact force > 0, gap ≈ 0,
/// no stud tension), near the supports the slab lifts off (gap > 0, studs in tension, no contact).
#[test]
fn open_and_closed_zones() {
    let r = run_toml(&contact_model(1e4, 1e-3));
    let s = r.steps.last().expect("step");
    for c in &s.contact {
        assert!(c.force >= 0.0);
        assert!(
            c.force == 0.0 || c.gap.abs() <= 1e-3,
            "closed point with a gap {}",
            c.gap
        );
    }
    let closed: Vec<f64> = s.contact.iter().filter(|c| c.force > 0.0).map(|c| c.x).collect();
    let open: Vec<f64> = s
        .contact
        .iter()
        .filter(|c| c.force == 0.0 && c.gap > 0.0)
        .map(|c| c.x)
        .collect();
    println!("closed at {closed:?}\nopen at {open:?}");
    assert!(
        closed.iter().any(|&x| (x - L / 2.0).abs() < 1.0),
        "closed under the load"
    );
    assert!(
        open.iter().any(|&x| x < L / 8.0) && open.iter().any(|&x| x > 7.0 * L / 8.0),
        "open near the supports"
    );
    let v_open = s
        .points
        .iter()
        .filter(|p| p.state.x < L / 16.0)
        .map(|p| p.state.force[5])
        .fold(0.0, f64::max);
    assert!(v_open > 0.0, "studs in tension where open");
}
