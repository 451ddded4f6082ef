//! YAML parsing of specs and design files (the only module that uses serde_yaml).
