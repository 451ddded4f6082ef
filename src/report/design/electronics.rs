//! The electronics section: rate noise, resolution and range from `electronics:` (none
//! without it).

use super::Ctx;
use crate::report::doc::Block;
use crate::report::electronics::{figures_of, rows};

pub(super) fn electronics_blocks(x: &Ctx) -> Vec<Block> {
    let Some(fig) = figures_of(x.design, &x.v.m) else {
        return Vec::new();
    };
    let mut b = vec![
        Block::Heading(2, "Electronics: rate noise, resolution and range".into()),
        Block::Para(
            "Angle-pickoff noise (white, independent on the two axes) through the closed \
             2×2 loop to the measured rates (torque / H) of the loop outputs, before any \
             compensator; densities one-sided. On a sampled loop the pickoff is read through \
             an anti-alias filter at Nyquist and the ADC adds q²/12 per sample, white to \
             Nyquist (q/√(6 fs)). The ARW equivalent is 60 × the rate density at the band's \
             lower edge: white angle noise gives a rate density rising with frequency below \
             the loop's bandwidth."
                .into(),
        ),
    ];
    match fig {
        Ok((e, f)) => b.push(Block::Table {
            head: vec!["figure".into(), "value".into()],
            right: vec![false, true],
            rows: rows(x.design, &e, &f)
                .into_iter()
                .map(|(l, v)| vec![l, v])
                .collect(),
        }),
        Err(why) => b.push(Block::Para(format!("Not computed: {why}."))),
    }
    b
}
