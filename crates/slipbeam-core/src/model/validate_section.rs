//! Validation of layer sections and fibre materials.

use super::checker::Checker;
use super::limits::MIN_LENGTH;
use crate::section::builders::catalogue;
use crate::spec::{
    ConcreteEc2Spec, ElasticMaterialSpec, LayerSpec, MaterialSpec, MultilinearSpec, SectionSpec, SteelBilinearSpec,
    SteelTrilinearSpec,
};

/// Checks a layer at `path` (e.g. `layers.steel`).
pub(super) fn check_layer(c: &mut Checker, path: &str, layer: &LayerSpec) {
    match layer.h {
        Some(h) => {
            c.non_negative(&format!("{path}.h"), h, "[mm]");
            c.length(&format!("{path}.h"), h, 0.0);
        }
        None if matches!(layer.section, SectionSpec::Elastic(_) | SectionSpec::Fibres(_)) => c.push(
            format!("{path}.h"),
            "missing: the distance from the layer's reference axis to the interface [mm] is required for this section",
        ),
        None => {}
    }
    let p = format!("{path}.section");
    match &layer.section {
        SectionSpec::Elastic(s) => {
            c.positive(&format!("{p}.E"), s.e, "[MPa]");
            c.positive(&format!("{p}.A"), s.a, "[mm²]");
            c.positive(&format!("{p}.I"), s.i, "[mm⁴]");
        }
        SectionSpec::Rectangle(s) => {
            c.positive(&format!("{p}.width"), s.width, "[mm]");
            c.positive(&format!("{p}.depth"), s.depth, "[mm]");
            c.length(&format!("{p}.width"), s.width, MIN_LENGTH);
            c.length(&format!("{p}.depth"), s.depth, MIN_LENGTH);
            c.count(&format!("{p}.layers"), s.layers, 1, 1000);
            check_material(c, &format!("{p}.material"), &s.material);
            for (i, bar) in s.rebars.iter().enumerate() {
                let bp = format!("{p}.rebars[{i}]");
                c.positive(&format!("{bp}.area"), bar.area, "[mm²]");
                if !(bar.from_top > 0.0 && bar.from_top < s.depth) {
                    c.push(
                        format!("{bp}.from_top"),
                        format!(
                            "must lie inside the section (0 < from_top < depth = {} mm), got {}",
                            s.depth, bar.from_top
                        ),
                    );
                }
                check_material(c, &format!("{bp}.material"), &bar.material);
            }
        }
        SectionSpec::ISection(s) => {
            for (name, v) in [("h", s.h), ("b", s.b), ("tw", s.tw), ("tf", s.tf)] {
                c.positive(&format!("{p}.{name}"), v, "[mm]");
                c.length(&format!("{p}.{name}"), v, MIN_LENGTH);
            }
            c.non_negative(&format!("{p}.r"), s.r, "[mm]");
            c.length(&format!("{p}.r"), s.r, 0.0);
            if 2.0 * s.tf >= s.h {
                c.push(
                    format!("{p}.tf"),
                    format!("two flanges (2 × {}) must be thinner than h = {}", s.tf, s.h),
                );
            }
            if s.tw >= s.b {
                c.push(
                    format!("{p}.tw"),
                    format!("the web must be thinner than the flange width b = {}", s.b),
                );
            }
            if s.r > 0.0 && (2.0 * s.r > s.b - s.tw || 2.0 * (s.tf + s.r) > s.h) {
                c.push(
                    format!("{p}.r"),
                    format!("the root radius {} does not fit between web and flanges", s.r),
                );
            }
            c.count(&format!("{p}.flange_layers"), s.flange_layers, 1, 100);
            c.count(&format!("{p}.web_layers"), s.web_layers, 1, 500);
            check_material(c, &format!("{p}.material"), &s.material);
        }
        SectionSpec::Catalogue(s) => {
            if catalogue(&s.name).is_none() {
                c.push(
                    format!("{p}.name"),
                    format!(
                        "unknown section {:?}: expected IPE 80–600 or HEA/HEB/HEM 100–600, e.g. \"IPE400\"",
                        s.name
                    ),
                );
            }
            c.count(&format!("{p}.flange_layers"), s.flange_layers, 1, 100);
            c.count(&format!("{p}.web_layers"), s.web_layers, 1, 500);
            check_material(c, &format!("{p}.material"), &s.material);
        }
        SectionSpec::Fibres(s) => {
            if s.fibres.is_empty() {
                c.push(format!("{p}.fibres"), "must list at least one fibre");
            }
            for (i, f) in s.fibres.iter().enumerate() {
                c.finite(&format!("{p}.fibres[{i}].y"), f.y);
                c.coordinate(&format!("{p}.fibres[{i}].y"), f.y);
                c.positive(&format!("{p}.fibres[{i}].area"), f.area, "[mm²]");
                check_material(c, &format!("{p}.fibres[{i}].material"), &f.material);
            }
        }
    }
}

/// Checks a fibre material at `path` ([`MaterialSpec::check`]).
pub(super) fn check_material(c: &mut Checker, path: &str, m: &MaterialSpec) {
    m.check(c, path);
}

// The checks of the material specs, dispatched by `MaterialSpec::check` (a law whose module owns
// its spec checks it there). Each appends the problems of its fields at `path` to `c`.

impl ElasticMaterialSpec {
    /// E > 0.
    pub(crate) fn check(&self, c: &mut Checker, path: &str) {
        c.positive(&format!("{path}.E"), self.e, "[MPa]");
    }
}

impl SteelBilinearSpec {
    /// E, f_y > 0 and 0 ≤ E_h < E.
    pub(crate) fn check(&self, c: &mut Checker, path: &str) {
        let s = self;
        c.positive(&format!("{path}.E"), s.e, "[MPa]");
        c.positive(&format!("{path}.fy"), s.fy, "[MPa]");
        c.slope_below(&format!("{path}.Eh"), s.eh, s.e);
    }
}

impl SteelTrilinearSpec {
    /// E, f_y > 0, 0 ≤ E_sh < E, ε_sh > f_y/E, f_u ≥ f_y.
    pub(crate) fn check(&self, c: &mut Checker, path: &str) {
        let s = self;
        c.positive(&format!("{path}.E"), s.e, "[MPa]");
        c.positive(&format!("{path}.fy"), s.fy, "[MPa]");
        c.slope_below(&format!("{path}.Esh"), s.esh, s.e);
        if s.e > 0.0 && s.eps_sh.is_finite() && s.eps_sh <= s.fy / s.e {
            c.push(
                format!("{path}.eps_sh"),
                format!(
                    "must exceed the yield strain fy/E = {:.6}, got {}",
                    s.fy / s.e,
                    s.eps_sh
                ),
            );
        }
        if s.fu < s.fy || s.fu.is_nan() {
            c.push(
                format!("{path}.fu"),
                format!("must be ≥ fy = {} MPa, got {}", s.fy, s.fu),
            );
        }
    }
}

impl ConcreteEc2Spec {
    /// Each field in its range, then the EC2 curve of the resulting parameters (k > 1, positive
    /// up to ε_cu1 ≥ ε_c1).
    pub(crate) fn check(&self, c: &mut Checker, path: &str) {
        let s = self;
        c.positive(&format!("{path}.fcm"), s.fcm, "[MPa]");
        if s.fcm.is_finite() && s.fcm > 200.0 {
            c.push(
                format!("{path}.fcm"),
                format!("must be a mean strength in MPa (up to 200), got {} (in Pa?)", s.fcm),
            );
        }
        if let Some(v) = s.ecm {
            c.positive(&format!("{path}.Ecm"), v, "[MPa]");
        }
        if let Some(v) = s.fct {
            c.non_negative(&format!("{path}.fct"), v, "[MPa]");
        }
        if let Some(v) = s.eps_c1 {
            c.positive(&format!("{path}.eps_c1"), v, "(a strain magnitude)");
        }
        if let Some(v) = s.eps_cu1 {
            c.positive(&format!("{path}.eps_cu1"), v, "(a strain magnitude)");
        }
        if !(s.softening_factor > 1.0 && s.softening_factor.is_finite()) {
            c.push(
                format!("{path}.softening_factor"),
                format!("must be a number > 1, got {}", s.softening_factor),
            );
        }
        if !(0.0..1.0).contains(&s.residual) {
            c.push(
                format!("{path}.residual"),
                format!("must lie in [0, 1), got {}", s.residual),
            );
        }
        if s.fcm > 0.0 && s.fcm.is_finite() && c.issues.is_empty() {
            let l = super::sections::concrete(s);
            if l.eps_cu1 < l.eps_c1 {
                c.push(
                    format!("{path}.eps_cu1"),
                    format!("must be ≥ eps_c1 = {}, got {}", l.eps_c1, l.eps_cu1),
                );
            }
            let k = l.k();
            if k <= 1.0 {
                c.push(
                    path,
                    format!("1.05 Ecm eps_c1 / fcm must exceed 1 for the EC2 curve, got {k:.3}"),
                );
            } else {
                // σ/f_cm = (kη − η²)/(1 + (k − 2)η) is positive for 0 < η < k (and, if k < 2,
                // η < 1/(2 − k), where the denominator vanishes): ε_cu1 must lie before that
                let zero = if k < 2.0 { k.min(1.0 / (2.0 - k)) } else { k } * l.eps_c1;
                if l.eps_cu1 >= zero {
                    c.push(
                        format!("{path}.eps_cu1"),
                        format!(
                            "the EC2 curve with these values falls to zero stress at a strain of {zero:.5}, \
                                 before eps_cu1 = {}: lower eps_cu1 or raise Ecm",
                            l.eps_cu1
                        ),
                    );
                }
            }
        }
    }
}

impl MultilinearSpec {
    /// The backbone points ([`Checker::backbone`]).
    pub(crate) fn check(&self, c: &mut Checker, path: &str) {
        c.backbone(&format!("{path}.points"), &self.points);
    }
}
