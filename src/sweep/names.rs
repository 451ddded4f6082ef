//! File names of a sweep's per-gyro figures: `<stem>-feasibility.svg`, `<stem>-pareto.svg`.
//!
//! The stem of a gyro is its [`slug`] (`MG-4` -> `mg-4`) when that is unique among the
//! sweep's gyros and at most [`MAX_FIGURE_STEM`] bytes long. Otherwise (two labels with the
//! same slug, such as `MG-4` and `mg 4`, or a long label) it is the slug cut short, a `-`
//! and 8 hex digits of the 64-bit FNV-1a hash of the exact label: `mg-4-1f0e3d2c`. The
//! stems depend on the sweep's list of gyros only (not on the results present), so every
//! shard, resumption and merge names a gyro's figures alike; they are distinct, and every
//! figure's file name is at most 80 bytes.

use super::plan::fnv1a64;
use super::summary::slug;
use std::collections::HashMap;

/// Longest stem, in bytes: `<stem>-feasibility.svg` is then at most 80 bytes.
pub const MAX_FIGURE_STEM: usize = 80 - "-feasibility.svg".len();

/// The file stems of the figures of `labels` (the sweep's gyros, in order): distinct, at
/// most [`MAX_FIGURE_STEM`] bytes, the plain slug wherever that is unique and short enough.
pub fn figure_stems(labels: &[String]) -> Vec<String> {
    let slugs: Vec<String> = labels.iter().map(|l| slug(l)).collect();
    // Level 0: the slug; 1: slug + 8 hex digits of the label's hash; 2: 16 hex digits;
    // 3: 16 hex digits and the gyro's number (identical labels). A stem shared by several
    // gyros moves all of them up a level, until none is shared.
    let mut level: Vec<u8> = slugs
        .iter()
        .map(|s| u8::from(s.len() > MAX_FIGURE_STEM))
        .collect();
    loop {
        let stems: Vec<String> = (0..labels.len())
            .map(|i| stem_at(&slugs[i], &labels[i], i, level[i]))
            .collect();
        let mut count: HashMap<&str, usize> = HashMap::with_capacity(stems.len());
        for s in &stems {
            *count.entry(s.as_str()).or_default() += 1;
        }
        let mut moved = false;
        for (i, s) in stems.iter().enumerate() {
            if count[s.as_str()] > 1 && level[i] < 3 {
                level[i] += 1;
                moved = true;
            }
        }
        if !moved {
            return stems;
        }
    }
}

fn stem_at(slug: &str, label: &str, index: usize, level: u8) -> String {
    if level == 0 {
        return slug.to_string();
    }
    let h = fnv1a64(label.as_bytes());
    let suffix = match level {
        1 => format!("-{:08x}", (h >> 32) as u32),
        2 => format!("-{h:016x}"),
        _ => format!("-{h:016x}-{}", index + 1),
    };
    // The slug is ASCII: any byte is a char boundary.
    let keep = slug.len().min(MAX_FIGURE_STEM - suffix.len());
    format!("{}{suffix}", slug[..keep].trim_end_matches('-'))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(v: &[&str]) -> Vec<String> {
        v.iter().map(|x| x.to_string()).collect()
    }

    #[test]
    fn plain_slugs_stay() {
        assert_eq!(
            figure_stems(&s(&["MG-4", "GVK-16", "KIND 05-91"])),
            s(&["mg-4", "gvk-16", "kind-05-91"])
        );
    }

    #[test]
    fn colliding_and_long_labels_get_a_hash() {
        let long = "x".repeat(230);
        let v = figure_stems(&s(&["MG-4", "mg 4", "GVK-16", &long]));
        assert_eq!(v[2], "gvk-16");
        assert!(v[0].starts_with("mg-4-") && v[1].starts_with("mg-4-") && v[0] != v[1]);
        assert!(v[3].len() <= MAX_FIGURE_STEM && v[3].starts_with("xxxx"));
        // A plain slug equal to another gyro's hashed stem moves up too.
        let v2 = figure_stems(&s(&["MG-4", "mg 4", &v[0]]));
        assert_eq!(
            v2.iter().collect::<std::collections::BTreeSet<_>>().len(),
            3
        );
        // Identical labels still get distinct stems.
        let v3 = figure_stems(&s(&["a", "a", "a"]));
        assert_eq!(
            v3.iter().collect::<std::collections::BTreeSet<_>>().len(),
            3
        );
        for x in v.iter().chain(&v2).chain(&v3) {
            assert!(x.len() <= MAX_FIGURE_STEM, "{x}");
        }
    }
}
