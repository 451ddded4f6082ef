//! dtg-synth: synthesis and verification of the rebalance loops of dynamically tuned
//! gyroscopes working as two-axis rate sensors.

// `!(x > 0.0)` is how this crate says "not positive, or NaN": deliberate, not a slip.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
pub mod analysis;
pub mod catalog;
pub mod checks;
pub mod compensator;
pub mod io;
pub mod model;
pub mod paper;
pub mod plots;
pub mod poly;
pub mod report;
pub mod results_index;
pub mod robust;
pub mod spec;
pub mod sweep;
pub mod synth_output;
pub mod synthesis;
pub mod testbench;
pub mod yaml;
