//! The channels section: bandwidth, peak, cross errors and step of each set of outputs.

use super::Ctx;
use crate::model::Compensator;
use crate::report::cells::{bw_text, opt_sig};
use crate::report::doc::Block;
use crate::report::verified::Verified;
use crate::report::verify_json::cross_list;
use crate::spec::Requirements;
use crate::util::fmt::{fixed, hz_key, short, sig};
use crate::verify::{checks, ChannelMetrics};

/// Channel figures of one set of outputs: (bandwidth, peak dB, peak Hz, cross at the
/// report frequencies, overshoot, settling, peak time).
pub(crate) fn channel_cells(
    v: &Verified,
    comp: Option<&Compensator>,
    ch: &ChannelMetrics,
) -> Vec<String> {
    let (_, above) = checks::bandwidth_value(&v.rs, comp, &v.m);
    let freqs = crate::spec::cross_report_freqs(&v.req);
    let cross = cross_list(&v.rs, comp, ch, &freqs);
    let mut c = vec![
        bw_text(ch.bandwidth_hz, above, v.m.freq_range_hz[1]),
        fixed(ch.peak_db, 3),
        sig(ch.peak_hz, 4),
    ];
    for f in &freqs {
        c.push(
            cross
                .iter()
                .find(|x| x.0 == *f)
                .map(|x| sig(x.1, 4))
                .unwrap_or_else(|| "-".into()),
        );
    }
    if let Some(band) = v.req.cross_error_band_hz {
        // on the unit circle when the outputs are of a sampled loop
        let (f, p) = checks::band_cross_error_of(&v.rs, comp, &v.m, band);
        c.push(format!("{} (at {} Hz)", sig(p, 4), sig(f, 4)));
    }
    let na = |s: String| {
        if s == "inf" || s == "nan" {
            "n/a".to_string()
        } else {
            s
        }
    };
    c.push(na(fixed(ch.step.overshoot_pct, 2)));
    c.push(opt_sig(ch.step.settling_time_s, 4, "not settled"));
    c.push(opt_sig(ch.step.settling_time_0p1_pct_s, 4, "not settled"));
    c.push(na(sig(ch.step.peak_time_s, 4)));
    c
}

pub(crate) fn channel_labels(req: &Requirements) -> Vec<String> {
    let mut l = vec![
        "bandwidth (-3 dB of main), Hz".to_string(),
        "peak of main, dB".to_string(),
        "peak frequency, Hz".to_string(),
    ];
    for f in crate::spec::cross_report_freqs(req) {
        l.push(format!(
            "cross error at {} Hz, % of the input rate",
            hz_key(f)
        ));
    }
    if let Some([a, b]) = req.cross_error_band_hz {
        l.push(format!(
            "worst cross error over {}-{} Hz, %",
            short(a),
            short(b)
        ));
    }
    l.push("step overshoot (main), %".into());
    l.push("step settling time (2 %), s".into());
    l.push("step settling time (0.1 %), s".into());
    l.push("step peak time, s".into());
    l
}

/// The channels section: one column per set of outputs, the catalog loop last.
pub(crate) fn channel_section(x: &Ctx) -> Vec<Block> {
    let v = &x.v;
    let cat = &x.cat;
    let req = &x.v.req;
    let mut b: Vec<Block> = Vec::new();
    b.push(Block::Heading(2, "Channels".into()));
    let mut head = vec!["input: rate on x".to_string()];
    let mut cols: Vec<Vec<String>> = Vec::new();
    match &v.comp {
        Some(c) => {
            head.push("compensated outputs".into());
            cols.push(channel_cells(v, Some(c), v.m.outputs()));
            head.push("loop alone".into());
            cols.push(channel_cells(v, None, &v.m.loop_channels));
        }
        None => {
            head.push("this design".into());
            cols.push(channel_cells(v, None, &v.m.loop_channels));
        }
    }
    if let Some(c) = &cat {
        head.push("catalog loop".into());
        cols.push(channel_cells(c, None, &c.m.loop_channels));
    }
    let labels = channel_labels(req);
    let rows: Vec<Vec<String>> = labels
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let mut r = vec![l.clone()];
            for c in &cols {
                r.push(c.get(i).cloned().unwrap_or_default());
            }
            r
        })
        .collect();
    let n = head.len();
    b.push(Block::Table {
        head,
        right: (0..n).map(|i| i > 0).collect(),
        rows,
    });
    b.push(Block::Para(format!(
        "The model is linear: percentages do not depend on the input amplitude. Search \
         range of the verifier {} to {} Hz.",
        sig(v.m.freq_range_hz[0], 3),
        sig(v.m.freq_range_hz[1], 4)
    )));

    b
}
