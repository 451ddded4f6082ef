//! dtg-synth: synthesis and verification of the rebalance loops of dynamically tuned
//! gyroscopes working as two-axis rate sensors.
//!
//! Layers, lowest first; a module imports only from layers below it (`tests/layering.rs`):
//! `util` -> `model` -> `spec` -> `verify` -> `synthesis` -> `calibrate` -> `format` ->
//! `report`, `sweep` -> `output`; the `dtg-synth` binary sits on top. docs/development.md
//! ("Architecture") says what each layer owns.
//!
//! The common path, re-exported here: read a spec ([`read_spec`]), [`synthesize`] it,
//! [`verify`] a loop and [`check`] it against the spec's [`Requirements`], or run the
//! whole job with its files ([`run_spec`]).

// `!(x > 0.0)` is how this crate says "not positive, or NaN": deliberate, not a slip.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// Functions stay short (default limit, 100 lines); `.ci/run` denies warnings.
#![warn(clippy::too_many_lines)]
pub mod calibrate;
pub mod format;
pub mod model;
pub mod output;
pub mod report;
pub mod spec;
pub mod sweep;
pub mod synthesis;
pub mod util;
pub mod verify;

pub use format::yaml::{read_design, read_spec};
pub use output::{run_spec, RunError};
pub use spec::{DesignFile, InputError, Requirement, Requirements, Spec, SpecError};
pub use synthesis::{synthesize, Synthesis};
pub use verify::checks::{check, Check};
pub use verify::{verify, Metrics};
