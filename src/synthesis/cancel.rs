//! Cancelling a synthesis in flight (a sweep stopped by a signal must exit within seconds,
//! and one synthesis can take minutes). [`synthesize_cancellable`] installs a check for the
//! thread it runs on; the optimizer's loops call [`point`], which unwinds out of the
//! synthesis (`resume_unwind`, no panic message) once the check says so. The unwinding is
//! caught at once by `synthesize_cancellable`: nothing outside sees it. The checks have no
//! other effect: results are the same as `synthesize_with`'s.

use super::{synthesize_with, Settings, Synthesis};
use crate::spec::Spec;
use std::cell::Cell;

thread_local! {
    static CHECK: Cell<Option<fn() -> bool>> = const { Cell::new(None) };
}

/// The payload of the unwinding.
struct Cancelled;

/// A cancellation point: unwind out of the synthesis if its check says so.
pub(super) fn point() {
    if CHECK.get().is_some_and(|cancelled| cancelled()) {
        std::panic::resume_unwind(Box::new(Cancelled));
    }
}

/// As [`synthesize_with`], but None as soon as `cancelled()` (polled in the optimizer's
/// loops, every few milliseconds) returns true. A panic of the synthesis is passed on.
pub fn synthesize_cancellable(
    spec: &Spec,
    settings: &Settings,
    cancelled: fn() -> bool,
) -> Option<Synthesis> {
    let prev = CHECK.replace(Some(cancelled));
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        synthesize_with(spec, settings)
    }));
    CHECK.set(prev);
    match r {
        Ok(s) => Some(s),
        Err(p) if p.is::<Cancelled>() => None,
        Err(p) => std::panic::resume_unwind(p),
    }
}
