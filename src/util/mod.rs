//! Building blocks with no domain knowledge: number formatting, polynomials, atomic file
//! writes, quoting of text for generated files and terminals.

pub mod cancel;
pub mod conic;
pub mod fmt;
pub mod io;
pub mod poly;
pub mod quote;
pub mod rng;
pub mod roots;
