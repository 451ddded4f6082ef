//! The optimizer's figures of one plant's loop read from its closed-loop poles: the least
//! damping, the decay rate and, when the spec asks for them, the step's overshoot and
//! settling time. They need the characteristic polynomial only, not the frequency sweep,
//! so an evaluation computes the two apart (`Evaluator::eval_one`: at once on two threads).

use super::evaluator::PlantGrid;
use super::frequency::{self, Gains, Needs};
use super::settings::StepSettings;
use super::warm_roots::WarmRoots;

/// Largest overshoot the evaluator reports, percent (a bound, not a figure).
const OVERSHOOT_CAP_PCT: f64 = 1e6;

/// Largest settling time the evaluator reports, s (a bound, not a figure: a loop not
/// settled within the scan).
const SETTLING_CAP_S: f64 = 1e6;

/// The pole figures of one stable plant (0 for the step figures not asked for).
#[derive(Debug, Clone, Copy)]
pub(super) struct RootFigures {
    pub(super) min_damping: f64,
    pub(super) decay_per_s: f64,
    pub(super) overshoot_pct: f64,
    pub(super) settling_s: f64,
}

impl RootFigures {
    /// The figures of plant `pg` with the gains `g`, whose characteristic polynomial over
    /// T1² is `cp` (ascending, `frequency::char_poly`): the roots, those of its factor
    /// (`frequency::char_factor`) and their conjugates, from the last ones in `warm` when
    /// `warm_starts`, else cold (`warm_roots::cold_roots`).
    pub(super) fn of(
        pg: &PlantGrid,
        g: &Gains,
        cp: &[f64; 11],
        needs: Needs,
        step: &StepSettings,
        warm: Option<&mut WarmRoots>,
    ) -> Self {
        let n = cp.iter().rposition(|&x| x != 0.0).map_or(0, |i| i + 1);
        let p = frequency::char_factor((pg.a, pg.h), g);
        let roots = match warm {
            Some(w) => w.roots(&p, &cp[..n]),
            None => super::warm_roots::cold_roots(&p, &cp[..n]),
        };
        let mut f = RootFigures {
            min_damping: roots
                .iter()
                .map(|p| -p.re / p.norm())
                .fold(f64::INFINITY, f64::min),
            decay_per_s: -roots.iter().map(|p| p.re).fold(f64::NEG_INFINITY, f64::max),
            overshoot_pct: 0.0,
            settling_s: 0.0,
        };
        if needs.overshoot || needs.settling_band.is_some() {
            let num = frequency::main_num((pg.a, pg.h), g);
            let den = cp.map(|c| c * pg.h);
            // bounded, so that the merit and its differences stay finite
            if needs.overshoot {
                f.overshoot_pct = super::step_fast::overshoot_pct(&num, &den, &roots, step)
                    .min(OVERSHOOT_CAP_PCT);
            }
            if let Some(band) = needs.settling_band {
                f.settling_s = super::step_fast::settling_time_s(&num, &den, &roots, band, step)
                    .min(SETTLING_CAP_S);
            }
        }
        f
    }
}
