//! File formats: YAML parsing (`yaml/`, the only module that touches serde_yaml), the
//! typed design record (`design`) that writes and reads `design.yaml`, bench records
//! (`record`, CSV under a JSON header), the calibrated unit file (`unit_record`), and the
//! exports of a design to python-control, MATLAB and JSON state space (`export`).

pub mod controller;
pub mod design;
pub mod electronics;
pub mod export;
pub mod record;
pub mod sampling;
pub mod unit_record;
pub mod yaml;
