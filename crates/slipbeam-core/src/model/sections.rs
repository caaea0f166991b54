//! Sections of the layers and the laws of their fibres, each field checked where it is converted,
//! in one pass ([`layer`]).

use super::limits::MIN_LENGTH;
use crate::check::Checker;
use crate::material::crack_band::{self, CrackBand};
use crate::material::{
    Backbone, BackbonePlasticity, Bilinear, ConcreteEc2, Limited, SteelGrade, StrengthClass, TensionBranch,
    UniaxialLaw, FCM_MINUS_FCK,
};
use crate::section::builders::{catalogue, i_section_parts, rectangle, IDims};
use crate::section::{ElasticSection, Fiber, FiberSection, Section};
use crate::spec::{
    ConcreteEc2Spec, ElasticMaterialSpec, LayerSpec, MaterialSpec, MultilinearSpec, RebarSpec, RibDirection,
    SectionSpec, SteelBilinearSpec, SteelTrilinearSpec,
};

/// The [`IParts`] of an `i_section` or `catalogue` spec (the same five fields in both).
macro_rules! i_parts {
    ($s:expr) => {
        IParts {
            material: &$s.material,
            flange_material: $s.flange_material.as_ref(),
            web_material: $s.web_material.as_ref(),
            flange_layers: $s.flange_layers,
            web_layers: $s.web_layers,
        }
    };
}

/// Checks the layer at `path` (e.g. `layers.steel`) and converts it: its section and interface
/// distance h (given, or half the depth for the builders). `None` when a field is wrong (the
/// problems are in `c`).
pub(super) fn layer(c: &mut Checker, path: &str, layer: &LayerSpec) -> Option<(Section, f64)> {
    let before = c.issues.len();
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
    let built = match &layer.section {
        SectionSpec::Elastic(s) => {
            c.positive(&format!("{p}.E"), s.e, "[MPa]");
            c.positive(&format!("{p}.A"), s.a, "[mm²]");
            c.positive(&format!("{p}.I"), s.i, "[mm⁴]");
            Some((
                Section::Elastic(ElasticSection::new(s.e, s.a, s.i)),
                layer.h.unwrap_or(0.0),
            ))
        }
        SectionSpec::Rectangle(s) => {
            c.positive(&format!("{p}.width"), s.width, "[mm]");
            c.positive(&format!("{p}.depth"), s.depth, "[mm]");
            c.length(&format!("{p}.width"), s.width, MIN_LENGTH);
            c.length(&format!("{p}.depth"), s.depth, MIN_LENGTH);
            c.count(&format!("{p}.layers"), s.layers, 1, 1000);
            let mut laws = vec![material(c, &format!("{p}.material"), &s.material)];
            let inside = (s.depth, "depth", "inside the section");
            let bars = rebars(c, &p, &s.rebars, s.depth, inside, &mut laws);
            let laws: Option<Vec<UniaxialLaw>> = laws.into_iter().collect();
            let laws = laws.map(|l| stiffening_ends(c, l, |_| format!("{p}.material")));
            (c.issues.len() == before).then(|| {
                let mut fibers = rectangle(s.width, s.depth, s.layers, 0);
                fibers.extend(bars);
                let section = slab_fibres(path, fibers, laws.unwrap_or_default());
                (section, layer.h.unwrap_or(s.depth / 2.0))
            })
        }
        SectionSpec::DeckSlab(s) => {
            c.positive(&format!("{p}.width"), s.width, "[mm]");
            c.positive(&format!("{p}.depth"), s.depth, "[mm]");
            c.length(&format!("{p}.width"), s.width, MIN_LENGTH);
            c.length(&format!("{p}.depth"), s.depth, MIN_LENGTH);
            c.positive(&format!("{p}.rib_depth"), s.rib_depth, "[mm]");
            c.length(&format!("{p}.rib_depth"), s.rib_depth, MIN_LENGTH);
            if s.rib_depth.is_finite() && s.depth.is_finite() && s.depth - s.rib_depth < MIN_LENGTH {
                c.push(
                    format!("{p}.rib_depth"),
                    format!(
                        "must be less than the total depth = {} mm (the topping, depth − rib_depth, must be at least {MIN_LENGTH} mm), got {}",
                        crate::check::short(s.depth),
                        crate::check::short(s.rib_depth)
                    ),
                );
            }
            c.count(&format!("{p}.layers"), s.layers, 1, 1000);
            // the ribs' concrete counts with parallel ribs only: its width and pitch are needed there
            let rib_width = match s.ribs {
                RibDirection::Transverse => {
                    for (name, v) in [("rib_width", s.rib_width), ("rib_pitch", s.rib_pitch)] {
                        if let Some(v) = v {
                            c.positive(&format!("{p}.{name}"), v, "[mm]");
                        }
                    }
                    0.0
                }
                RibDirection::Parallel => {
                    c.count(&format!("{p}.rib_layers"), s.rib_layers, 1, 1000);
                    let mut given = |name: &str, v: Option<f64>| match v {
                        Some(v) => {
                            c.positive(&format!("{p}.{name}"), v, "[mm]");
                            c.length(&format!("{p}.{name}"), v, MIN_LENGTH);
                            v
                        }
                        None => {
                            c.push(
                                format!("{p}.{name}"),
                                "missing: ribs parallel to the beam count the concrete in the ribs, which needs the \
                                 mean rib width rib_width and the rib pitch rib_pitch [mm]",
                            );
                            f64::NAN
                        }
                    };
                    let (b0, pitch) = (given("rib_width", s.rib_width), given("rib_pitch", s.rib_pitch));
                    if pitch > 0.0 && b0 > pitch {
                        c.push(
                            format!("{p}.rib_width"),
                            format!(
                                "the mean rib width must not exceed the rib pitch = {} mm, got {}",
                                crate::check::short(pitch),
                                crate::check::short(b0)
                            ),
                        );
                    }
                    s.width * b0 / pitch
                }
            };
            let topping = s.depth - s.rib_depth;
            let lowest = match s.ribs {
                RibDirection::Transverse => (
                    topping,
                    "depth − rib_depth",
                    "in the topping (the concrete below the top of the sheeting is not counted with transverse ribs)",
                ),
                RibDirection::Parallel => (s.depth, "depth", "inside the section"),
            };
            let mut laws = vec![material(c, &format!("{p}.material"), &s.material)];
            let bars = rebars(c, &p, &s.rebars, s.depth, lowest, &mut laws);
            let laws: Option<Vec<UniaxialLaw>> = laws.into_iter().collect();
            let laws = laws.map(|l| stiffening_ends(c, l, |_| format!("{p}.material")));
            (c.issues.len() == before).then(|| {
                // the topping: a rectangle whose mid-depth lies h_p/2 above the section's axis
                let mut fibers: Vec<Fiber> = rectangle(s.width, topping, s.layers, 0)
                    .into_iter()
                    .map(|f| Fiber {
                        y: f.y + s.rib_depth / 2.0,
                        ..f
                    })
                    .collect();
                if s.ribs == RibDirection::Parallel {
                    // the ribs: a rectangle of width b·b_0/pitch, mid-depth (h_p − h)/2
                    fibers.extend(
                        rectangle(rib_width, s.rib_depth, s.rib_layers, 0)
                            .into_iter()
                            .map(|f| Fiber {
                                y: f.y + (s.rib_depth - s.depth) / 2.0,
                                ..f
                            }),
                    );
                }
                fibers.extend(bars);
                let section = slab_fibres(path, fibers, laws.unwrap_or_default());
                (section, layer.h.unwrap_or(s.depth / 2.0))
            })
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
            let dims = IDims {
                h: s.h,
                b: s.b,
                tw: s.tw,
                tf: s.tf,
                r: s.r,
            };
            let parts = i_parts!(s);
            let section = rolled(c, &p, Some(dims), &parts);
            section
                .filter(|_| c.issues.len() == before)
                .map(|section| (section, layer.h.unwrap_or(s.h / 2.0)))
        }
        SectionSpec::Catalogue(s) => {
            let found = catalogue(&s.name);
            if found.is_none() {
                c.push(
                    format!("{p}.name"),
                    format!(
                        "unknown section {:?}: expected a designation of the catalogue (docs/sections.md): IPE 80–600, \
                         HEA/HEB/HEM 100–1000, W by metric or US name (W310x310x97 or W12x65), UB or UC \
                         (UB457x191x67), e.g. \"IPE400\"",
                        s.name
                    ),
                );
            }
            let parts = i_parts!(s);
            let section = rolled(c, &p, found.map(|d| d.dims()), &parts);
            section
                .zip(found)
                .filter(|_| c.issues.len() == before)
                .map(|(section, d)| (section, layer.h.unwrap_or(d.h / 2.0)))
        }
        SectionSpec::Fibres(s) => {
            if s.fibres.is_empty() {
                c.push(format!("{p}.fibres"), "must list at least one fibre");
            }
            let mut laws = Vec::new();
            for (i, f) in s.fibres.iter().enumerate() {
                c.finite(&format!("{p}.fibres[{i}].y"), f.y);
                c.coordinate(&format!("{p}.fibres[{i}].y"), f.y);
                c.positive(&format!("{p}.fibres[{i}].area"), f.area, "[mm²]");
                laws.push(material(c, &format!("{p}.fibres[{i}].material"), &f.material));
            }
            let laws: Option<Vec<UniaxialLaw>> = laws.into_iter().collect();
            let laws = laws.map(|l| stiffening_ends(c, l, |k| format!("{p}.fibres[{k}].material")));
            laws.filter(|_| c.issues.len() == before).map(|laws| {
                let fibers = s
                    .fibres
                    .iter()
                    .enumerate()
                    .map(|(k, f)| Fiber {
                        y: f.y,
                        area: f.area,
                        law: k,
                    })
                    .collect();
                (Section::Fiber(FiberSection::new(fibers, laws)), layer.h.unwrap_or(0.0))
            })
        }
    };
    built.filter(|_| c.issues.len() == before)
}

/// The materials and fibre layers of an I-section (`i_section` or `catalogue`).
struct IParts<'a> {
    material: &'a MaterialSpec,
    flange_material: Option<&'a MaterialSpec>,
    web_material: Option<&'a MaterialSpec>,
    flange_layers: usize,
    web_layers: usize,
}

/// The fibre section of an I-section at `p` with dimensions `dims` (`None` when they are not
/// known, e.g. an unknown catalogue name: the layers and materials are still checked): the
/// flanges and fillets with `flange_material`, the web with `web_material`, each `material` by
/// default (one law when they are the same).
fn rolled(c: &mut Checker, p: &str, dims: Option<IDims>, parts: &IParts) -> Option<Section> {
    c.count(&format!("{p}.flange_layers"), parts.flange_layers, 1, 100);
    c.count(&format!("{p}.web_layers"), parts.web_layers, 1, 500);
    // a steel grade without a thickness takes the part's: t_f for the flanges, t_w for the web
    let (tf, tw) = dims.map_or((None, None), |d| (Some(d.tf), Some(d.tw)));
    let part = |c: &mut Checker, field: &str, m: &MaterialSpec, t: Option<f64>| {
        let m = t.map_or_else(|| m.clone(), |t| m.with_default_thickness(t));
        let path = format!("{p}.{field}");
        material(c, &path, &m).map(|l| stiffening_ends(c, vec![l], |_| path.clone()).remove(0))
    };
    let flange = match parts.flange_material {
        Some(m) => part(c, "flange_material", m, tf),
        None => part(c, "material", parts.material, tf),
    };
    let web = match (parts.web_material, parts.flange_material) {
        (Some(m), _) => part(c, "web_material", m, tw),
        (None, Some(_)) => part(c, "material", parts.material, tw),
        (None, None) => {
            // `material` again, at the web's thickness: its problems are already reported, a
            // note only when it says something else (a grade's other thickness band)
            let mut again = Checker::default();
            let web = part(&mut again, "material", parts.material, tw);
            for n in again.notes {
                if !c.notes.contains(&n) {
                    c.notes.push(n);
                }
            }
            web
        }
    };
    if parts.flange_material.is_some() && parts.web_material.is_some() {
        // `material` is used by no fibre: checked all the same, without its notes
        let before = c.notes.len();
        part(c, "material", parts.material, tf);
        c.notes.truncate(before);
    }
    let (dims, flange, web) = (dims?, flange?, web?);
    // one law when the parts share it (the usual case: one run of fibres per law)
    let (indices, laws) = if flange == web {
        ([0, 0], vec![flange])
    } else {
        ([0, 1], vec![flange, web])
    };
    let fibers = i_section_parts(dims, parts.flange_layers, parts.web_layers, indices);
    Some(Section::Fiber(FiberSection::new(fibers, laws)))
}

/// The laws of one section with the end ε_ts of every tension stiffening left to the rebars set
/// to the smallest yield strain of the section's other laws ([`UniaxialLaw::yield_strain`], the
/// rebars of a slab); a problem at the law's path (`path_of(k)` for law k) when the section has
/// no law with a yield strain, or when ε_ts (given or by default) does not exceed the cracking
/// strain.
fn stiffening_ends(c: &mut Checker, laws: Vec<UniaxialLaw>, path_of: impl Fn(usize) -> String) -> Vec<UniaxialLaw> {
    let rebars = laws
        .iter()
        .filter_map(UniaxialLaw::yield_strain)
        .fold(f64::INFINITY, f64::min);
    let mut out = Vec::with_capacity(laws.len());
    for (k, law) in laws.into_iter().enumerate() {
        let Some((branch, ecr)) = law.tension_branch() else {
            out.push(law);
            continue;
        };
        let field = format!("{}.stiffening_strain", path_of(k));
        let law = match (branch.needs_stiffening_end(), rebars.is_finite()) {
            (false, _) => law,
            (true, true) => law.with_stiffening_end(rebars),
            (true, false) => {
                c.push(
                    field,
                    "missing: tension = \"stiffening\" ends by default at the yield strain of the section's \
                     rebars, and this section has no rebar with one (a steel_bilinear, steel_trilinear or \
                     multilinear law whose first segment is its steepest): add rebars, or give stiffening_strain",
                );
                out.push(law);
                continue;
            }
        };
        if let Some((TensionBranch::Stiffening { end }, _)) = law.tension_branch() {
            if end <= ecr {
                let what = if branch.needs_stiffening_end() {
                    "the yield strain of the rebars (the default)"
                } else {
                    "stiffening_strain"
                };
                c.push(
                    field,
                    format!(
                        "tension stiffening must end beyond the cracking strain fct/E = {ecr:.3e}, got {what} = \
                         {end:.3e}"
                    ),
                );
            }
        }
        out.push(law);
    }
    out
}

/// The fibre section of a slab builder (`rectangle`, `deck_slab`): its own material (law 0) is
/// the concrete of the slab layer, also when it is elastic (it shrinks and creeps).
fn slab_fibres(path: &str, fibers: Vec<Fiber>, laws: Vec<UniaxialLaw>) -> Section {
    let section = FiberSection::new(fibers, laws);
    Section::Fiber(if path == "layers.concrete" {
        section.with_concrete_law(0)
    } else {
        section
    })
}

/// Checks the rebar layers of a slab section at `p` (area > 0, 0 < from_top < the bound of
/// `lowest` = (its value [mm], its name, where that is), and the material) and returns their
/// fibres (y = depth/2 − from_top, law i + 1), pushing their laws onto `laws`.
fn rebars(
    c: &mut Checker,
    p: &str,
    bars: &[RebarSpec],
    depth: f64,
    lowest: (f64, &str, &str),
    laws: &mut Vec<Option<UniaxialLaw>>,
) -> Vec<Fiber> {
    let (bound, name, place) = lowest;
    let mut out = Vec::new();
    for (i, bar) in bars.iter().enumerate() {
        let bp = format!("{p}.rebars[{i}]");
        c.positive(&format!("{bp}.area"), bar.area, "[mm²]");
        if !(bar.from_top > 0.0 && bar.from_top < bound) {
            c.push(
                format!("{bp}.from_top"),
                format!(
                    "must lie {place} (0 < from_top < {name} = {bound} mm), got {}",
                    bar.from_top
                ),
            );
        }
        laws.push(material(c, &format!("{bp}.material"), &bar.material));
        out.push(Fiber {
            y: depth / 2.0 - bar.from_top,
            area: bar.area,
            law: laws.len() - 1,
        });
    }
    out
}

/// Checks the fibre material at `path` ([`MaterialSpec::check`]) and converts it into its law
/// ([`MaterialSpec::law`]); `None` when a field is wrong.
fn material(c: &mut Checker, path: &str, m: &MaterialSpec) -> Option<UniaxialLaw> {
    let before = c.issues.len();
    m.check(c, path);
    (c.issues.len() == before).then(|| m.law())
}

// The checks and conversions of the material specs, dispatched by `MaterialSpec::check` and
// `MaterialSpec::law` (a law whose module owns its spec checks and converts it there). Each check
// appends the problems of its fields at `path` to `c`; each conversion is of a checked spec.

impl ElasticMaterialSpec {
    /// E > 0.
    pub(crate) fn check(&self, c: &mut Checker, path: &str) {
        c.positive(&format!("{path}.E"), self.e, "[MPa]");
    }

    /// σ = E ε.
    pub fn law(&self) -> UniaxialLaw {
        UniaxialLaw::Elastic { e: self.e }
    }
}

impl SteelBilinearSpec {
    /// E > 0, f_y > 0 (given, or by grade: [`steel_strengths`]) and 0 ≤ E_h < E.
    pub(crate) fn check(&self, c: &mut Checker, path: &str) {
        let s = self;
        c.positive(&format!("{path}.E"), s.e, "[MPa]");
        steel_strengths(c, path, [s.fy, None], false, s.grade, s.thickness);
        c.slope_below(&format!("{path}.Eh"), s.eh, s.e);
    }

    /// The bilinear law.
    pub fn law(&self) -> UniaxialLaw {
        UniaxialLaw::Bilinear(Bilinear {
            e: self.e,
            fy: graded(self.fy, self.grade, self.thickness, 0),
            eh: self.eh,
        })
    }
}

impl SteelTrilinearSpec {
    /// E, f_y > 0 (f_y and f_u given, or by grade: [`steel_strengths`]), 0 ≤ E_sh < E,
    /// ε_sh > f_y/E, f_u ≥ f_y.
    pub(crate) fn check(&self, c: &mut Checker, path: &str) {
        let s = self;
        c.positive(&format!("{path}.E"), s.e, "[MPa]");
        let [fy, fu] = steel_strengths(c, path, [s.fy, s.fu], true, s.grade, s.thickness);
        c.slope_below(&format!("{path}.Esh"), s.esh, s.e);
        if s.e > 0.0 && s.eps_sh.is_finite() && s.eps_sh <= fy / s.e {
            c.push(
                format!("{path}.eps_sh"),
                format!("must exceed the yield strain fy/E = {:.6}, got {}", fy / s.e, s.eps_sh),
            );
        }
        if fu < fy {
            c.push(format!("{path}.fu"), format!("must be ≥ fy = {fy} MPa, got {fu}"));
        }
    }

    /// The trilinear backbone.
    pub fn law(&self) -> UniaxialLaw {
        UniaxialLaw::Backbone(BackbonePlasticity::trilinear(
            self.e,
            graded(self.fy, self.grade, self.thickness, 0),
            self.eps_sh,
            self.esh,
            graded(self.fu, self.grade, self.thickness, 1),
        ))
    }
}

/// Strength `k` (0: f_y, 1: f_u) of a steel law: as given, else of its grade at its thickness
/// ([`SteelGrade::strengths`]); NaN when neither (reported by [`steel_strengths`]).
fn graded(given: Option<f64>, grade: Option<SteelGrade>, thickness: Option<f64>, k: usize) -> f64 {
    given
        .or_else(|| {
            let (fy, fu) = grade?.strengths(thickness?)?;
            Some([fy, fu][k])
        })
        .unwrap_or(f64::NAN)
}

/// Checks the strengths [f_y, f_u] of a steel law at `path` and returns them (NaN where
/// missing): each given (`fu` only `with_fu`), or both by `grade` at `thickness` (EN 1993-1-1
/// Table 3.1), with a note saying so; not both ways, and `thickness` only with a grade.
fn steel_strengths(
    c: &mut Checker,
    path: &str,
    given: [Option<f64>; 2],
    with_fu: bool,
    grade: Option<SteelGrade>,
    thickness: Option<f64>,
) -> [f64; 2] {
    let names = if with_fu { &["fy", "fu"][..] } else { &["fy"][..] };
    let Some(grade) = grade else {
        if thickness.is_some() {
            c.push(
                format!("{path}.thickness"),
                "is only used with grade (the steel grade of EN 10025-2)",
            );
        }
        for (k, name) in names.iter().enumerate() {
            match given[k] {
                Some(v) => c.positive(&format!("{path}.{name}"), v, "[MPa]"),
                None => c.push(
                    format!("{path}.{name}"),
                    format!("missing: give {name} [MPa], or grade and thickness (EN 1993-1-1 Table 3.1)"),
                ),
            }
        }
        return [given[0].unwrap_or(f64::NAN), given[1].unwrap_or(f64::NAN)];
    };
    for (k, name) in names.iter().enumerate() {
        if given[k].is_some() {
            c.push(
                format!("{path}.{name}"),
                format!("give {name} or grade, not both (grade {grade:?} sets {name} from its table)"),
            );
        }
    }
    let Some(t) = thickness else {
        c.push(
            format!("{path}.thickness"),
            format!(
                "missing: grade {grade:?} needs the nominal thickness t [mm] of the element (EN 1993-1-1 Table 3.1: \
                 t ≤ 40 or 40 < t ≤ 80 mm; a rolled section's parts give their own)"
            ),
        );
        return [f64::NAN; 2];
    };
    let Some((fy, fu)) = grade.strengths(t) else {
        c.push(
            format!("{path}.thickness"),
            format!(
                "must be a thickness 0 < t ≤ 80 mm of EN 1993-1-1 Table 3.1, got {}",
                crate::check::short(t)
            ),
        );
        return [f64::NAN; 2];
    };
    let band = if t <= 40.0 { "t ≤ 40 mm" } else { "40 < t ≤ 80 mm" };
    let what = if with_fu {
        format!("f_y = {fy} MPa, f_u = {fu} MPa")
    } else {
        format!("f_y = {fy} MPa")
    };
    c.note(
        path,
        format_args!("{what} of {grade:?} for t = {t} mm (EN 1993-1-1 Table 3.1, {band})"),
    );
    [fy, fu]
}

impl ConcreteEc2Spec {
    /// Each field in its range, then the EC2 curve of the resulting parameters (k > 1, positive
    /// up to ε_cu1 ≥ ε_c1).
    pub(crate) fn check(&self, c: &mut Checker, path: &str) {
        let s = self;
        let fcm = s.checked_mean_strength(c, path);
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
        crack_band::check_fields(
            c,
            path,
            s.regularisation,
            s.tension,
            s.gf,
            s.gfc,
            s.softening_factor,
            s.stiffening_strain,
        );
        if !(0.0..1.0).contains(&s.residual) {
            c.push(
                format!("{path}.residual"),
                format!("must lie in [0, 1), got {}", s.residual),
            );
        }
        if fcm > 0.0 && fcm.is_finite() && c.issues.is_empty() {
            let l = concrete(s);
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

    /// The EC2 law ([`concrete`]).
    pub fn law(&self) -> UniaxialLaw {
        UniaxialLaw::Concrete(concrete(self))
    }
}

impl MultilinearSpec {
    /// The backbone points ([`backbone_points`]).
    pub(crate) fn check(&self, c: &mut Checker, path: &str) {
        backbone_points(c, &format!("{path}.points"), &self.points);
    }

    /// The backbone through the points.
    pub fn law(&self) -> UniaxialLaw {
        UniaxialLaw::Backbone(BackbonePlasticity::new(Backbone::from_points(&self.points)))
    }
}

/// The points of a multilinear law (a fibre material or a connector's shear law) at `path`:
/// checked ([`Checker::backbone`]), and a note when the curve starts less steep than it later
/// becomes ([`Backbone::soft_start_note`]: read as measured).
pub(super) fn backbone_points(c: &mut Checker, path: &str, points: &[[f64; 2]]) {
    if c.backbone(path, points) {
        if let Some(note) = Backbone::from_points(points).soft_start_note() {
            c.note(path, note);
        }
    }
}

impl ConcreteEc2Spec {
    /// f_cm [MPa]: `fcm`, or `fck` + 8 MPa, or of `strength_class` (EN 1992-1-1 Table 3.1); NaN
    /// when none is given (reported by the check).
    pub fn mean_strength(&self) -> f64 {
        let fck = self.fck.or(self.strength_class.map(StrengthClass::fck));
        self.fcm.or(fck.map(|f| f + FCM_MINUS_FCK)).unwrap_or(f64::NAN)
    }

    /// [`ConcreteEc2Spec::mean_strength`], checked: exactly one of `fcm`, `fck`,
    /// `strength_class`; f_cm > 0 and at most 200 MPa; a note when it is derived.
    fn checked_mean_strength(&self, c: &mut Checker, path: &str) -> f64 {
        let given: Vec<&str> = [
            ("fcm", self.fcm.is_some()),
            ("fck", self.fck.is_some()),
            ("strength_class", self.strength_class.is_some()),
        ]
        .iter()
        .filter(|g| g.1)
        .map(|g| g.0)
        .collect();
        match given[..] {
            [] => {
                c.push(
                    format!("{path}.fcm"),
                    "missing: give the mean strength fcm [MPa], or fck [MPa], or strength_class (\"C30/37\")",
                );
                return f64::NAN;
            }
            [_] => {}
            _ => {
                c.push(
                    format!("{path}.{}", given[1]),
                    format!("give one of fcm, fck and strength_class, got {}", given.join(" and ")),
                );
                return f64::NAN;
            }
        }
        let (field, value) = match (self.fcm, self.fck) {
            (Some(v), _) => ("fcm", v),
            (_, Some(v)) => ("fck", v),
            _ => ("strength_class", self.mean_strength()),
        };
        c.positive(&format!("{path}.{field}"), value, "[MPa]");
        let fcm = self.mean_strength();
        if value.is_finite() && fcm > 200.0 {
            c.push(
                format!("{path}.{field}"),
                format!("must be a strength in MPa (f_cm up to 200), got {value} (in Pa?)"),
            );
        }
        if self.fcm.is_none() && fcm > 0.0 && fcm <= 200.0 {
            let class = self.strength_class.map_or(String::new(), |k| {
                let name = serde_json::to_string(&k).unwrap_or_default();
                format!(" of {}", name.trim_matches('"'))
            });
            let fck = self
                .fck
                .or(self.strength_class.map(StrengthClass::fck))
                .unwrap_or(f64::NAN);
            c.note(
                path,
                format_args!(
                    "f_cm = f_ck + {FCM_MINUS_FCK} = {fcm} MPa with f_ck = {fck} MPa{class} (EN 1992-1-1 Table 3.1)"
                ),
            );
        }
        fcm
    }
}

/// EC2 parameters: from f_cm ([`ConcreteEc2Spec::mean_strength`]), then the explicit
/// overrides.
pub fn concrete(s: &ConcreteEc2Spec) -> ConcreteEc2 {
    let fcm = s.mean_strength();
    let base = ConcreteEc2::from_fcm(fcm);
    ConcreteEc2 {
        e: s.ecm.unwrap_or(base.e),
        fct: s.fct.unwrap_or(base.fct),
        eps_c1: s.eps_c1.unwrap_or(base.eps_c1),
        eps_cu1: s.eps_cu1.unwrap_or(base.eps_cu1),
        tension: s.tension.branch(
            s.softening_factor.unwrap_or(10.0),
            s.stiffening_strain.unwrap_or(f64::NAN),
        ),
        residual: s.residual,
        crack_band: CrackBand::from_spec(s.regularisation, s.gf, s.gfc, fcm),
        ..base
    }
}

/// The note on the elements whose crack band could not match its fracture energy (the element
/// is too long for it, [`crate::material::crack_band`]), or `None` when every element matches it
/// (or no law is regularised). `lengths` are the element lengths [mm].
pub(super) fn crack_band_note(sections: [&Section; 2], lengths: &[f64]) -> Option<String> {
    let (mut count, mut longest, mut which) = (0usize, 0.0f64, Limited::default());
    for &l in lengths {
        let lp = crack_band::band_length(l);
        let lim = sections
            .iter()
            .map(|s| s.limits_at(lp))
            .fold(Limited::default(), Limited::or);
        if lim.compression || lim.tension {
            count += 1;
            longest = longest.max(l);
            which.compression |= lim.compression;
            which.tension |= lim.tension;
        }
    }
    if count == 0 {
        return None;
    }
    let branches = match (which.tension, which.compression) {
        (true, true) => "tension and compression softening",
        (true, false) => "tension softening",
        _ => "compression softening",
    };
    Some(format!(
        "crack band: {count} of the {} elements (up to {longest:.0} mm long) are too long for the fracture energy \
         of their concrete: their {branches} is as steep as unloading and dissipates more than G/L; refine the \
         mesh for the energy to be matched",
        lengths.len()
    ))
}
