//! File formats: YAML parsing (the only module that touches serde_yaml).

pub mod yaml;
pub mod design;
