//! Building sections and laws from their specs (after validation).

use crate::material::{Backbone, BackbonePlasticity, Bilinear, ConcreteEc2, TensionBranch, UniaxialLaw};
use crate::section::builders::{catalogue, i_section, rectangle, IDims};
use crate::section::{ElasticSection, Fiber, FiberSection, Section};
use crate::spec::{
    ConcreteEc2Spec, ElasticMaterialSpec, LayerSpec, MaterialSpec, MultilinearSpec, SectionSpec, SteelBilinearSpec,
    SteelTrilinearSpec, TensionSpec,
};

/// The law of a material spec ([`MaterialSpec::law`]).
pub fn law(m: &MaterialSpec) -> UniaxialLaw {
    m.law()
}

// The conversions of the material specs into their laws, dispatched by `MaterialSpec::law` (a
// law whose module owns its spec converts it there).

impl ElasticMaterialSpec {
    /// σ = E ε.
    pub fn law(&self) -> UniaxialLaw {
        UniaxialLaw::Elastic { e: self.e }
    }
}

impl SteelBilinearSpec {
    /// The bilinear law.
    pub fn law(&self) -> UniaxialLaw {
        UniaxialLaw::Bilinear(Bilinear {
            e: self.e,
            fy: self.fy,
            eh: self.eh,
        })
    }
}

impl SteelTrilinearSpec {
    /// The trilinear backbone.
    pub fn law(&self) -> UniaxialLaw {
        UniaxialLaw::Backbone(BackbonePlasticity::trilinear(
            self.e,
            self.fy,
            self.eps_sh,
            self.esh,
            self.fu,
        ))
    }
}

impl ConcreteEc2Spec {
    /// The EC2 law ([`concrete`]).
    pub fn law(&self) -> UniaxialLaw {
        UniaxialLaw::Concrete(concrete(self))
    }
}

impl MultilinearSpec {
    /// The backbone through the points.
    pub fn law(&self) -> UniaxialLaw {
        UniaxialLaw::Backbone(BackbonePlasticity::new(Backbone::Points(
            self.points.iter().map(|p| (p[0], p[1])).collect(),
        )))
    }
}

/// EC2 parameters: from f_cm, then the explicit overrides.
pub fn concrete(s: &ConcreteEc2Spec) -> ConcreteEc2 {
    let base = ConcreteEc2::from_fcm(s.fcm);
    ConcreteEc2 {
        e: s.ecm.unwrap_or(base.e),
        fct: s.fct.unwrap_or(base.fct),
        eps_c1: s.eps_c1.unwrap_or(base.eps_c1),
        eps_cu1: s.eps_cu1.unwrap_or(base.eps_cu1),
        tension: match s.tension {
            TensionSpec::Softening => TensionBranch::Softening {
                factor: s.softening_factor,
            },
            TensionSpec::None => TensionBranch::None,
        },
        residual: s.residual,
        ..base
    }
}

/// The section of a layer and its interface distance h (given, or half the depth for builders);
/// `None` only for a catalogue name that does not exist (rejected by validation first).
pub fn section(layer: &LayerSpec) -> Option<(Section, f64)> {
    Some(match &layer.section {
        SectionSpec::Elastic(s) => (
            Section::Elastic(ElasticSection::new(s.e, s.a, s.i)),
            layer.h.unwrap_or(0.0),
        ),
        SectionSpec::Rectangle(s) => {
            let mut fibers = rectangle(s.width, s.depth, s.layers, 0);
            let mut laws = vec![law(&s.material)];
            for (k, bar) in s.rebars.iter().enumerate() {
                fibers.push(Fiber {
                    y: s.depth / 2.0 - bar.from_top,
                    area: bar.area,
                    law: k + 1,
                });
                laws.push(law(&bar.material));
            }
            (
                Section::Fiber(FiberSection::new(fibers, laws)),
                layer.h.unwrap_or(s.depth / 2.0),
            )
        }
        SectionSpec::ISection(s) => {
            let dims = IDims {
                h: s.h,
                b: s.b,
                tw: s.tw,
                tf: s.tf,
                r: s.r,
            };
            let f = i_section(dims, s.flange_layers, s.web_layers, 0);
            (
                Section::Fiber(FiberSection::new(f, vec![law(&s.material)])),
                layer.h.unwrap_or(s.h / 2.0),
            )
        }
        SectionSpec::Catalogue(s) => {
            let d = catalogue(&s.name)?;
            let f = i_section(d.dims(), s.flange_layers, s.web_layers, 0);
            (
                Section::Fiber(FiberSection::new(f, vec![law(&s.material)])),
                layer.h.unwrap_or(d.h / 2.0),
            )
        }
        SectionSpec::Fibres(s) => {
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
            let laws = s.fibres.iter().map(|f| law(&f.material)).collect();
            (Section::Fiber(FiberSection::new(fibers, laws)), layer.h.unwrap_or(0.0))
        }
    })
}
