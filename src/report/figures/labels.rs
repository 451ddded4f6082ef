//! Short labels on the data (crossing numbers, frequency ticks, contour names) placed
//! beside their points where they cover no other label and no mark: the first free box
//! of a few candidates around each point, every box kept once placed.

/// A box (x0, y0, x1, y1), backend coordinates.
pub(super) type PixBox = (i32, i32, i32, i32);

/// Advance of `c` in em, an upper bound for the sans-serif faces the figures are shown
/// in (DejaVu Sans, Liberation Sans, Arial: digits 0.56-0.64 em).
fn advance_em(c: char) -> f64 {
    match c {
        ' ' | '.' | ',' | ':' | ';' | '\'' | 'i' | 'j' | 'l' => 0.34,
        '-' | '(' | ')' | '/' | 'f' | 't' | 'r' => 0.42,
        'm' | 'w' | 'M' | 'W' | '%' => 1.0,
        c if c.is_ascii_uppercase() => 0.78,
        _ => 0.66,
    }
}

/// Size (width, height) in canvas units of `s` written at plotters font size
/// `size` (canvas units; the SVG's font-size is `size` / 1.24): the advances of
/// [`advance_em`] and a line of one em.
pub(super) fn text_size(s: &str, size: u32) -> (i32, i32) {
    let em = f64::from(size) / 1.24;
    let w: f64 = s.chars().map(advance_em).sum::<f64>() * em;
    (w.ceil() as i32, em.ceil() as i32)
}

/// Whether two boxes overlap (share more than an edge).
pub(super) fn overlap(a: &PixBox, b: &PixBox) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// Spacing of the points a line to keep clear is kept as, canvas units (at most; the
/// lines are tested by these points against a label's box grown by [`LINE_CLEARANCE`],
/// which is more than half of it, so a line through the box is found).
const LINE_STEP: i32 = 30;

/// What is taken in a plotting area: the boxes of the labels placed and the marks drawn,
/// and the lines (curves) a label should not cross, as points along them.
pub(super) struct Placer {
    area: PixBox,
    taken: Vec<PixBox>,
    /// Points along the lines, at most [`LINE_STEP`] apart, by abscissa once `sorted`.
    line_points: Vec<(i32, i32)>,
    sorted: bool,
}

impl Placer {
    /// An empty plotting area `area`.
    pub(super) fn new(area: PixBox) -> Self {
        Placer {
            area,
            taken: Vec::new(),
            line_points: Vec::new(),
            sorted: true,
        }
    }

    /// Keep labels off the polyline `pts` where another place is free.
    pub(super) fn take_line(&mut self, pts: &[(i32, i32)]) {
        let Some(&first) = pts.first() else { return };
        self.sorted = false;
        self.line_points.push(first);
        let mut last = first;
        for &p in &pts[1..] {
            let d = (p.0 - last.0).abs().max((p.1 - last.1).abs());
            if d < LINE_STEP {
                continue;
            }
            // a long segment in steps of LINE_STEP at most
            let n = d / LINE_STEP;
            for k in 1..n {
                self.line_points.push((
                    last.0 + (p.0 - last.0) * k / n,
                    last.1 + (p.1 - last.1) * k / n,
                ));
            }
            self.line_points.push(p);
            last = p;
        }
        if last != pts[pts.len() - 1] {
            self.line_points.push(pts[pts.len() - 1]);
        }
    }

    /// Whether a point of the lines lies in `b` (the points sorted).
    fn crosses_line(&self, b: &PixBox) -> bool {
        let from = self.line_points.partition_point(|p| p.0 < b.0);
        self.line_points[from..]
            .iter()
            .take_while(|p| p.0 <= b.2)
            .any(|p| b.1 <= p.1 && p.1 <= b.3)
    }

    /// Keep `b` free of labels (a mark, or a label drawn where it must be).
    pub(super) fn take(&mut self, b: PixBox) {
        self.taken.push(b);
    }

    /// Keep the square of half-side `r` around `c` free.
    pub(super) fn take_around(&mut self, c: (i32, i32), r: i32) {
        self.take((c.0 - r, c.1 - r, c.0 + r, c.1 + r));
    }

    /// The top-left corner of a `size` box for a label of the point `a`: the first of
    /// `offsets` (top-left corners relative to `a`) whose box lies inside the area and
    /// covers nothing taken (its box grown by `LINE_CLEARANCE` clear of the lines), else
    /// the first inside covering no box taken, else the first inside the area, else the
    /// first; the box is taken.
    pub(super) fn place(
        &mut self,
        a: (i32, i32),
        size: (i32, i32),
        offsets: &[(i32, i32)],
    ) -> (i32, i32) {
        let boxed = |&(dx, dy): &(i32, i32)| {
            let (x, y) = (a.0 + dx, a.1 + dy);
            (x, y, x + size.0, y + size.1)
        };
        if !self.sorted {
            self.line_points.sort_unstable();
            self.sorted = true;
        }
        let ar = self.area;
        let inside = |b: &PixBox| ar.0 <= b.0 && b.2 <= ar.2 && ar.1 <= b.1 && b.3 <= ar.3;
        let free = |b: &PixBox| inside(b) && !self.taken.iter().any(|t| overlap(b, t));
        let m = LINE_CLEARANCE;
        let chosen = offsets
            .iter()
            .map(boxed)
            .find(|b| free(b) && !self.crosses_line(&(b.0 - m, b.1 - m, b.2 + m, b.3 + m)))
            .or_else(|| offsets.iter().map(boxed).find(|b| free(b)))
            .or_else(|| offsets.iter().map(boxed).find(|b| inside(b)))
            .unwrap_or_else(|| boxed(offsets.first().unwrap_or(&(0, 0))));
        self.taken.push(chosen);
        (chosen.0, chosen.1)
    }
}

/// Space kept between a label and the lines taken, canvas units: a marker's half-size
/// (the markers along a curve stay off the label), more than half of [`LINE_STEP`].
const LINE_CLEARANCE: i32 = 40;

/// Top-left corners of a `size` label around a point, `gap` from it (or from a mark of
/// half-side `gap` centred on it): the four diagonal places, then right, left, above and
/// below, each at `gap` and twice as far; the first of the diagonals is `first` (0:
/// below right, 1: above left, 2: above right, 3: below left).
pub(super) fn around(size: (i32, i32), gap: i32, first: usize) -> Vec<(i32, i32)> {
    let (w, h) = size;
    let mut v = Vec::with_capacity(16);
    for g in [gap, 2 * gap + h / 2] {
        let diag = [(g, g), (-g - w, -g - h), (g, -g - h), (-g - w, g)];
        v.extend((0..4).map(|k| diag[(first + k) % 4]));
        v.extend([(g, -h / 2), (-g - w, -h / 2), (-w / 2, -g - h), (-w / 2, g)]);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A label goes to the first free candidate inside the area; with none free, to the
    /// first inside; a placed label is avoided by the next.
    #[test]
    fn labels_take_the_first_free_place() {
        let mut p = Placer::new((0, 0, 100, 100));
        let offs = [(5, 5), (-25, -15), (5, -15)];
        // the first candidate covers a mark: the second
        p.take((52, 52, 60, 60));
        assert_eq!(p.place((50, 50), (20, 10), &offs), (25, 35));
        // the same point again: the first two taken, the third
        assert_eq!(p.place((50, 50), (20, 10), &offs), (55, 35));
        // all taken: the first inside the area
        assert_eq!(p.place((50, 50), (20, 10), &offs), (55, 55));
        // near the corner only the first lies inside
        assert_eq!(p.place((2, 2), (20, 10), &offs), (7, 7));
        assert!(overlap(&(0, 0, 10, 10), &(9, 9, 20, 20)));
        assert!(!overlap(&(0, 0, 10, 10), &(10, 0, 20, 10)));
    }

    /// The estimate is not narrower than DejaVu Sans (its advances: digits 0.636 em,
    /// space 0.3178, 'H' 0.752, 'z' 0.525).
    #[test]
    fn text_size_bounds_dejavu() {
        let (w, h) = text_size("100 Hz", 124);
        let dejavu = (3.0 * 0.636 + 0.3178 + 0.752 + 0.525) * 100.0;
        assert!(f64::from(w) >= dejavu && f64::from(w) < 1.2 * dejavu, "{w}");
        assert_eq!(h, 100);
    }

    /// A label leaves a line it would cross for the next free place; a segment through
    /// a box is found, one beside it is not.
    #[test]
    fn labels_keep_off_the_lines() {
        let mut p = Placer::new((0, 0, 2000, 2000));
        // a line through the first candidate, (105, 305)-(305, 405)
        p.take_line(&[(0, 350), (1000, 350)]);
        let offs = [(5, 5), (5, -150)];
        assert_eq!(p.place((100, 300), (200, 100), &offs), (105, 150));
        // a diagonal through a box is found between its two ends, one beside it is not
        let mut q = Placer::new((0, 0, 2000, 2000));
        q.take_line(&[(0, 0), (1000, 1000)]);
        q.take_line(&[(0, 1100), (900, 2000)]);
        q.line_points.sort_unstable();
        assert!(q.crosses_line(&(470, 470, 530, 530)));
        assert!(!q.crosses_line(&(600, 300, 700, 400)));
        assert!(q.line_points.windows(2).count() >= 60);
    }

    /// The candidates around a point start with the diagonal asked for and keep `gap`
    /// from the point.
    #[test]
    fn candidates_start_where_asked() {
        let c = around((20, 10), 4, 1);
        assert_eq!(c[0], (-24, -14));
        assert_eq!(c[3], (4, 4));
        assert_eq!(c.len(), 16);
    }
}
