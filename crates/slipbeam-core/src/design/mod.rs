//! Design-code checks of composite beams: EN 1994-1-1:2004 (with EN 1993-1-1 for the steel
//! section) and AISC 360-22 Chapter I.
//!
//! One concept per module:
//! * [`factors`]: partial factors γ_M0, γ_C, γ_S, γ_V, explicit inputs (1.0 to compare with tests);
//! * [`section`]: the inputs: rolled I-section, slab (solid, haunched, or on profiled decking),
//!   reinforcement, and the section integrals (area, first and second moments, fillets exact);
//! * [`stress_block`]: the rigid-plastic stress distribution, the one place where the plastic
//!   neutral axis of the steel is found (used by the sagging, hogging and AISC checks and by
//!   [`crate::analytical::plastic`]);
//! * [`sagging`]: M_pl,Rd with full and partial shear connection (§6.2.1.2, §6.2.1.3);
//! * [`hogging`]: M_pl,Rd⁻ with the slab reinforcement (§6.2.1.2);
//! * [`shear`]: V_pl,a,Rd (EN 1993-1-1 §6.2.6) and the reduction ρ for M–V (§6.2.2.4);
//! * [`connection`]: effective width (§5.4.1.2), stud resistance on decking (§6.6.3.1, §6.6.4),
//!   minimum degree of connection and ductility of studs (§6.6.1);
//! * [`class`]: cross-section class of the steel (EN 1993-1-1 Table 5.2, EN 1994 §5.5.2);
//! * [`elastic`]: modular ratios (§5.4.2.2) and the transformed section, uncracked and cracked;
//! * [`aisc`]: AISC 360-22 I3.2a plastic flexural strength, I8.2a studs, I8.2b channels;
//! * [`request`]: every check behind one JSON entry point (for the Python module).
//!
//! Units: N, mm, MPa; moments N·mm. Where a code formula is written in other units (L_e in m
//! for η_min) the conversion is made inside and stated. Every check returns one
//! serde-serialisable result struct with its inputs echoed, the intermediate values and notes;
//! the AISC anchor strengths (`stud_strength`, `channel_anchor_strength`) return the number.

pub mod aisc;
pub mod class;
pub mod connection;
pub mod elastic;
pub mod factors;
pub mod hogging;
pub mod request;
pub mod sagging;
pub mod section;
pub mod shear;
pub mod stress_block;

pub use aisc::{aisc_flexure, channel_anchor_strength, stud_strength, AiscFlexure};
pub use class::{classify, Bending, ElementClass, SectionClass};
pub use connection::{
    effective_width, minimum_degree_of_connection, minimum_degree_of_connection_on_deck, stud_ductility,
    stud_resistance, Deck, DeckEtaMin, DuctilityCheck, EffectiveWidth, EtaMin, StudResistance,
};
pub use elastic::{elastic_section, modular_ratio, Cracking, ElasticSection, Loading, ModularRatio};
pub use factors::PartialFactors;
pub use hogging::{hogging_resistance, HoggingResistance};
pub use sagging::{sagging_resistance, Connection, SaggingResistance};
pub use section::{CompositeBeam, Reinforcement, Slab, SteelSection};
pub use shear::{shear_resistance, ShearResistance};
pub use stress_block::{PnaCase, StressBlock};

/// Why a check cannot be made: the offending input and what is wrong with it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct DesignError {
    /// The offending input (dotted path, e.g. `steel.tf`).
    pub field: &'static str,
    /// What is wrong.
    pub message: String,
}

impl DesignError {
    pub(crate) fn new(field: &'static str, message: impl Into<String>) -> Self {
        Self {
            field,
            message: message.into(),
        }
    }
}

impl From<crate::analytical::studs::StudError> for DesignError {
    fn from(e: crate::analytical::studs::StudError) -> Self {
        Self {
            field: e.field,
            message: e.message,
        }
    }
}

/// `v` must be finite and > 0.
pub(crate) fn positive(field: &'static str, v: f64) -> Result<(), DesignError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(DesignError::new(field, format!("must be a finite number > 0, got {v}")))
    }
}

/// `v` must be finite and ≥ 0.
pub(crate) fn non_negative(field: &'static str, v: f64) -> Result<(), DesignError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(DesignError::new(field, format!("must be a finite number ≥ 0, got {v}")))
    }
}
