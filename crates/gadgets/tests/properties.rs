//! Properties of the gadget builders over random parameters: every build
//! that succeeds is certified (the Lemma's properties measured), lengths are
//! tuned, the U-trap stays narrow, and the geometry scales with d.
// Test helpers unwrap: a failure there is a failed test.
#![allow(clippy::unwrap_used)]

use proptest::prelude::*;
use trackability_gadgets::{max_delta, CertifiedTree, DEFAULT_RUNG, JUNCTION_SLACK};
use trackability_gadgets::{End, GadgetError, GadgetTree, PhaseGadget, UTrap};
use trackability_geometry::{MeshEngine, ShortestPathEngine};

/// 24 cases by default (each builds and certifies a domain);
/// `PROPTEST_CASES=N` for a longer hunt.
fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(24)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn phase_gadgets_meet_the_lemma(
        lambda in 1.0f64..12.0,
        d in 0.25f64..4.0,
        frac in 0.05f64..1.0,
    ) {
        let delta = frac * max_delta(lambda, d);
        let g = PhaseGadget::new(lambda, d).with_delta(delta).build().unwrap();
        let c = &g.certificates[0];
        let length = (1.0 + 1.0 / lambda) * d;
        for l in c.lengths_mesh.iter().chain(&c.lengths_visibility) {
            prop_assert!((l - length).abs() <= 1e-9 * length, "{c:?}");
        }
        prop_assert!(c.prefix_error <= 1e-9 * (2.0 * d + length), "{c:?}");
        prop_assert!(c.report_ratio <= 1.0, "{c:?}");
        prop_assert!(c.growth_margin >= 0.0, "{c:?}");
        // The certified margin is a lower bound of the true minimum, the
        // sampled one an upper estimate: never the other way round; and P3
        // is proved (certified at least 0).
        prop_assert!(c.certified_growth_margin <= c.growth_margin, "{c:?}");
        prop_assert!(c.certified_growth_margin >= 0.0, "{c:?}");
        prop_assert!(c.covering_radius > 0.0 && c.covering_radius < d / lambda, "{c:?}");
        prop_assert!(c.entry_error >= -JUNCTION_SLACK * delta - 1e-9, "{c:?}");
        // The reports lie on the measured path to q_c, which is in free space.
        let b = &g.tree.branches[0];
        prop_assert!(b.path(End::C).points.iter().all(|p| g.tree.domain.contains(*p)));
    }

    #[test]
    fn a_larger_delta_than_the_gadget_admits_is_refused(
        lambda in 1.0f64..12.0,
        d in 0.25f64..4.0,
        over in 1.01f64..10.0,
    ) {
        let r = GadgetTree::new(lambda, d, 2).with_delta(over * max_delta(lambda, d)).build();
        let refused = matches!(r, Err(GadgetError::Parameter { name: "delta", .. }));
        prop_assert!(refused);
    }

    #[test]
    fn u_traps_are_narrow_and_guarantee_half(
        lambda in 1.0f64..64.0,
        d0 in 0.25f64..3.0,
        k in 1usize..=3,
    ) {
        let u = UTrap::new(d0, lambda).with_traps(k).build().unwrap();
        let c = &u.certificate;
        prop_assert!(c.report_offset < d0 / (2.0 * lambda), "{c:?}");
        prop_assert!(c.guaranteed_rate >= 0.5 - 8.0 * c.half_width / d0, "{c:?}");
        prop_assert_eq!(u.tree.branches.len(), (1usize << k) - 1);
        // The start is d0 from the first junction, along a straight corridor.
        let m = MeshEngine::new(u.tree.domain.clone());
        let d = m.distance(u.tree.start, u.tree.branches[0].root).unwrap().unwrap();
        prop_assert!((d - d0).abs() <= 1e-12 * d0);
    }
}

proptest! {
    // Trees of two phases: the children bend, so every certificate also
    // covers a bend (8 cases: each builds and certifies three gadgets).
    #![proptest_config(ProptestConfig { cases: (cases() / 3).max(1), ..ProptestConfig::default() })]

    #[test]
    fn bent_gadgets_in_trees_meet_the_lemma(lambda in 1.0f64..12.0, d0 in 0.5f64..2.0) {
        let g = GadgetTree::new(lambda, d0, 2).build().unwrap();
        prop_assert_eq!(g.certificates.len(), 3);
        for c in &g.certificates {
            prop_assert!(c.report_ratio <= 1.0, "{c:?}");
            prop_assert!(c.growth_margin >= 0.0, "{c:?}");
            prop_assert!(c.certified_growth_margin <= c.growth_margin, "{c:?}");
            prop_assert!(c.certified_growth_margin >= 0.0, "{c:?}");
            prop_assert!(c.entry_error >= -JUNCTION_SLACK * c.delta - 1e-9, "{c:?}");
        }
        prop_assert!(g.tree.branches[1].shape.bend.is_some());
    }
}

proptest! {
    // Certified trees of two phases (3 cases: each searches the rung and
    // builds three times).
    #![proptest_config(ProptestConfig { cases: (cases() / 8).max(1), ..ProptestConfig::default() })]

    #[test]
    fn certified_trees_follow_their_certificate_and_beat_the_paper(
        lambda in 1.5f64..10.0,
        d0 in 0.5f64..3.0,
    ) {
        let g = CertifiedTree::new(lambda, d0, 2).build().unwrap();
        prop_assert!(g.certified_report_ratio() <= 1.0);
        prop_assert!(g.rung >= DEFAULT_RUNG && g.rung <= 1.0, "{}", g.rung);
        let growths = g.certified_growths();
        for (i, gi) in growths.iter().enumerate() {
            // The design follows the certified growth (to what one more
            // pass would move it) and the certified margins are the
            // mismatch left.
            let step = g.design[i + 1] - g.design[i];
            prop_assert!((step - gi).abs() <= 1e-3 * gi, "depth {i}: {step} against {gi}");
        }
        for c in &g.certificates {
            prop_assert!(c.report_ratio <= c.certified_report_ratio, "{c:?}");
            prop_assert!(c.certified_growth_margin <= c.growth_margin, "{c:?}");
            prop_assert!(c.certified_growth_margin >= -1e-3 * c.d / lambda, "{c:?}");
        }
        let paper = 1.0 / (2.0 + 2.0 * lambda);
        prop_assert!(g.certified_rate() > 1.2 * paper, "{} against {paper}", g.certified_rate());
        prop_assert!(g.certified_rate() < 2.0 * paper);
    }
}

#[test]
fn certificates_scale_with_the_distance() {
    // Every length of a gadget is proportional to d (delta scaled along):
    // the margins relative to d/lambda do not depend on d.
    let a = PhaseGadget::new(4.0, 1.0).build().unwrap();
    let b = PhaseGadget::new(4.0, 8.0).build().unwrap();
    let (ca, cb) = (&a.certificates[0], &b.certificates[0]);
    assert!((ca.report_ratio - cb.report_ratio).abs() < 1e-9);
    assert!((ca.growth_margin - cb.growth_margin / 8.0).abs() < 1e-9);
}

#[test]
fn four_phases_fit_the_layout_for_every_lambda_from_2_and_seven_do_not_at_2() {
    for lambda in [2.0, 4.0] {
        let g = GadgetTree::new(lambda, 1.0, 4).build().unwrap();
        assert_eq!(g.certificates.len(), 15);
        assert!(g.report_ratio() <= 1.0 && g.growth_margin() >= 0.0);
    }
    assert!(matches!(
        GadgetTree::new(2.0, 1.0, 7).build(),
        Err(GadgetError::Layout { .. } | GadgetError::Crowded { .. })
    ));
}
