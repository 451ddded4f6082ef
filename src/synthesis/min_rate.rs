//! The lowest sample rate at which a spec can still be met, for a given delay and
//! discretization: a coarse log scan from just above the lowest valid rate (the Nyquist
//! frequency above the required bandwidth and the cross-error frequencies) up to a top,
//! stopped at the first rate met, then a bisection in log rate between that rate and the
//! scan's rate below it, to a relative resolution.
//!
//! Feasibility is not monotone in the rate (near Nyquist the nutation mode aliases), so
//! the answer is the lowest rate met *on the scan* refined by the bisection: a window of
//! feasibility narrower than a scan step below it can be missed, and inside the bracket
//! the bisection keeps the met end. [`min_rate`] is generic over the feasibility function
//! (tested on synthetic ones); [`min_rate_of_spec`] runs it on the synthesis.

use super::sampled::search_with_memo;
use super::sampled_judge::Judged;
use super::search::LoopSearch;
use super::{on_pool, Settings, Synthesis};
use crate::spec::sampling::{Discretization, Sampling};
use crate::spec::{cross_report_freqs, Requirement, Spec};
use std::collections::HashMap;
use std::sync::Mutex;

/// Where and how finely the rate is searched.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateSearch {
    /// The scan's first rate, Hz (just above the lowest valid one).
    pub from_hz: f64,
    /// The scan's last rate, Hz: the answer is "not met up to this rate" beyond it.
    pub top_hz: f64,
    /// Scan rates per decade (log-spaced; the top is always scanned).
    pub scan_per_decade: f64,
    /// The bisection stops when the bracket's upper end is within this fraction above its
    /// lower end (0.005: 0.5 % of the rate).
    pub resolution: f64,
    /// Rates evaluated at once (in parallel) per round of the scan and of the refinement.
    pub per_round: usize,
}

/// Default top of the scan, Hz: the rate the paper asks of the bench's ADC.
pub const DEFAULT_TOP_HZ: f64 = 200e3;
/// Default scan density, rates per decade (a step of 33 %).
pub const DEFAULT_SCAN_PER_DECADE: f64 = 8.0;
/// Default resolution of the bisection, relative to the rate.
pub const DEFAULT_RESOLUTION: f64 = 0.005;
/// Default rates per round: two, one per core of a small machine (a bracket shrinks 3×
/// per round instead of 2×).
pub const DEFAULT_PER_ROUND: usize = 2;

/// One rate tried, in the order tried.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Probe {
    pub rate_hz: f64,
    pub met: bool,
    /// A scan rate (else a bisection step).
    pub scan: bool,
}

/// The answer of a search; `T` is what the feasibility function returns with its verdict
/// (the synthesis at that rate).
#[derive(Debug, Clone)]
pub enum MinRate<T> {
    /// Met at `rate_hz` (`at`), the lowest rate met found; not met at `below` (the
    /// bracket's lower end, within the resolution), or None when `rate_hz` is the scan's
    /// first rate (nothing valid below it was tried).
    Met {
        rate_hz: f64,
        at: T,
        below: Option<(f64, T)>,
    },
    /// Not met at any rate of the scan, up to the top (`at_top`: the outcome there).
    NotMet { top_hz: f64, at_top: T },
}

/// A search with every rate it tried.
#[derive(Debug, Clone)]
pub struct MinRateSearch<T> {
    pub search: RateSearch,
    pub outcome: MinRate<T>,
    pub probes: Vec<Probe>,
}

/// Why a search cannot start.
#[derive(Debug, Clone, PartialEq)]
pub enum RateSearchError {
    /// The top is not above the scan's first rate.
    TopTooLow { from_hz: f64, top_hz: f64 },
    /// A rate, density or resolution that is not a finite positive number.
    NotPositive(&'static str, f64),
}

impl std::fmt::Display for RateSearchError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use crate::util::fmt::sig_trimmed as sig;
        match self {
            RateSearchError::TopTooLow { from_hz, top_hz } => write!(
                f,
                "the top rate {} Hz is not above the lowest valid rate {} Hz",
                sig(*top_hz, 6),
                sig(*from_hz, 6)
            ),
            RateSearchError::NotPositive(what, x) => {
                write!(f, "{what} must be a finite number > 0, found {x}")
            }
        }
    }
}

impl std::error::Error for RateSearchError {}

impl RateSearch {
    /// The scan's rates: log-spaced from `from_hz` to `top_hz`, both included, about
    /// `scan_per_decade` per decade.
    pub fn scan_rates(&self) -> Vec<f64> {
        let decades = (self.top_hz / self.from_hz).log10();
        let n = (decades * self.scan_per_decade).ceil().max(1.0) as usize;
        (0..=n)
            .map(|i| {
                if i == n {
                    self.top_hz
                } else {
                    self.from_hz * 10f64.powf(decades * i as f64 / n as f64)
                }
            })
            .collect()
    }

    fn check(&self) -> Result<(), RateSearchError> {
        for (what, x) in [
            ("the lowest rate", self.from_hz),
            ("the top rate", self.top_hz),
            ("the scan density", self.scan_per_decade),
            ("the resolution", self.resolution),
        ] {
            if !(x.is_finite() && x > 0.0) {
                return Err(RateSearchError::NotPositive(what, x));
            }
        }
        if self.top_hz <= self.from_hz {
            return Err(RateSearchError::TopTooLow {
                from_hz: self.from_hz,
                top_hz: self.top_hz,
            });
        }
        Ok(())
    }
}

/// The lowest rate at which `feasible(rate)` holds, found by a scan up from
/// `search.from_hz` that stops at the first rate met, then a search in log rate between
/// it and the scan's rate below it until they are within `search.resolution`: each round
/// of the scan takes the next `search.per_round` rates, each round of the refinement
/// `per_round` rates evenly spaced in log inside the bracket (1: a bisection), evaluated
/// in parallel (rayon); the lowest rate met of a round and the rate below it are the next
/// bracket. The rates tried depend on `per_round`, not on the number of threads.
/// `feasible` returns its verdict and what it found at that rate.
pub fn min_rate<T: Send>(
    search: &RateSearch,
    feasible: impl Fn(f64) -> (bool, T) + Sync,
) -> Result<MinRateSearch<T>, RateSearchError> {
    use rayon::prelude::*;
    search.check()?;
    let k = search.per_round.max(1);
    let mut probes = Vec::new();
    // Evaluate `rates` (ascending) in parallel: the lowest met with its outcome, and the
    // highest rate below it (or below all) not met, with its outcome.
    let mut round = |rates: Vec<f64>, scan: bool| {
        let out: Vec<(f64, bool, T)> = rates
            .into_par_iter()
            .map(|r| {
                let (met, t) = feasible(r);
                (r, met, t)
            })
            .collect();
        probes.extend(
            out.iter()
                .map(|&(rate_hz, met, _)| Probe { rate_hz, met, scan }),
        );
        let mut miss = None;
        for (r, met, t) in out {
            if met {
                return (miss, Some((r, t)));
            }
            miss = Some((r, t));
        }
        (miss, None)
    };
    let mut last_miss: Option<(f64, T)> = None;
    let mut first_met: Option<(f64, T)> = None;
    for chunk in search.scan_rates().chunks(k) {
        let (miss, met) = round(chunk.to_vec(), true);
        if miss.is_some() {
            last_miss = miss;
        }
        if met.is_some() {
            first_met = met;
            break;
        }
    }
    let Some((mut hi, mut at)) = first_met else {
        let (top_hz, at_top) = last_miss.expect("the scan has at least two rates");
        return Ok(MinRateSearch {
            search: *search,
            outcome: MinRate::NotMet { top_hz, at_top },
            probes,
        });
    };
    let Some((mut lo, mut below)) = last_miss else {
        return Ok(MinRateSearch {
            search: *search,
            outcome: MinRate::Met {
                rate_hz: hi,
                at,
                below: None,
            },
            probes,
        });
    };
    while hi > lo * (1.0 + search.resolution) {
        let ratio = hi / lo;
        let rates = (1..=k)
            .map(|i| lo * ratio.powf(i as f64 / (k + 1) as f64))
            .collect();
        let (miss, met) = round(rates, false);
        if let Some(m) = miss {
            (lo, below) = m;
        }
        if let Some(m) = met {
            (hi, at) = m;
        }
    }
    Ok(MinRateSearch {
        search: *search,
        outcome: MinRate::Met {
            rate_hz: hi,
            at,
            below: Some((lo, below)),
        },
        probes,
    })
}

/// The lowest valid rate of `spec` with `discretization`, Hz: twice the highest of the
/// required bandwidth, the cross-error frequencies and a prewarp frequency (the Nyquist
/// frequency must be above each: `Sampling::check`).
pub fn lowest_valid_rate_hz(spec: &Spec, discretization: Discretization) -> f64 {
    let req = &spec.requirements;
    let highest = cross_report_freqs(req)
        .into_iter()
        .chain(req.limit(Requirement::BandwidthHz))
        .chain(discretization.prewarp_hz())
        .fold(0.0, f64::max);
    2.0 * highest
}

/// The scan's first rate for `spec`: the lowest valid rate raised by the resolution (the
/// Nyquist frequency must be strictly above it), at least [`crate::spec::sampling::RATE`]'s
/// lower end.
pub fn first_rate_hz(spec: &Spec, discretization: Discretization, resolution: f64) -> f64 {
    (lowest_valid_rate_hz(spec, discretization) * (1.0 + resolution))
        .max(crate::spec::sampling::RATE.lo)
}

/// [`min_rate`] on the synthesis: at each rate, `spec` with `sampling: {rate, delay_samples,
/// discretization}` synthesized with `settings` (with `direct`, C(z) searched at that
/// rate); met when the synthesis meets the spec on the sampled loop, with its compensator
/// designed there when the spec has one (`Synthesis::met`). A rate that `Sampling::check`
/// refuses (above its range) is not met.
///
/// The analog search, which does not read the sampling, is run once for all rates. Where
/// the verdict is the loop's alone (no compensator, no tolerance box), a rate's search
/// stops at its first met design (the whole search's verdict, `sampled::search`), and the
/// rate found is then synthesized in full from the designs its stopped search judged
/// (`sampled::search_with_memo`: the same synthesis, without judging them again): every
/// outcome is the synthesis at its rate.
pub fn min_rate_of_spec(
    spec: &Spec,
    delay_samples: usize,
    discretization: Discretization,
    search: &RateSearch,
    settings: &Settings,
) -> Result<MinRateSearch<Option<Synthesis>>, RateSearchError> {
    search.check()?;
    let bw = spec.requirements.limit(Requirement::BandwidthHz);
    let freqs = cross_report_freqs(&spec.requirements);
    let analog = on_pool(|| LoopSearch::run_analog(spec, settings).partial().clone());
    let verdict_is_the_loops = spec.compensator.is_none() && spec.tolerances.is_none();
    let at_rate = |rate_hz: f64| {
        let sampling = Sampling {
            rate_hz,
            delay_samples,
            discretization,
        };
        sampling.check(bw, &freqs).ok()?;
        Some(Spec {
            sampling: Some(sampling),
            ..spec.clone()
        })
    };
    // The designs judged at each met rate (by the rate's bits), for the full synthesis.
    let memos = Mutex::new(HashMap::new());
    let mut found = min_rate(search, |rate_hz| {
        let Some(at) = at_rate(rate_hz) else {
            return (false, None);
        };
        if !verdict_is_the_loops {
            let r =
                on_pool(|| LoopSearch::run_from(&at, settings, Some(&analog), false).finish(&at));
            return (r.met, Some(r));
        }
        let (r, memo) = on_pool(|| loop_search(&at, settings, &analog, true, Judged::new()));
        if r.met {
            memos
                .lock()
                .expect("no panic holding it")
                .insert(rate_hz.to_bits(), memo);
        }
        (r.met, Some(r))
    })?;
    if verdict_is_the_loops {
        if let MinRate::Met { rate_hz, at, .. } = &mut found.outcome {
            let memo = memos
                .into_inner()
                .expect("no panic holding it")
                .remove(&rate_hz.to_bits())
                .unwrap_or_default();
            *at = at_rate(*rate_hz)
                .map(|s| on_pool(|| loop_search(&s, settings, &analog, false, memo).0));
        }
    }
    Ok(found)
}

/// The synthesis of `at` (sampled, no compensator: `LoopSearch::run_from`'s) from the
/// analog optimum `analog` and the designs of `memo`, and the designs it judged.
fn loop_search(
    at: &Spec,
    settings: &Settings,
    analog: &Synthesis,
    stop_at_met: bool,
    memo: Judged,
) -> (Synthesis, Judged) {
    let s = at.sampling.expect("a sampled spec");
    let (found, memo) = search_with_memo(at, settings, s, Some(analog), stop_at_met, memo);
    super::cancel::point();
    (found.finish(at), memo)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn search(from_hz: f64, top_hz: f64) -> RateSearch {
        RateSearch {
            from_hz,
            top_hz,
            scan_per_decade: DEFAULT_SCAN_PER_DECADE,
            resolution: DEFAULT_RESOLUTION,
            per_round: 1,
        }
    }

    fn found(s: &MinRateSearch<f64>) -> (f64, Option<f64>) {
        match &s.outcome {
            MinRate::Met { rate_hz, below, .. } => (*rate_hz, below.as_ref().map(|b| b.0)),
            MinRate::NotMet { .. } => panic!("not met"),
        }
    }

    #[test]
    fn scan_is_log_spaced_and_ends_at_the_top() {
        let s = search(100.0, 100e3);
        let r = s.scan_rates();
        assert_eq!(r.len(), 25);
        assert_eq!(r[0], 100.0);
        assert_eq!(*r.last().unwrap(), 100e3);
        for w in r.windows(2) {
            let step = w[1] / w[0];
            assert!((step - 10f64.powf(1.0 / 8.0)).abs() < 1e-9, "{step}");
        }
    }

    /// Monotone: met from 3170 Hz up. The answer is within the resolution above it, the
    /// bracket straddles it, and every probe's verdict is the function's.
    #[test]
    fn monotone_threshold_is_found_to_the_resolution() {
        let edge = 3170.0;
        let s = min_rate(&search(120.0, 200e3), |r| (r >= edge, r)).unwrap();
        let (rate, below) = found(&s);
        let below = below.unwrap();
        assert!(rate >= edge && below < edge, "{below} {rate}");
        assert!(rate <= below * 1.005 + 1e-9);
        assert!(rate / edge - 1.0 <= 0.005);
        for p in &s.probes {
            assert_eq!(p.met, p.rate_hz >= edge);
        }
        // With one rate per round the scan stopped at its first met rate.
        let scanned: Vec<&Probe> = s.probes.iter().filter(|p| p.scan).collect();
        assert!(scanned.last().unwrap().met);
        assert!(scanned[..scanned.len() - 1].iter().all(|p| !p.met));
        if let MinRate::Met { at, .. } = s.outcome {
            assert_eq!(at, rate, "the outcome is the function's at the rate");
        }
    }

    /// Not monotone: met in a window [500, 700) Hz and from 5000 Hz. The scan (step 33 %)
    /// lands in the window, so the answer is the window's lower edge, not 5000 Hz.
    #[test]
    fn a_lower_window_is_found_when_the_scan_lands_in_it() {
        let f = |r: f64| ((500.0..700.0).contains(&r) || r >= 5000.0, r);
        let s = min_rate(&search(120.0, 200e3), f).unwrap();
        let (rate, below) = found(&s);
        assert!(
            (rate / 500.0 - 1.0).abs() <= 0.005 && rate >= 500.0,
            "{rate}"
        );
        assert!(below.unwrap() < 500.0);
    }

    /// A window narrower than a scan step, between two scan rates, is missed: the answer
    /// is the next edge met on the scan (what the module's documentation says).
    #[test]
    fn a_window_between_scan_rates_is_missed() {
        let s0 = search(100.0, 100e3);
        let r = s0.scan_rates();
        let (a, b) = (r[4] * 1.05, r[4] * 1.1);
        let f = |x: f64| ((a..b).contains(&x) || x >= 2000.0, x);
        let s = min_rate(&s0, f).unwrap();
        let (rate, _) = found(&s);
        assert!((2000.0..=2000.0 * 1.005).contains(&rate), "{rate}");
    }

    /// Not met within the scan in a bisection's bracket where the met region is not
    /// contiguous: the bisection keeps a met upper end and a missed lower end.
    #[test]
    fn bisection_keeps_a_met_upper_and_a_missed_lower_end() {
        // Met from 1000 Hz and on alternating bands of 1 % between 950 and 1000 Hz.
        let band = |x: f64| ((x.ln() / 0.01).floor() as i64) % 2 == 0;
        let f = |x: f64| (x >= 1000.0 || (x > 950.0 && band(x)), x);
        let s = min_rate(&search(900.0, 2000.0), f).unwrap();
        if let MinRate::Met { rate_hz, below, .. } = &s.outcome {
            assert!(f(*rate_hz).0);
            let b = below.as_ref().unwrap().0;
            assert!(!f(b).0);
            assert!(*rate_hz <= b * 1.005 + 1e-9);
        } else {
            panic!("not met");
        }
    }

    /// Several rates per round: the same answer to the resolution on a monotone function
    /// and on the window, with fewer rounds; the bracket's ends keep their verdicts.
    #[test]
    fn rounds_of_several_rates_find_the_same_edges() {
        for k in [2, 3, 5] {
            let mut se = search(120.0, 200e3);
            se.per_round = k;
            let s = min_rate(&se, |r| (r >= 3170.0, r)).unwrap();
            let (rate, below) = found(&s);
            let below = below.unwrap();
            assert!(rate >= 3170.0 && below < 3170.0 && rate <= below * 1.005 + 1e-9);
            let f = |r: f64| ((500.0..700.0).contains(&r) || r >= 5000.0, r);
            let s = min_rate(&se, f).unwrap();
            let (rate, below) = found(&s);
            assert!((500.0..500.0 * 1.005).contains(&rate), "{k}: {rate}");
            assert!(!f(below.unwrap()).0);
            // The lowest met scan rate has every scan rate below it missed.
            let first = s.probes.iter().position(|p| p.scan && p.met).unwrap();
            assert!(s.probes[..first].iter().all(|p| !p.met));
        }
    }

    #[test]
    fn never_feasible_says_up_to_the_top() {
        let calls = std::sync::atomic::AtomicUsize::new(0);
        let s = min_rate(&search(120.0, 200e3), |r| {
            calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            (false, r)
        })
        .unwrap();
        let calls = calls.into_inner();
        match s.outcome {
            MinRate::NotMet { top_hz, at_top } => {
                assert_eq!(top_hz, 200e3);
                assert_eq!(at_top, 200e3);
            }
            MinRate::Met { .. } => panic!("met"),
        }
        assert_eq!(calls, search(120.0, 200e3).scan_rates().len());
        assert!(s.probes.iter().all(|p| p.scan && !p.met));
    }

    #[test]
    fn always_feasible_is_the_first_rate_without_bracket() {
        let s = min_rate(&search(120.0, 200e3), |r| (true, r)).unwrap();
        assert_eq!(found(&s), (120.0, None));
        assert_eq!(s.probes.len(), 1);
    }

    #[test]
    fn bad_searches_are_refused() {
        let f = |r: f64| (true, r);
        assert_eq!(
            min_rate(&search(1000.0, 500.0), f).unwrap_err(),
            RateSearchError::TopTooLow {
                from_hz: 1000.0,
                top_hz: 500.0
            }
        );
        let mut s = search(100.0, 1000.0);
        s.resolution = 0.0;
        assert!(matches!(
            min_rate(&s, f),
            Err(RateSearchError::NotPositive("the resolution", _))
        ));
        s.resolution = 0.005;
        s.top_hz = f64::NAN;
        assert!(min_rate(&s, f).is_err());
    }

    #[test]
    fn lowest_valid_rate_is_twice_the_highest_frequency() {
        let gyro = crate::model::catalog::find("MG-4").unwrap().gyro;
        let mut spec = Spec {
            controller: Default::default(),
            name: "s".into(),
            search: crate::spec::SearchBounds::default_for(&gyro),
            gyro,
            requirements: Default::default(),
            objective: crate::spec::Objective::MinCrossError,
            compensator: None,
            tolerances: None,
            sampling: None,
            electronics: None,
        };
        spec.requirements
            .set_limit(Requirement::BandwidthHz, Some(60.0));
        assert_eq!(lowest_valid_rate_hz(&spec, Discretization::Tustin), 120.0);
        spec.requirements.cross_error_at_hz = 70.0;
        assert_eq!(lowest_valid_rate_hz(&spec, Discretization::Tustin), 140.0);
        let pw = Discretization::TustinPrewarp { prewarp_hz: 400.0 };
        assert_eq!(lowest_valid_rate_hz(&spec, pw), 800.0);
        spec.requirements.set_limit(Requirement::BandwidthHz, None);
        spec.requirements.cross_error_at_hz = 20.0;
        assert_eq!(lowest_valid_rate_hz(&spec, Discretization::Tustin), 40.0);
        let first = first_rate_hz(&spec, Discretization::Tustin, 0.005);
        let s = Sampling {
            rate_hz: first,
            delay_samples: 1,
            discretization: Discretization::Tustin,
        };
        assert!(s
            .check(None, &cross_report_freqs(&spec.requirements))
            .is_ok());
    }
}
