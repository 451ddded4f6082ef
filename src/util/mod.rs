//! Building blocks with no domain knowledge: number formatting, polynomials, atomic file
//! writes.

pub mod cancel;
pub mod conic;
pub mod fmt;
pub mod io;
pub mod poly;
pub mod rng;
pub mod shell;
pub mod roots;
