//! The model file: serde data types (`ModelSpec`) shared by TOML files, JSON files and the
//! Python builder's dict, plus parsing with field paths and the JSON Schema.
//!
//! Units: N, mm, MPa throughout (forces per unit length N/mm, connection stiffness N/mm²).
//! Everything here is plain data; [`crate::model::Model::from_spec`] validates it.

mod analysis;
mod connection;
mod contact;
mod element;
mod layer;
mod load;
mod material;
mod mesh;
mod output;
mod precheck;
mod stage;
mod support;
pub(crate) mod tagged;
mod time;

pub use crate::constraint::contact::{ContactMethod, ContactPoints};
pub use crate::element::quadrature::QuadratureRule;
pub use crate::element::shape::{DofName, LayerName};
pub use crate::element::AxialInterpolation;
pub use crate::material::TensionSpec;
pub use analysis::{
    AnalysisSpec, ArcLengthSpec, DisplacementControlSpec, DissipationControlSpec, DofSpec, LoadControlSpec, NewtonSpec,
    SnapBack,
};
pub use connection::{
    ConnectionSpec, ConnectorModel, ElasticPlasticSpec, FractureParams, HardeningSpec, InteractionHardening,
    LinearLawSpec, OllgaardSpec, Placement, PointsSpec, ShearLawSpec, StudDeckSpec, StudShearFormula, StudSpec,
    StudsSpec, TensionPlasticSpec, UpliftLawSpec,
};
pub use contact::ContactSpec;
pub use element::{ElementSpec, IntegrationSpec};
pub use layer::{
    CatalogueSpec, DeckSlabSpec, ElasticSectionSpec, FibreSpec, FibresSpec, ISectionSpec, LayerSpec, LayersSpec,
    RebarSpec, RectangleSpec, RibDirection, SectionSpec,
};
pub use load::{LoadSpec, PointLoadSpec, UniformLoadSpec};
pub use material::{
    ConcreteEc2Spec, ElasticMaterialSpec, MaterialSpec, MultilinearSpec, SteelBilinearSpec, SteelTrilinearSpec,
};
pub use mesh::MeshSpec;
pub use output::{FieldTable, OutputSpec};
pub use stage::{ImposedSpec, PartSpec, StageSpec, ZoneSpec};
pub use support::{LayerSelection, SupportPreset, SupportSpec};
pub use time::{CementName, CodeName, CreepMethodName, TimeSpec};

use crate::error::{Issue, ModelError};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A complete model description.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModelSpec {
    /// Free text shown in outputs.
    #[serde(default)]
    pub title: String,
    /// The beam line: spans laid end to end from x = 0.
    pub beam: BeamSpec,
    /// The two layers: steel (layer a, bottom) and concrete (layer b, top).
    pub layers: LayersSpec,
    /// The shear connection between the layers (smeared along the whole beam).
    pub connection: ConnectionSpec,
    /// Supports (at least enough to prevent rigid-body motion).
    pub supports: Vec<SupportSpec>,
    /// Reference loads (multiplied by the load factor of the analysis).
    #[serde(default)]
    pub loads: Vec<LoadSpec>,
    /// How the beam is divided into elements.
    #[serde(default)]
    pub mesh: MeshSpec,
    /// Element formulation options.
    #[serde(default)]
    pub element: ElementSpec,
    /// Solution procedure.
    #[serde(default)]
    pub analysis: AnalysisSpec,
    /// Small or large displacements (default `auto`: co-rotational unless every section and
    /// connector law is linear elastic).
    #[serde(default)]
    pub kinematics: Kinematics,
    /// Non-penetration of the layers (none by default: the uplift spring is then bilateral).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact: Option<ContactSpec>,
    /// Construction stages, run in order, each with its own loads and path control (none by
    /// default: `loads` and `analysis` then make the one loading stage). With stages, `loads`
    /// and `analysis` are not given: every load belongs to a stage.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stages: Vec<StageSpec>,
    /// What the run stores: the field tables, and at which steps (default: everything at
    /// every step).
    #[serde(default, skip_serializing_if = "OutputSpec::is_default")]
    pub output: OutputSpec,
}

/// Kinematic theory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Kinematics {
    /// Co-rotational for nonlinear models, linear for fully elastic ones (exact closed forms).
    #[default]
    Auto,
    /// Small displacements and rotations.
    Linear,
    /// Large displacements and rotations (co-rotational, theory.md §2).
    Corotational,
}

/// Beam line geometry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BeamSpec {
    /// Span lengths [mm], laid end to end from x = 0, each 0.001 to 1e7 mm (10 km) and at most
    /// 1e7 mm in all. One span: a single-span beam; several: a continuous beam (the supports
    /// still have to be listed in `supports`).
    pub spans: Vec<f64>,
}

impl ModelSpec {
    /// Parses a TOML model file. Errors name the field path and the line.
    pub fn from_toml(text: &str) -> Result<Self, ModelError> {
        let de = toml::Deserializer::parse(text).map_err(|e| ModelError::Syntax {
            format: "TOML",
            message: toml_message(&e, text),
        })?;
        if let Ok(table) = text.parse::<toml::Table>() {
            let mut issues = Vec::new();
            precheck::toml_table(&table, "", &mut issues);
            if !issues.is_empty() {
                return Err(ModelError::Invalid { issues });
            }
        }
        serde_path_to_error::deserialize(de).map_err(|e| ModelError::Invalid {
            issues: vec![issue_from_path(e.path(), toml_message(e.inner(), text))],
        })
    }

    /// Parses a JSON model (file contents or the Python builder's dict serialised to JSON).
    pub fn from_json(text: &str) -> Result<Self, ModelError> {
        if let Ok(value) = serde_json::from_str::<serde_json::Value>(text) {
            let mut issues = Vec::new();
            precheck::json_document(&value, &mut issues);
            if !issues.is_empty() {
                return Err(ModelError::Invalid { issues });
            }
        }
        let mut de = serde_json::Deserializer::from_str(text);
        let spec: Self = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let inner = e.inner();
            if inner.is_syntax() || inner.is_eof() {
                ModelError::Syntax {
                    format: "JSON",
                    message: inner.to_string(),
                }
            } else {
                ModelError::Invalid {
                    issues: vec![issue_from_path(e.path(), strip_json_position(inner))],
                }
            }
        })?;
        de.end().map_err(|e| ModelError::Syntax {
            format: "JSON",
            message: e.to_string(),
        })?;
        Ok(spec)
    }

    /// Serialises the spec as pretty JSON (what the Python side receives as a dict).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Serialises the spec as TOML text.
    pub fn to_toml(&self) -> Result<String, String> {
        toml::to_string_pretty(self).map_err(|e| e.to_string())
    }

    /// The JSON Schema of the model file, as pretty-printed JSON.
    pub fn json_schema() -> String {
        let schema = schemars::schema_for!(ModelSpec);
        serde_json::to_string_pretty(&schema).unwrap_or_default()
    }
}

/// One line: the parser's message and where it is ("line 9, column 9").
fn toml_message(e: &toml::de::Error, text: &str) -> String {
    let message = e.message().trim().replace('\n', " ");
    match e.span() {
        Some(span) => {
            let before = &text[..span.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
            format!("{message} (line {line}, column {column})")
        }
        None => message,
    }
}

fn issue_from_path(path: &serde_path_to_error::Path, message: String) -> Issue {
    let p = path.to_string();
    let outer = if p == "." { String::new() } else { p };
    // A message may carry a path inside a tagged variant, and a position after it.
    let (inner, rest) = match message.find(tagged::PATH_MARK) {
        Some(start) => match tagged::split_nested(&message[start..]) {
            Some((inner, rest)) => (inner.to_string(), format!("{}{rest}", &message[..start])),
            None => (String::new(), message.clone()),
        },
        None => (String::new(), message.clone()),
    };
    let path = match (outer.is_empty(), inner.is_empty()) {
        (_, true) => outer,
        (true, false) => inner,
        (false, false) => format!("{outer}.{inner}"),
    };
    Issue {
        path: precheck::printable(&path),
        message: precheck::printable(&plain_types(&rest)),
    }
}

/// Replaces Rust type names in serde messages with words an engineer reads.
fn plain_types(message: &str) -> String {
    let mut out = message
        .replace("expected f64", "expected a number")
        .replace("expected usize", "expected a whole number ≥ 0")
        .replace("expected u32", "expected a whole number ≥ 0")
        .replace(" as i128", "")
        .replace("expected a string", "expected text");
    // "expected struct ContactSpec" → "expected a table"
    while let Some(i) = out.find("expected struct ") {
        let start = i + "expected ".len();
        let end = out[start + "struct ".len()..]
            .find(|c: char| !c.is_alphanumeric() && c != '_')
            .map_or(out.len(), |j| start + "struct ".len() + j);
        out.replace_range(start..end, "a table");
    }
    out
}

/// serde_json appends " at line L column C" to data errors; for a dict coming from Python the
/// position is meaningless, and the field path already locates the problem.
fn strip_json_position(e: &serde_json::Error) -> String {
    let s = e.to_string();
    match s.rfind(" at line ") {
        Some(i) => s[..i].to_string(),
        None => s,
    }
}
