//! *fib* Model Code 2010 formulas of the time-dependent concrete: the creep coefficient of
//! §5.1.9.4.3 (basic and drying creep) and the shrinkage of §5.1.9.4.4 (basic and drying
//! shrinkage). The strength development (§5.1.9.1) and the adjusted age at loading are those of
//! `ec2.rs` with the s of MC2010 ([`CementClass::mc2010_s`]). Units and conventions those of the
//! parent module.

use super::ec2::adjusted_loading_age;
use super::CementClass;

/// The factors of MC2010 §5.1.9.4.3 for one load: φ(t, t₀) = φ_bc(t, t₀) + φ_dc(t, t₀).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Mc2010CreepFactors {
    /// The age at loading adjusted for the cement [days] (as (B.9) of EN 1992-1-1).
    pub t0_adj: f64,
    /// β_bc(f_cm) = 1.8/f_cm^0.7.
    pub beta_bc_fcm: f64,
    /// β_bc(t, t₀) = ln[(30/t₀,adj + 0.035)² (t − t₀) + 1].
    pub beta_bc_t: f64,
    /// Basic creep φ_bc = β_bc(f_cm) β_bc(t, t₀).
    pub phi_bc: f64,
    /// β_dc(f_cm) = 412/f_cm^1.4.
    pub beta_dc_fcm: f64,
    /// β(RH) = (1 − RH/100)/∛(0.1 h/100).
    pub beta_rh: f64,
    /// β_dc(t₀) = 1/(0.1 + t₀,adj^0.2).
    pub beta_dc_t0: f64,
    /// β_h = 1.5 h + 250 α_fcm ≤ 1500 α_fcm [days], α_fcm = (35/f_cm)^0.5.
    pub beta_h: f64,
    /// γ(t₀) = 1/(2.3 + 3.5/√t₀,adj).
    pub gamma_t0: f64,
    /// β_dc(t, t₀) = [(t − t₀)/(β_h + t − t₀)]^γ(t₀).
    pub beta_dc_t: f64,
    /// Drying creep φ_dc = β_dc(f_cm) β(RH) β_dc(t₀) β_dc(t, t₀).
    pub phi_dc: f64,
    /// φ(t, t₀) = φ_bc + φ_dc.
    pub phi: f64,
}

/// MC2010 §5.1.9.4.3: the creep coefficient φ(t, t₀) = φ_bc + φ_dc with its factors (linear
/// creep, |σ_c| ≤ 0.4 f_cm(t₀); the arguments as in
/// [`ec2_creep_factors`](super::ec2_creep_factors), h the notional size 2A_c/u [mm]).
pub fn mc2010_creep_factors(
    f_cm: f64,
    rh: f64,
    h: f64,
    cement: CementClass,
    t: f64,
    t0: f64,
    t0_t: f64,
) -> Mc2010CreepFactors {
    let t0_adj = adjusted_loading_age(t0_t, cement);
    let d = (t - t0).max(0.0);
    let beta_bc_fcm = 1.8 / f_cm.powf(0.7);
    let beta_bc_t = ((30.0 / t0_adj + 0.035).powi(2) * d + 1.0).ln();
    let beta_dc_fcm = 412.0 / f_cm.powf(1.4);
    let beta_rh = (1.0 - rh / 100.0) / (0.1 * h / 100.0).cbrt();
    let beta_dc_t0 = 1.0 / (0.1 + t0_adj.powf(0.2));
    let alpha_fcm = (35.0 / f_cm).sqrt();
    let beta_h = (1.5 * h + 250.0 * alpha_fcm).min(1500.0 * alpha_fcm);
    let gamma_t0 = 1.0 / (2.3 + 3.5 / t0_adj.sqrt());
    let beta_dc_t = (d / (beta_h + d)).powf(gamma_t0);
    let phi_bc = beta_bc_fcm * beta_bc_t;
    let phi_dc = beta_dc_fcm * beta_rh * beta_dc_t0 * beta_dc_t;
    Mc2010CreepFactors {
        t0_adj,
        beta_bc_fcm,
        beta_bc_t,
        phi_bc,
        beta_dc_fcm,
        beta_rh,
        beta_dc_t0,
        beta_h,
        gamma_t0,
        beta_dc_t,
        phi_dc,
        phi: phi_bc + phi_dc,
    }
}

/// The terms of the MC2010 shrinkage, signed as MC2010 signs them (negative for a shortening).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Mc2010ShrinkageFactors {
    /// ε_cbs0 = −α_bs [0.1 f_cm/(6 + 0.1 f_cm)]^2.5 10⁻⁶ (basic shrinkage, notional).
    pub eps_cbs0: f64,
    /// β_bs(t) = 1 − exp(−0.2 √t).
    pub beta_bs: f64,
    /// Basic shrinkage ε_cbs(t) = ε_cbs0 β_bs(t).
    pub eps_cbs: f64,
    /// ε_cds0 = [(220 + 110 α_ds1) exp(−α_ds2 f_cm)] 10⁻⁶ (drying shrinkage, notional).
    pub eps_cds0: f64,
    /// β_s1 = (35/f_cm)^0.1 ≤ 1.
    pub beta_s1: f64,
    /// β_RH = −1.55 [1 − (RH/100)³] for RH < 99 β_s1, +0.25 (swelling) from 99 β_s1 on.
    pub beta_rh: f64,
    /// β_ds(t − t_s) = [(t − t_s)/(0.035 h² + (t − t_s))]^0.5, 0 before drying starts.
    pub beta_ds: f64,
    /// Drying shrinkage ε_cds(t, t_s) = ε_cds0 β_RH β_ds.
    pub eps_cds: f64,
    /// Total ε_cs = ε_cbs + ε_cds.
    pub eps_cs: f64,
}

/// MC2010 §5.1.9.4.4: the shrinkage at the age `t` [days] of a concrete drying from `t_s`
/// [days] (arguments as in [`ec2_shrinkage_factors`](super::ec2_shrinkage_factors); MC2010 gives
/// β_RH for 40 % ≤ RH).
pub fn mc2010_shrinkage_factors(
    f_cm: f64,
    rh: f64,
    h: f64,
    cement: CementClass,
    t: f64,
    t_s: f64,
) -> Mc2010ShrinkageFactors {
    let (alpha_bs, alpha_ds1, alpha_ds2) = cement.mc2010_alpha_shrinkage();
    let eps_cbs0 = -alpha_bs * (0.1 * f_cm / (6.0 + 0.1 * f_cm)).powf(2.5) * 1e-6;
    let beta_bs = 1.0 - (-0.2 * t.max(0.0).sqrt()).exp();
    let eps_cds0 = (220.0 + 110.0 * alpha_ds1) * (-alpha_ds2 * f_cm).exp() * 1e-6;
    let beta_s1 = (35.0 / f_cm).powf(0.1).min(1.0);
    let beta_rh = if rh >= 99.0 * beta_s1 {
        0.25
    } else {
        -1.55 * (1.0 - (rh / 100.0).powi(3))
    };
    let d = (t - t_s).max(0.0);
    let beta_ds = (d / (0.035 * h * h + d)).sqrt();
    let eps_cbs = eps_cbs0 * beta_bs;
    let eps_cds = eps_cds0 * beta_rh * beta_ds;
    Mc2010ShrinkageFactors {
        eps_cbs0,
        beta_bs,
        eps_cbs,
        eps_cds0,
        beta_s1,
        beta_rh,
        beta_ds,
        eps_cds,
        eps_cs: eps_cbs + eps_cds,
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{close, mc2010};
    use super::*;

    /// MC2010 §5.1.9.4.3 factor by factor against the tests of fib-international/structuralcodes
    /// (`tests/test_mc2010/test_mc2010_creep_and_shrinkage.py`, 6 digits): f_cm = 28, 40, 60;
    /// RH = 40 %, 90 %, h = 150 mm; t₀ = 7 d at a temperature-adjusted age t₀,T = 6.98687 d
    /// (class N, α = 0), t = 14 and 100 d.
    #[test]
    fn mc2010_creep_against_structuralcodes() {
        let n = CementClass::N;
        for (fcm, bbc, bdc, alpha_fcm) in [
            (28.0, 0.174687, 3.88040, 1.118034),
            (40.0, 0.136091, 2.35512, 0.935414),
            (60.0, 0.102463, 1.33501, 0.763763),
        ] {
            let f = mc2010_creep_factors(fcm, 40.0, 150.0, n, 14.0, 7.0, 6.98687);
            assert!(close(f.beta_bc_fcm, bbc, 1e-5), "{fcm}: {}", f.beta_bc_fcm);
            assert!(close(f.beta_dc_fcm, bdc, 1e-5), "{fcm}: {}", f.beta_dc_fcm);
            assert!(
                close(f.beta_h, 1.5 * 150.0 + 250.0 * alpha_fcm, 1e-5),
                "{fcm}: {}",
                f.beta_h
            );
        }
        let f = mc2010_creep_factors(28.0, 40.0, 150.0, n, 14.0, 7.0, 6.98687);
        for (m, r) in [
            (f.beta_rh, 1.129243),
            (f.beta_dc_t0, 0.634832),
            (f.gamma_t0, 0.275929),
            (f.beta_h, 504.5085),
            (f.beta_bc_t, 4.88407),
            (f.beta_dc_t, 0.30601),
            (f.phi_bc, 0.853184),
            (f.phi_dc, 0.85125),
            (f.phi, 1.70443),
        ] {
            assert!(close(m, r, 2e-5), "{m} vs {r}");
        }
        assert!(close(
            mc2010_creep_factors(28.0, 90.0, 150.0, n, 14.0, 7.0, 7.0).beta_rh,
            0.188207,
            1e-5
        ));
        // β_h capped at 1500 α_fcm for h = 1500 mm
        assert!(close(
            mc2010_creep_factors(28.0, 40.0, 1500.0, n, 14.0, 7.0, 7.0).beta_h,
            1677.051,
            1e-6
        ));
        let late = mc2010_creep_factors(28.0, 40.0, 150.0, n, 100.0, 7.0, 6.98687);
        assert!(close(late.beta_bc_t, 7.46374, 1e-5), "{}", late.beta_bc_t);
        let r = mc2010_creep_factors(40.0, 40.0, 150.0, CementClass::R, 100.0, 7.0, 7.0);
        assert!(close(r.t0_adj, 12.10932, 1e-5));
    }

    /// MC2010 by hand, temperature-free: f_cm = 38 MPa, RH = 50 %, h = 150 mm, class N,
    /// t₀ = 28 d, t = 10 000 d: β_bc(f_cm) = 1.8/38^0.7 = 0.1410665,
    /// β_bc(t, t₀) = ln[(30/28 + 0.035)² 9972 + 1] = 9.409893, φ_bc = 1.327421;
    /// β_dc(f_cm) = 412/38^1.4 = 2.530464, β(RH) = 0.5/∛0.15 = 0.941036,
    /// β_dc(t₀) = 1/(0.1 + 28^0.2) = 0.4884495, β_h = 225 + 250 (35/38)^½ = 464.9287,
    /// γ = 1/(2.3 + 3.5/√28) = 0.3376738, β_dc(t, t₀) = 0.9847303, φ_dc = 1.145364; φ = 2.472785.
    #[test]
    fn mc2010_creep_by_hand() {
        let m = mc2010(38.0, CementClass::N, 50.0);
        let f = mc2010_creep_factors(38.0, 50.0, 150.0, CementClass::N, 10_000.0, 28.0, 28.0);
        for (v, r) in [
            (f.beta_bc_fcm, 0.1410665),
            (f.beta_bc_t, 9.409893),
            (f.phi_bc, 1.327421),
            (f.beta_dc_fcm, 2.530464),
            (f.beta_rh, 0.941036),
            (f.beta_dc_t0, 0.4884495),
            (f.beta_h, 464.9287),
            (f.gamma_t0, 0.3376738),
            (f.beta_dc_t, 0.9847303),
            (f.phi_dc, 1.145364),
            (f.phi, 2.472785),
        ] {
            assert!(close(v, r, 1e-6), "{v} vs {r}");
        }
        assert!(close(m.creep_coefficient(10_000.0, 28.0), 2.472785, 1e-6));
        assert!(close(m.compliance(10_000.0, 28.0), (1.0 + 2.472785) / 33_550.55, 1e-6));
    }

    /// (f) MC2010 shrinkage: the factors against fib-international/structuralcodes (6 digits:
    /// ε_cds0(28) = 382.190, 471.651, 628.868·10⁻⁶ for S, N, R and 321.256·10⁻⁶ at f_cm = 60, N;
    /// ε_cbs0(28) = −45.6855, −39.97481, −34.26412·10⁻⁶; β_ds(10 − 1, h = 150) = 0.106299;
    /// β_bs(10) = 0.468714; β_RH(50 %) = −1.35625; β_s1(40) = 0.98674), a case by hand
    /// (f_cm = 38, N, RH = 50 %, h = 150 mm, t_s = 7 d: ε_cs(100) = −241.0518·10⁻⁶,
    /// ε_cs(10 000) = −611.7657·10⁻⁶) and the final value ε_cbs0 + ε_cds0 β_RH.
    #[test]
    fn mc2010_shrinkage() {
        for (fcm, cement, cds0) in [
            (28.0, CementClass::S, 382.190e-6),
            (28.0, CementClass::N, 471.651e-6),
            (28.0, CementClass::R, 628.868e-6),
            (60.0, CementClass::N, 321.256e-6),
        ] {
            let f = mc2010_shrinkage_factors(fcm, 50.0, 150.0, cement, 10.0, 1.0);
            assert!(close(f.eps_cds0, cds0, 1e-5), "{fcm} {cement:?}: {}", f.eps_cds0);
        }
        for (cement, cbs0) in [
            (CementClass::S, -45.6855e-6),
            (CementClass::N, -39.97481e-6),
            (CementClass::R, -34.26412e-6),
        ] {
            let f = mc2010_shrinkage_factors(28.0, 50.0, 150.0, cement, 10.0, 1.0);
            assert!(close(f.eps_cbs0, cbs0, 1e-5), "{cement:?}: {}", f.eps_cbs0);
        }
        let f = mc2010_shrinkage_factors(28.0, 50.0, 150.0, CementClass::S, 10.0, 1.0);
        assert!(close(f.beta_ds, 0.106299, 1e-5) && close(f.beta_bs, 0.468714, 1e-5));
        assert!(close(f.beta_rh, -1.35625, 1e-12) && f.beta_s1 == 1.0);
        assert!(close(
            mc2010_shrinkage_factors(40.0, 50.0, 150.0, CementClass::N, 10.0, 1.0).beta_s1,
            0.98674,
            1e-5
        ));
        // swelling above 99 β_s1
        assert_eq!(
            mc2010_shrinkage_factors(28.0, 99.5, 150.0, CementClass::N, 10.0, 1.0).beta_rh,
            0.25
        );
        let m = mc2010(38.0, CementClass::N, 50.0);
        assert!(close(m.shrinkage(100.0), -241.0518e-6, 1e-6));
        assert!(close(m.shrinkage(10_000.0), -611.7657e-6, 1e-6));
        let f = mc2010_shrinkage_factors(38.0, 50.0, 150.0, CementClass::N, 1e12, 7.0);
        assert!(close(m.shrinkage(1e12), f.eps_cbs0 + f.eps_cds0 * f.beta_rh, 1e-6));
        assert!(close(
            f.eps_cbs0 + f.eps_cds0 * f.beta_rh,
            -(65.5378e-6 + 418.3171e-6 * 1.35625),
            1e-6
        ));
    }
}
