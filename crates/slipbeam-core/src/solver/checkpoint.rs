//! Restart: the state of a staged run at the end of one of its stages, to continue from there
//! later ([`crate::resume`]), bit for bit as the run would have gone on.
//!
//! A checkpoint holds what a run changes: every element's committed state (sections with their
//! fibres and creep histories, connectors, the slab's and the connectors' joining offsets, the
//! stress-free strains and the time step), the contact points with their multipliers, and the
//! driver's state at the stage boundary (displacements, held loads, imposed strains, the time,
//! the age at which the slab was joined, the code's shrinkage), with the model file it belongs
//! to and the mesh, which the continuing model must match. It is written with `postcard`, a
//! compact binary form that keeps every number's bits (docs/dependencies.md), after a header
//! naming the format and the program's version; a checkpoint of another version is refused.

use super::assembly::Structure;
use crate::constraint::Contact;
use crate::element::Element;
use serde::{Deserialize, Serialize};

/// The first bytes of a checkpoint file (then the version and a newline).
pub const MAGIC: &[u8] = b"slipbeam checkpoint 1\n";

/// A staged run at the end of a stage.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Checkpoint {
    /// The program version that wrote it.
    pub version: String,
    /// The model file as JSON (set by [`crate::run_saving`]).
    pub spec: String,
    /// The stage (0-based) at whose end the state was taken.
    pub stage: usize,
    /// The name of that stage.
    pub stage_name: String,
    /// The steps the run had stored up to there.
    pub steps: usize,
    /// The nodes' positions [mm]: the continuing model's mesh must be this one.
    pub node_x: Vec<f64>,
    pub(super) refined: Vec<usize>,
    pub(super) elements: Vec<Element>,
    pub(super) contact: Contact,
    pub(super) run: RunState,
}

/// The driver's state at a stage boundary (λ = 0, the stage's loads held).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub(super) struct RunState {
    pub u: Vec<f64>,
    pub held: Vec<f64>,
    pub slab: bool,
    pub imposed_held: [[f64; 2]; 3],
    pub time: f64,
    pub slab_joined: Option<f64>,
    pub shrinkage: f64,
}

/// A checkpoint that cannot be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CheckpointError {
    /// Not a checkpoint, or damaged.
    #[error("not a slipbeam checkpoint, or a damaged one: {0}")]
    Unreadable(String),
    /// The state could not be encoded.
    #[error("the checkpoint could not be encoded: {0}")]
    Unwritable(String),
    /// Written by another version of the program.
    #[error(
        "the checkpoint was written by slipbeam {found}; this is {expected}: run the model again with this version"
    )]
    Version {
        /// The checkpoint's version.
        found: String,
        /// This program's.
        expected: String,
    },
}

impl Checkpoint {
    pub(super) fn take(
        st: &Structure,
        run: RunState,
        stage: usize,
        stage_name: &str,
        steps: usize,
        refined: &[usize],
    ) -> Self {
        Self {
            version: env!("CARGO_PKG_VERSION").to_string(),
            spec: String::new(),
            stage,
            stage_name: stage_name.to_string(),
            steps,
            node_x: st.node_x.clone(),
            refined: refined.to_vec(),
            elements: st.elements.clone(),
            contact: st.contact.clone(),
            run,
        }
    }

    /// The checkpoint as the bytes of a file: [`MAGIC`], the version and a newline, then the
    /// postcard encoding.
    pub fn to_bytes(&self) -> Result<Vec<u8>, CheckpointError> {
        let mut out = MAGIC.to_vec();
        out.extend(format!("{}\n", self.version).into_bytes());
        let body = postcard::to_stdvec(self).map_err(|e| CheckpointError::Unwritable(e.to_string()))?;
        out.extend(body);
        Ok(out)
    }

    /// Reads the bytes of a checkpoint file.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, CheckpointError> {
        let rest = bytes
            .strip_prefix(MAGIC)
            .ok_or_else(|| CheckpointError::Unreadable("it does not start with the checkpoint header".into()))?;
        let end = rest
            .iter()
            .position(|&b| b == b'\n')
            .ok_or_else(|| CheckpointError::Unreadable("the header has no version".into()))?;
        let found = String::from_utf8_lossy(&rest[..end]).into_owned();
        let expected = env!("CARGO_PKG_VERSION");
        if found != expected {
            return Err(CheckpointError::Version {
                found,
                expected: expected.to_string(),
            });
        }
        let (c, left) =
            postcard::take_from_bytes(&rest[end + 1..]).map_err(|e| CheckpointError::Unreadable(e.to_string()))?;
        if !left.is_empty() {
            return Err(CheckpointError::Unreadable(format!(
                "{} bytes follow the checkpoint",
                left.len()
            )));
        }
        Ok(c)
    }
}
