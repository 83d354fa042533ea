//! Pictures: SVG drawings of domains, paths and games (hand-written SVG,
//! `svg`), plots of D(t) and of rates against lambda (plotters' SVG
//! backend, `plots`), and the self-contained HTML replay (`html`).

pub(crate) mod game;
pub(crate) mod html;
pub(crate) mod palette;
pub(crate) mod plots;
pub(crate) mod svg;

/// Most points a picture draws of one trajectory: more are not visible at
/// any size the pictures are drawn, and make files of hundreds of MB.
pub(crate) const MAX_PICTURE_POINTS: usize = 20_000;

/// At most about `max` of `v`, evenly strided, the first and last always.
pub(crate) fn thin<T>(v: &[T], max: usize) -> Vec<&T> {
    let stride = v.len().div_ceil(max.max(1)).max(1);
    let mut out: Vec<&T> = v.iter().step_by(stride).collect();
    if let Some(last) = v.last() {
        if (v.len() - 1) % stride != 0 {
            out.push(last);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn thinning_keeps_the_ends_and_the_bound() {
        let v: Vec<u32> = (0..100_001).collect();
        let t = super::thin(&v, 1000);
        assert!(t.len() <= 1001);
        assert_eq!((*t[0], **t.last().unwrap()), (0, 100_000));
        assert_eq!(super::thin(&v[..10], 1000).len(), 10);
    }
}
