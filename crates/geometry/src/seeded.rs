//! A seeded xorshift generator (Marsaglia's 13/7/17 triple): the same
//! numbers on every platform and version, for reproducible query points in
//! the library, its tests and the benchmarks. Not for statistics or
//! cryptography.

/// The generator's state (never zero).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Xorshift(u64);

impl Xorshift {
    /// A generator from a seed, mixed with a constant so that small seeds
    /// do not start on a sparse state.
    pub fn new(seed: u64) -> Self {
        Self::from_state(seed ^ 0x9e37_79b9_7f4a_7c15)
    }

    /// A generator starting at `state` exactly (zero, a fixed point of
    /// xorshift, is replaced by one).
    pub fn from_state(state: u64) -> Self {
        Self(if state == 0 { 1 } else { state })
    }

    /// The next 64 bits.
    pub fn next_u64(&mut self) -> u64 {
        let mut s = self.0;
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        self.0 = s;
        s
    }

    /// The next number in [0, 1), from the top 53 bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A seeded random domain of about `n` vertices for benchmarks: a square
/// with about `n / 8` disjoint octagons (radius 1.5 to 3.5, corners
/// jittered) on a jittered grid of 10 x 10 cells, one per cell.
///
/// # Errors
/// None in practice (the cells keep the octagons disjoint); the domain's
/// validation runs as for any input.
pub fn octagon_field(n: usize, seed: u64) -> Result<crate::Domain, crate::DomainError> {
    use crate::Point;
    let holes = (n / 8).max(1);
    let side = (holes as f64).sqrt().ceil() as usize;
    let mut rng = Xorshift::from_state(seed | 1);
    let mut rnd = || rng.next_f64();
    let size = side as f64 * 10.0;
    let outer = vec![
        Point::new(0.0, 0.0),
        Point::new(size, 0.0),
        Point::new(size, size),
        Point::new(0.0, size),
    ];
    let mut hs = Vec::with_capacity(holes);
    for k in 0..holes {
        let (i, j) = (k % side, k / side);
        let c = Point::new(
            i as f64 * 10.0 + 5.0 + rnd() - 0.5,
            j as f64 * 10.0 + 5.0 + rnd() - 0.5,
        );
        let r = 1.5 + rnd() * 2.0;
        hs.push(
            (0..8)
                .map(|m| {
                    let a = m as f64 / 8.0 * std::f64::consts::TAU + rnd() * 0.3;
                    Point::new(c.x + r * a.cos(), c.y + r * a.sin())
                })
                .collect(),
        );
    }
    crate::Domain::new(outer, hs)
}

/// The frame around [`squares_on_circle`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// A square with four corners: every triangulation on the domain's
    /// vertices then joins the ring to those four corners by fans of long
    /// thin triangles.
    Square,
    /// A regular polygon with one corner per square, four units outside
    /// the ring.
    Round,
}

/// The dense-visibility family for benchmarks: about `n / 4` small squares
/// (side 1) on a circle, each turned to face its centre, spaced two sides
/// apart, inside a frame. Every square's corners see most of the others'
/// across the circle, so the visibility graph has about `n^2 / 10` edges
/// while the domain has only about `n` vertices. No randomness: the squares
/// sit at equal angles.
///
/// # Errors
/// None in practice (the spacing keeps the squares disjoint); the domain's
/// validation runs as for any input.
pub fn squares_on_circle(n: usize, frame: Frame) -> Result<crate::Domain, crate::DomainError> {
    use crate::Point;
    let squares = (n / 4).max(3);
    let radius = 3.0 * squares as f64 / std::f64::consts::TAU;
    let size = radius + 4.0;
    let outer = match frame {
        Frame::Square => vec![
            Point::new(-size, -size),
            Point::new(size, -size),
            Point::new(size, size),
            Point::new(-size, size),
        ],
        Frame::Round => (0..squares)
            .map(|k| {
                let a = (k as f64 + 0.5) / squares as f64 * std::f64::consts::TAU;
                Point::new(size * a.cos(), size * a.sin())
            })
            .collect(),
    };
    let holes = (0..squares)
        .map(|k| {
            let a = k as f64 / squares as f64 * std::f64::consts::TAU;
            let (radial, tangent) = ((a.cos(), a.sin()), (-a.sin(), a.cos()));
            let centre = (radius * radial.0, radius * radial.1);
            [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
                .iter()
                .map(|&(r, t)| {
                    Point::new(
                        centre.0 + r * radial.0 + t * tangent.0,
                        centre.1 + r * radial.1 + t * tangent.1,
                    )
                })
                .collect()
        })
        .collect();
    crate::Domain::new(outer, holes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sequence_is_fixed() {
        let mut r = Xorshift::from_state(1);
        assert_eq!(r.next_u64(), 1_082_269_761);
        let x = Xorshift::new(42).next_f64();
        assert!((0.0..1.0).contains(&x));
        assert_eq!(Xorshift::from_state(0), Xorshift::from_state(1));
    }

    #[test]
    fn an_octagon_field_has_about_the_vertices_asked_for() {
        let d = octagon_field(800, 3).unwrap();
        assert_eq!(d.num_vertices(), 4 + 8 * 100);
        assert_eq!(d.polygons()[0].holes.len(), 100);
    }

    #[test]
    fn squares_on_a_circle_have_the_vertices_asked_for() {
        let d = squares_on_circle(400, Frame::Square).unwrap();
        assert_eq!(d.num_vertices(), 4 + 400);
        let d = squares_on_circle(400, Frame::Round).unwrap();
        assert_eq!(d.num_vertices(), 100 + 400);
    }
}
