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

/// Composite cantilever at large rotation (co-rotational, theory.md §2.5 test 6 geometry):
/// L = 20 m, k_s = 1e5 N/mm², tension-only studs k_v = 1e3 N/mm², contact where closed,
/// both layers clamped, fixed-direction tip load `p_slab` on the slab and `p_steel` on the steel.
fn contact_cantilever(p_slab: f64, p_steel: f64, kv: f64, contact: Option<&str>, n: usize) -> slipbeam_core::Results {
    let contact = contact.map_or(String::new(), |pts| format!("[contact]\npoints = \"{pts}\"\n"));
    run_toml(&cantilever_toml(1e5, kv, p_slab, p_steel, n, 20, &contact))
}

/// Contact at large rotation (tip rotation 0.78 rad, PL²/EI∞ = 2):
/// - at the contact points (nodes) the penetration stays ≤ 1e-3 mm in every step, with few
///   Uzawa updates (the gap is measured on the section normal, theory.md §2.6);
/// - load through the elastic centroid: the tip follows the inextensible elastica
///   (u/L = 0.16064, v/L = 0.49346, θ = 0.78175, RK4 shooting, independent of this code) within
///   0.5 %, and the layers are closed everywhere, so the run equals the bilateral stiff-spring
///   model (k_v = 1e6, no contact) to 1e-3;
/// - load on the slab: the same bilateral agreement.
/// - Between the nodes the cubic Hermite slab axis of the shallow local element deviates from the
///   parallel curve at distance d by d κ² L_e²/8 (the local element uses θ_b as dv_b/dX while the
///   slab axis is shortened by d κ); the sampled penetration is checked against that hand value
///   for 20, 40 and 80 elements (it falls with L_e²; 5 % from 40 elements, 30 % at 20 where κ at
///   the Lobatto points is a coarse estimate).
#[test]
fn contact_at_large_rotation() {
    let b = newmark_beam(1e5);
    let len = 20000.0;
    let p = 2.0 * b.ei_inf() / (len * len);
    let yc = b.ea_b * 250.0 / (b.ea_a + b.ea_b);
    for (name, ps, pa) in [("centroid", p * yc / 250.0, p * (1.0 - yc / 250.0)), ("slab", p, 0.0)] {
        for n in [20, 40, 80] {
            let r = contact_cantilever(ps, pa, 1e3, Some("nodes"), n);
            for s in &r.steps {
                let at_nodes = s.contact.iter().map(|c| -c.gap).fold(0.0, f64::max);
                assert!(
                    at_nodes <= 1e-3,
                    "{name}, {n} elements: penetration {at_nodes} at a node"
                );
            }
            let updates: usize = r.steps.iter().map(|s| s.newton.uzawa).sum();
            assert!(updates <= 2 * r.steps.len(), "{updates} Uzawa updates");
            let s = r.steps.last().expect("step");
            let kappa = s.points.iter().map(|p| p.state.strain[1].abs()).fold(0.0, f64::max);
            let le = len / n as f64;
            let hand = 250.0 * kappa * kappa * le * le / 8.0;
            println!(
                "{name}, {n} elements: sampled penetration between nodes {:.3e} mm, d κ² L_e²/8 = {hand:.3e} mm, {updates} Uzawa updates",
                s.max_penetration
            );
            let tol = if n >= 40 { 0.05 } else { 0.3 }; // κ at the Lobatto points is coarse at 20
            assert!(
                rel(s.max_penetration, hand) < tol,
                "between nodes: {} vs {hand}",
                s.max_penetration
            );
        }
        let r = contact_cantilever(ps, pa, 1e3, Some("nodes"), 40);
        let s = r.steps.last().expect("step");
        let tip = s.nodes.last().copied().expect("tip");
        let bil = contact_cantilever(ps, pa, 1e6, None, 40);
        let tb = bil.steps.last().expect("step").nodes.last().copied().expect("tip");
        let closed = s.contact.iter().filter(|c| c.force > 0.0).count();
        println!(
            "{name}: tip v {:.2} mm, bilateral {:.2} mm; closed {closed}/{}",
            tip.v_a,
            tb.v_a,
            s.contact.len()
        );
        assert!(rel(tip.v_a, tb.v_a) < 1e-3 && rel(tip.theta_a, tb.theta_a) < 1e-3);
        if name == "centroid" {
            assert_eq!(closed, s.contact.len(), "closed everywhere");
            let (u, v, th) = (
                tip.u_a - yc * tip.theta_a.sin(),
                tip.v_a + yc * (tip.theta_a.cos() - 1.0),
                tip.theta_a,
            );
            println!("tip: u/L {:.5}, v/L {:.5}, θ {:.5}", -u / len, -v / len, -th);
            assert!(rel(-u / len, 0.16064) < 5e-3 && rel(-v / len, 0.49346) < 5e-3 && rel(-th, 0.78175) < 5e-3);
        }
    }
}
