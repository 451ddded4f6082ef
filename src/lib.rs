//! dtg-synth: synthesis and verification of the rebalance loops of dynamically tuned
//! gyroscopes working as two-axis rate sensors.
//!
//! Layers, lowest first; a module imports only from layers below it (`tests/layering.rs`):
//! `util` -> `model` -> `spec` -> `verify` -> `synthesis` -> `format` -> `report`, `sweep`
//! -> `output`; the `dtg-synth` binary sits on top.

// `!(x > 0.0)` is how this crate says "not positive, or NaN": deliberate, not a slip.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
pub mod format;
pub mod model;
pub mod output;
pub mod report;
pub mod spec;
pub mod sweep;
pub mod synthesis;
pub mod util;
pub mod verify;
