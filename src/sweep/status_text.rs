//! The text of `dtg-synth sweep status DIR`: the sweep's progress, one line per shard, and
//! the shards to resubmit.

use super::jobs::task_list;
use super::status::{JobsStatus, ShardState};
use crate::util::fmt::duration;

/// The status report of the sweep in the folder named `dir`.
pub fn status_text(dir: &str, st: &JobsStatus) -> String {
    let mut o = String::new();
    let n = st.shards.len();
    o += &format!(
        "{dir}: sweep {}, {} specs in {n} shards: {} done{}\n",
        st.sweep.as_deref().unwrap_or("(not started)"),
        st.specs.map_or("?".into(), |s| s.to_string()),
        st.done(),
        match (st.rate(), st.eta_s()) {
            (Some(r), Some(e)) => format!(", {r:.1} specs/s in all, about {} left", duration(e)),
            (Some(r), None) => format!(", {r:.1} specs/s in all"),
            _ => String::new(),
        }
    );
    for s in &st.shards {
        let rate = s
            .rate
            .map(|(r, e)| format!(", {r:.1} specs/s, about {} left", duration(e)))
            .unwrap_or_default();
        let peak = s
            .peak_rss_kb
            .map(|k| format!(", peak memory {:.0} MB", k as f64 / 1024.0))
            .unwrap_or_default();
        let what = match &s.state {
            ShardState::Done { total } => format!("done ({total}/{total} specs{peak})"),
            ShardState::Partial { done, total } if s.rate.is_some() => {
                format!("{done}/{total} specs: running{rate}")
            }
            ShardState::Partial { done, total } => {
                format!("{done}/{total} specs: unfinished (stopped, or not heard of for a minute)")
            }
            ShardState::NotStarted => match s.specs {
                Some(k) => format!("0/{k} specs: not started (pending, or never ran)"),
                None => "not started (pending, or never ran)".into(),
            },
            ShardState::Broken(m) => format!("broken: {m}"),
        };
        o += &format!("  shard {} (task {}): {what}\n", s.shard.label(), s.shard.i);
    }
    let again = st.resubmit();
    if again.is_empty() {
        o += "all shards done\n";
    } else {
        o += &format!("resubmit: {}\n", task_list(&again));
    }
    o
}
