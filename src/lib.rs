//! dtg-synth: synthesis and verification of the rebalance loops of dynamically tuned
//! gyroscopes working as two-axis rate sensors.
pub mod catalog;
pub mod model;
pub mod poly;
pub mod spec;
pub mod testbench;
pub mod yaml;
