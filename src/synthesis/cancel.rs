//! Cancelling a synthesis in flight (a sweep stopped by a signal must exit within seconds,
//! and one synthesis can take minutes), by `crate::util::cancel`: the optimizer's loops and
//! the robust-box verification (`verify::robust`, one point per plant) are its points. The
//! checks have no other effect: results are the same as `synthesize_with`'s.

use super::{synthesize_with, Settings, Synthesis};
use crate::spec::Spec;
use crate::util::cancel::run_cancellable;

/// A cancellation point of the optimizer's loops (see `crate::util::cancel`).
pub(super) fn point() {
    crate::util::cancel::point();
}

/// As [`synthesize_with`], but None as soon as `cancelled()` (polled in the optimizer's
/// loops, every few milliseconds) returns true. A panic of the synthesis is passed on.
pub fn synthesize_cancellable(
    spec: &Spec,
    settings: &Settings,
    cancelled: fn() -> bool,
) -> Option<Synthesis> {
    // The check is installed on the thread that runs the synthesis.
    super::on_pool(|| run_cancellable(cancelled, || synthesize_with(spec, settings)))
}
