//! Layer and section descriptions.

use super::tagged::tagged_enum;
use super::MaterialSpec;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The two layers of the composite beam.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LayersSpec {
    /// Layer a: the steel beam (bottom).
    pub steel: LayerSpec,
    /// Layer b: the concrete slab (top).
    pub concrete: LayerSpec,
}

/// One layer: its cross-section and where its reference axis lies relative to the interface.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LayerSpec {
    /// Distance [mm] from the layer's reference (centroidal) axis to the interface, 0 to 1e7 mm:
    /// h_a for the steel (interface above its axis), h_b for the slab (interface below its axis).
    /// Required for `elastic` and `fibres` sections; the other builders default it to half the
    /// depth (interface at the top of the steel, at the underside of the slab).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub h: Option<f64>,
    /// The cross-section.
    pub section: SectionSpec,
    /// Creep and shrinkage of the slab's concrete (the concrete layer only, with a fibre
    /// section; needs stages with a `duration`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time: Option<super::TimeSpec>,
}

/// A layer cross-section.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum SectionSpec {
    /// Linear elastic section: N = E A ε, M = E I κ about the reference axis.
    Elastic(ElasticSectionSpec),
    /// Solid rectangle (a slab) in fibre layers, with reinforcement layers.
    Rectangle(RectangleSpec),
    /// A slab cast on profiled steel decking: the topping over the full width, the concrete in
    /// the ribs where it counts (ribs parallel to the beam), with reinforcement layers.
    DeckSlab(DeckSlabSpec),
    /// Doubly symmetric I-section from its dimensions, with root fillets.
    ISection(ISectionSpec),
    /// A rolled section by name from the catalogue (IPE, HEA/HEB/HEM, W, UB, UC: docs/sections.md).
    Catalogue(CatalogueSpec),
    /// Any section as an explicit list of fibres.
    Fibres(FibresSpec),
}

tagged_enum!(SectionSpec {
    "elastic" => Elastic(ElasticSectionSpec),
    "rectangle" => Rectangle(RectangleSpec),
    "deck_slab" => DeckSlab(DeckSlabSpec),
    "i_section" => ISection(ISectionSpec),
    "catalogue" => Catalogue(CatalogueSpec),
    "fibres" => Fibres(FibresSpec),
});

/// Rectangle with reinforcement; reference axis at mid-depth.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RectangleSpec {
    /// Width [mm], 0.001 to 1e7 mm.
    pub width: f64,
    /// Depth [mm], 0.001 to 1e7 mm.
    pub depth: f64,
    /// Number of fibre layers through the depth (default 20).
    #[serde(default = "twenty")]
    pub layers: usize,
    /// Material of the rectangle.
    pub material: MaterialSpec,
    /// Reinforcement layers.
    #[serde(default)]
    pub rebars: Vec<RebarSpec>,
}

/// A composite slab on profiled steel decking (docs/model-file.md). Reference axis at mid-depth
/// of the total depth, like a rectangle's, so the default interface distance h = depth/2 puts
/// the interface at the underside of the ribs (the top of the steel flange); y upward.
///
/// Fibres: the topping, of depth `depth − rib_depth`, over the full `width` in `layers` layers;
/// with `ribs = "parallel"` the ribs' concrete in `rib_layers` layers of width
/// `width · rib_width / rib_pitch` (each rib a rectangle of its mean width: the area is the
/// trapezoid's, its centroid the rectangle's); with `ribs = "transverse"` none (AISC 360-22
/// §I3.2c.2: the concrete below the top of the deck is neglected for ribs perpendicular to the
/// beam, §I3.2c.3 permits it for ribs parallel; EN 1994-1-1 likewise takes the concrete above
/// the sheeting for ribs transverse to the beam). The steel sheeting is not counted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DeckSlabSpec {
    /// Width of the slab [mm], 0.001 to 1e7 mm.
    pub width: f64,
    /// Total depth h of the slab, from the underside of the ribs to the top [mm], 0.001 to 1e7 mm.
    pub depth: f64,
    /// Depth h_p of the ribs (of the profiled sheeting) [mm], 0 < rib_depth < depth.
    pub rib_depth: f64,
    /// Direction of the ribs relative to the beam: `transverse` or `parallel`.
    pub ribs: RibDirection,
    /// Mean width b_0 of a concrete rib [mm] (needed with `ribs = "parallel"`), at most
    /// `rib_pitch`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rib_width: Option<f64>,
    /// Centre-to-centre distance of the ribs [mm] (needed with `ribs = "parallel"`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rib_pitch: Option<f64>,
    /// Number of fibre layers through the topping (default 20).
    #[serde(default = "twenty")]
    pub layers: usize,
    /// Number of fibre layers through the ribs (default 8; with `ribs = "parallel"`).
    #[serde(default = "eight")]
    pub rib_layers: usize,
    /// Material of the concrete.
    pub material: MaterialSpec,
    /// Reinforcement layers (`from_top` below the top face; with transverse ribs inside the
    /// topping).
    #[serde(default)]
    pub rebars: Vec<RebarSpec>,
}

/// Direction of the ribs of profiled steel decking relative to the beam.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RibDirection {
    /// Ribs perpendicular to the beam (the sheeting spans between the beams).
    Transverse,
    /// Ribs parallel to the beam.
    Parallel,
}

/// One layer of bars.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RebarSpec {
    /// Total bar area of the layer [mm²].
    pub area: f64,
    /// Distance of the bar centres below the top face [mm].
    pub from_top: f64,
    /// Bar material.
    pub material: MaterialSpec,
}

/// I-section dimensions; reference axis at mid-height.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ISectionSpec {
    /// Depth [mm], 0.001 to 1e7 mm (as b, tw, tf).
    pub h: f64,
    /// Flange width [mm].
    pub b: f64,
    /// Web thickness [mm].
    pub tw: f64,
    /// Flange thickness [mm].
    pub tf: f64,
    /// Root radius [mm] (default 0, at most 1e7 mm).
    #[serde(default)]
    pub r: f64,
    /// Material (of the whole section unless `flange_material` or `web_material` is given).
    pub material: MaterialSpec,
    /// Material of the flanges and the four root fillets where it differs from `material` (a
    /// mill certificate with its own flange strength); default `material`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flange_material: Option<MaterialSpec>,
    /// Material of the web (between the flanges, without the fillets) where it differs from
    /// `material`; default `material`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub web_material: Option<MaterialSpec>,
    /// Fibre layers per flange (default 4).
    #[serde(default = "four")]
    pub flange_layers: usize,
    /// Fibre layers in the web (default 16).
    #[serde(default = "sixteen")]
    pub web_layers: usize,
}

/// A catalogue section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CatalogueSpec {
    /// Designation in the catalogue (docs/sections.md): IPE 80–600, HEA/HEB/HEM 100–1000,
    /// W shapes by metric or US name ("W310x310x97" = "W12x65"), UB and UC ("UB457x191x67");
    /// spaces, case and "×" do not matter.
    pub name: String,
    /// Material (of the whole section unless `flange_material` or `web_material` is given).
    pub material: MaterialSpec,
    /// Material of the flanges and the four root fillets where it differs from `material` (a
    /// mill certificate with its own flange strength); default `material`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flange_material: Option<MaterialSpec>,
    /// Material of the web (between the flanges, without the fillets) where it differs from
    /// `material`; default `material`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub web_material: Option<MaterialSpec>,
    /// Fibre layers per flange (default 4).
    #[serde(default = "four")]
    pub flange_layers: usize,
    /// Fibre layers in the web (default 16).
    #[serde(default = "sixteen")]
    pub web_layers: usize,
}

/// Explicit fibres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FibresSpec {
    /// The fibres.
    pub fibres: Vec<FibreSpec>,
}

/// One fibre.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FibreSpec {
    /// Height above the layer's reference axis [mm], within ±1e7 mm.
    pub y: f64,
    /// Area [mm²].
    pub area: f64,
    /// Material.
    pub material: MaterialSpec,
}

fn twenty() -> usize {
    20
}
fn four() -> usize {
    4
}
fn eight() -> usize {
    8
}
fn sixteen() -> usize {
    16
}

/// Elastic section properties.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ElasticSectionSpec {
    /// Young's modulus [MPa].
    #[serde(rename = "E")]
    pub e: f64,
    /// Area [mm²].
    #[serde(rename = "A")]
    pub a: f64,
    /// Second moment of area about the reference axis [mm⁴].
    #[serde(rename = "I")]
    pub i: f64,
}
