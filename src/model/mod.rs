//! The gyro and its loop (paper, eqs. 1-4), the catalog (Table 1), and the test bench
//! and ADC physics (eqs. 6-7, Table 2).

pub mod controller;
pub mod lti;
mod rate_sensor;
pub use controller::{Controller, LoopParams, Structure};
pub use rate_sensor::*;

pub mod adc;
pub mod bench;
pub mod bench_plan;
pub mod bench_record;
pub mod bench_sim;
pub mod catalog;
pub mod realization;
pub mod testbench;
pub mod tustin;
pub mod unit;
