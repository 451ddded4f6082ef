//! dtg-synth: synthesis and verification of the rebalance loops of dynamically tuned
//! gyroscopes working as two-axis rate sensors.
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
