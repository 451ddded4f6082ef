//! Cooperative cancellation of long computations (a sweep stopped by a signal must exit
//! within seconds, and one synthesis, with its robust-box verification, can take minutes).
//! [`run_cancellable`] installs a check for the thread it runs on; long loops call
//! [`point`], which unwinds out of the computation (`resume_unwind`, no panic message) once
//! the check says so. The unwinding is caught at once by `run_cancellable`: nothing outside
//! sees it. Without an installed check, [`point`] does nothing, so results are the same.

use std::cell::Cell;

thread_local! {
    static CHECK: Cell<Option<fn() -> bool>> = const { Cell::new(None) };
}

/// The payload of the unwinding.
struct Cancelled;

/// A cancellation point: unwind out of the computation if its check says so.
pub fn point() {
    if CHECK.get().is_some_and(|cancelled| cancelled()) {
        std::panic::resume_unwind(Box::new(Cancelled));
    }
}

/// `f()`, or None as soon as `cancelled()` (polled at every [`point`]) returns true. A
/// panic of `f` is passed on.
pub fn run_cancellable<T>(cancelled: fn() -> bool, f: impl FnOnce() -> T) -> Option<T> {
    let prev = CHECK.replace(Some(cancelled));
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
    CHECK.set(prev);
    match r {
        Ok(v) => Some(v),
        Err(p) if p.is::<Cancelled>() => None,
        Err(p) => std::panic::resume_unwind(p),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cancels_at_a_point_and_passes_results_through() {
        assert_eq!(run_cancellable(|| false, || 7), Some(7));
        let r: Option<()> = run_cancellable(
            || true,
            || {
                point();
                unreachable!("cancelled at the point");
            },
        );
        assert_eq!(r, None);
        // no check installed outside: a point is a no-op
        point();
    }
}
