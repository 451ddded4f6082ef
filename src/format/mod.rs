//! File formats: YAML parsing (`yaml/`, the only module that touches serde_yaml) and the
//! typed design record (`design`) that writes and reads `design.yaml`; bench records
//! (`record`, CSV under a JSON header).

pub mod design;
pub mod record;
pub mod yaml;
