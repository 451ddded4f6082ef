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

/// The check installed on this thread (None outside `run_cancellable`): what work handed
/// to other threads carries with [`with_check`].
pub fn installed() -> Option<fn() -> bool> {
    CHECK.get()
}

/// `f()` with `check` installed on this thread, the previous one restored afterwards (also
/// when `f` unwinds). A cancellation unwinds on through the caller, as a panic of work on
/// another thread does in rayon, to the `run_cancellable` that installed the check.
pub fn with_check<T>(check: Option<fn() -> bool>, f: impl FnOnce() -> T) -> T {
    struct Restore(Option<fn() -> bool>);
    impl Drop for Restore {
        fn drop(&mut self) {
            CHECK.set(self.0);
        }
    }
    let _restore = Restore(CHECK.replace(check));
    f()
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

    #[test]
    fn a_check_carried_to_another_thread_cancels_there() {
        let r: Option<()> = run_cancellable(
            || true,
            || {
                let check = installed();
                let joined =
                    std::thread::scope(|s| s.spawn(move || with_check(check, point)).join());
                // the other thread unwound with the cancellation: pass it on
                if let Err(p) = joined {
                    std::panic::resume_unwind(p);
                }
                unreachable!("cancelled on the other thread");
            },
        );
        assert_eq!(r, None);
        // restored after the unwinding
        assert!(installed().is_none());
        assert_eq!(with_check(None, || 3), 3);
    }
}
