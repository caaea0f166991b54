//! Constraints on the interface, each with its own trial/commit state, acting on the elements
//! through [`crate::element::InterfaceTerms`]: today the non-penetration of the layers.

pub mod contact;

pub use contact::{Contact, ContactPoint, ElementContact, UzawaStatus};
