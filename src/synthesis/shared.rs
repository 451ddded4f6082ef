//! Syntheses that share their loop search (a sweep's specs): specs with the same
//! [`search_key`] differ only in what the search does not read (with a compensator, the
//! cross-error limit), so the search runs once for them and each is finished on its own
//! (`LoopSearch::finish`). The results are those of `synthesize_with`, bit for bit: the
//! search is a function of the key alone, the finish of the search and the spec.
//!
//! Only keys that two or more of the specs given have are kept, each until its last spec
//! is finished: memory stays that of the searches in flight. A spec whose key is being
//! searched by another thread at that moment runs its own search instead of waiting (no
//! thread ever blocks on another, inside or outside rayon's pool).

use super::search::{search_key, LoopSearch};
use super::{Settings, Synthesis};
use crate::spec::Spec;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// The shared searches of a set of specs (see the module's text).
pub struct SharedSearches<'a> {
    settings: &'a Settings,
    slots: Mutex<HashMap<String, Slot<'a>>>,
}

struct Slot<'a> {
    /// Specs of this key not finished yet.
    remaining: usize,
    search: State<'a>,
}

enum State<'a> {
    Absent,
    Running,
    Done(Arc<LoopSearch<'a>>),
}

impl<'a> SharedSearches<'a> {
    /// For the specs that will be synthesized (each once), with these settings.
    pub fn new(settings: &'a Settings, specs: impl IntoIterator<Item = &'a Spec>) -> Self {
        let mut counts: HashMap<String, usize> = HashMap::new();
        for s in specs {
            *counts.entry(search_key(s)).or_default() += 1;
        }
        let slots = counts
            .into_iter()
            .filter(|&(_, n)| n >= 2)
            .map(|(k, n)| {
                let slot = Slot {
                    remaining: n,
                    search: State::Absent,
                };
                (k, slot)
            })
            .collect();
        Self {
            settings,
            slots: Mutex::new(slots),
        }
    }

    /// Keys with two or more specs (each searched once, unless two of its specs run at
    /// the same moment), before any is finished.
    pub fn shared_keys(&self) -> usize {
        self.lock().len()
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<String, Slot<'a>>> {
        // Nothing panics while the lock is held: a poisoned lock holds consistent data.
        self.slots.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// The synthesis of `spec` (as `synthesize_with(spec, settings)`), its search shared.
    pub fn synthesize(&self, spec: &'a Spec) -> Synthesis {
        let key = search_key(spec);
        // The lock is held for the look-up alone (a guard in a `match` scrutinee would
        // live through every arm, a whole search among them).
        let take = {
            let mut slots = self.lock();
            match slots.get_mut(&key) {
                None => Take::Unshared,
                Some(slot) => match &slot.search {
                    State::Done(s) => Take::Shared(s.clone()),
                    State::Running => Take::Alone,
                    State::Absent => {
                        slot.search = State::Running;
                        Take::Search
                    }
                },
            }
        };
        let result = match take {
            Take::Unshared => return LoopSearch::run(spec, self.settings).finish(spec),
            Take::Alone => LoopSearch::run(spec, self.settings).finish(spec),
            Take::Shared(s) => s.finish(spec),
            Take::Search => self.search(&key, spec).finish(spec),
        };
        // This spec of the key is done (whichever search it used).
        let mut slots = self.lock();
        if let Some(slot) = slots.get_mut(&key) {
            slot.remaining -= 1;
            if slot.remaining == 0 {
                slots.remove(&key);
            }
        }
        result
    }

    /// Run the search of `key`, which this thread marked running, and keep it. Unwinding
    /// out (a cancelled or failed search) leaves the key free for its next spec.
    fn search(&self, key: &str, spec: &'a Spec) -> Arc<LoopSearch<'a>> {
        struct Release<'s, 'a>(&'s SharedSearches<'a>, &'s str);
        impl Drop for Release<'_, '_> {
            fn drop(&mut self) {
                if let Some(slot) = self.0.lock().get_mut(self.1) {
                    if matches!(slot.search, State::Running) {
                        slot.search = State::Absent;
                    }
                }
            }
        }
        let guard = Release(self, key);
        let s = Arc::new(LoopSearch::run(spec, self.settings));
        if let Some(slot) = self.lock().get_mut(key) {
            slot.search = State::Done(s.clone());
        }
        drop(guard);
        s
    }
}

/// What a spec of a shared key does with the key's slot.
enum Take<'a> {
    /// No other spec has the key.
    Unshared,
    /// Another thread is searching the key: search alone.
    Alone,
    /// Search and keep the result for the key's other specs.
    Search,
    /// The key's search, done.
    Shared(Arc<LoopSearch<'a>>),
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::{Requirement, Requirements};
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    use std::sync::OnceLock;

    static SHARED: OnceLock<SharedSearches<'static>> = OnceLock::new();
    static CHECKS: AtomicUsize = AtomicUsize::new(0);
    static HELD: AtomicBool = AtomicBool::new(false);

    /// The cancellation check, called at the searches' cancellation points (on any
    /// thread): notes whether the slots' lock is held there; never cancels.
    fn note_lock() -> bool {
        if let Some(s) = SHARED.get() {
            CHECKS.fetch_add(1, Ordering::Relaxed);
            if s.slots.try_lock().is_err() {
                HELD.store(true, Ordering::Relaxed);
            }
        }
        false
    }

    #[test]
    fn no_search_runs_under_the_lock() {
        let spec = |bw: f64| -> &'static Spec {
            let mut r = Requirements::default();
            r.set_limit(Requirement::BandwidthHz, Some(bw));
            r.set_limit(Requirement::PhaseMarginDeg, Some(40.0));
            r.set_limit(Requirement::CrossErrorPct, Some(8.0));
            Box::leak(Box::new(crate::synthesis::tests::mg4_with("lock", r)))
        };
        // A key of its own (searched alone) and a key of two specs (searched once, shared).
        let (alone, pair) = (spec(40.0), spec(60.0));
        let settings: &'static Settings = Box::leak(Box::new(Settings::default()));
        let shared = SHARED.get_or_init(|| SharedSearches::new(settings, [alone, pair, pair]));
        assert_eq!(shared.shared_keys(), 1);
        for s in [alone, pair, pair] {
            let done = crate::util::cancel::run_cancellable(note_lock, || shared.synthesize(s));
            assert!(done.is_some());
        }
        assert!(
            CHECKS.load(Ordering::Relaxed) > 0,
            "no cancellation point reached"
        );
        assert!(
            !HELD.load(Ordering::Relaxed),
            "a search ran holding the slots' lock"
        );
        assert_eq!(
            shared.shared_keys(),
            0,
            "every key released after its last spec"
        );
    }
}
