//! Rotary-vibration test bench and ADC plan (paper, second half: eqs. 5-7, Table 2,
//! conclusions), under one path for its callers:
//! 1. [`suspension`] (`model::bench`): the bench's elastic suspension (eq. 7) and its
//!    linear stiffnesses, next to the paper's stated figures ([`paper_stated`]).
//! 2. [`table2`] (`model::adc`): the ADC modules of Table 2 as data.
//! 3. [`bench_plan`] (`model::bench_plan`): rate amplitudes, voltages, required ADC
//!    resolution and qualifying modules for a loop at a list of frequencies.

pub use super::adc::{table2, AdcModule};
pub use super::bench::{
    compare_with_paper, inertia_for_frequency, natural_frequency_hz, paper_example, paper_stated,
    suspension, StatedComparison, SuspensionInputs, SuspensionResult, SuspensionStated,
    STEEL_50KHFA_YOUNGS_PA, STEEL_POISSON,
};
pub use super::bench_plan::{
    bench_plan, paper_cross_voltage_v, BenchOptions, BenchPlan, BenchPoint, BenchSummary,
    ModuleQualification, RateLimit,
};
