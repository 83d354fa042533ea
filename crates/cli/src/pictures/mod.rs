//! Pictures: SVG drawings of domains, paths and games (hand-written SVG,
//! `svg`), plots of D(t) and of rates against lambda (plotters' SVG
//! backend, `plots`), and the self-contained HTML replay (`html`).

pub(crate) mod html;
pub(crate) mod plots;
pub(crate) mod svg;
