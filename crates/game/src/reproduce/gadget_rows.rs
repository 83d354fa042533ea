//! The rows of `reproduce` played on the gadgets: T5, T5-tight and
//! T5-spread (U-trap chain, Euclidean error), T6 against the decoy and the
//! gadget target, T7 and T7-invariant (gadget tree, geodesic error) and
//! T7-tight (the certified tree), every obstacle tracker on every tree.

use super::rows::{Kind, Report, ReproduceError, Row, Run, Scale};
use crate::bounds;
use crate::branch_target::BranchTarget;
use crate::decoy_target::DecoyTarget;
use crate::obstacle::{self, ObstacleConfig, ObstacleOutcome, ObstacleSensor, World};
use std::sync::Arc;
use trackability_gadgets::DecoyComb;
use trackability_gadgets::{BranchTree, CertifiedTree, GadgetTree, UTrap};

/// The precisions of the T5 rows.
pub const T5_LAMBDAS: [f64; 3] = [2.0, 8.0, 32.0];
/// The precisions of the T6 and T7 rows.
pub const T7_LAMBDAS: [f64; 3] = [2.0, 4.0, 8.0];
/// The phases of the U-trap chains reproduce plays: the fixtures' (see
/// [`trackability_gadgets::catalog::PHASES`]).
pub const PHASES: usize = trackability_gadgets::catalog::PHASES;

/// Plays `tracker` against the branch target on a tree (its world built
/// for this one game: see [`tree_world`] and [`play_branch_on`] for many).
///
/// # Errors
/// An unknown tracker; a broken rule (a bug of the target or the gadget).
pub fn play_branch(
    tree: &Arc<BranchTree>,
    sensor: ObstacleSensor,
    tracker: &str,
    u_trap: bool,
    dt: f64,
) -> Result<(ObstacleOutcome, BranchTarget), ReproduceError> {
    play_branch_at(tree, sensor, tracker, u_trap, dt, 1.0)
}

/// [`play_branch`] with a tracker of speed `sigma` (the target
/// forward-simulates it at that speed): the lower bounds are for sigma 1,
/// so a faster tracker is their broken variant.
///
/// # Errors
/// As [`play_branch`].
pub fn play_branch_at(
    tree: &Arc<BranchTree>,
    sensor: ObstacleSensor,
    tracker: &str,
    u_trap: bool,
    dt: f64,
    sigma: f64,
) -> Result<(ObstacleOutcome, BranchTarget), ReproduceError> {
    play_branch_on(&tree_world(tree)?, tree, sensor, tracker, u_trap, dt, sigma)
}

/// The world of the games on a tree: measured by the distance oracle (its
/// tables built once, shared by every game played on this world) and
/// telling trackers the tree's junctions and branches.
///
/// # Errors
/// The oracle's tables over its memory budget.
pub fn tree_world(tree: &BranchTree) -> Result<World, ReproduceError> {
    Ok(World::with_oracle(tree.domain.clone())?.with_knowledge(obstacle::Knowledge::of_tree(tree)))
}

/// [`play_branch_at`] in a world built by [`tree_world`] for `tree`.
///
/// # Errors
/// As [`play_branch`].
pub fn play_branch_on(
    world: &World,
    tree: &Arc<BranchTree>,
    sensor: ObstacleSensor,
    tracker: &str,
    u_trap: bool,
    dt: f64,
    sigma: f64,
) -> Result<(ObstacleOutcome, BranchTarget), ReproduceError> {
    let cfg = branch_config(tree, sensor, dt, sigma);
    play_branch_with(world, tree, &cfg, tracker, u_trap)
}

/// The rules of a game on a tree as [`play_branch_on`] plays it: through
/// the tree's horizon, no capture radius, the default tolerances and step
/// cap, every step recorded.
pub fn branch_config(
    tree: &BranchTree,
    sensor: ObstacleSensor,
    dt: f64,
    sigma: f64,
) -> ObstacleConfig {
    ObstacleConfig {
        sensor,
        sigma,
        horizon: tree.horizon(dt),
        dt,
        capture_radius: 0.0,
        max_steps: crate::simulation::DEFAULT_MAX_STEPS,
        tolerances: Default::default(),
        record_every: 1,
    }
}

/// [`play_branch_on`] under the rules `cfg` (its sensor's lambda and its
/// sigma those of the tracker and the target).
///
/// # Errors
/// As [`play_branch`].
pub fn play_branch_with(
    world: &World,
    tree: &Arc<BranchTree>,
    cfg: &ObstacleConfig,
    tracker: &str,
    u_trap: bool,
) -> Result<(ObstacleOutcome, BranchTarget), ReproduceError> {
    let mut target = if u_trap {
        BranchTarget::u_trap(tree.clone(), cfg.sigma)
    } else {
        BranchTarget::gadget(tree.clone(), cfg.sigma)
    };
    let env = obstacle::TrackerEnv {
        lambda: cfg.sensor.lambda(),
        knowledge: world.knowledge.as_ref(),
    };
    let mut tr =
        obstacle::tracker_by_name(tracker, &crate::strategy::TrackerParams::default(), &env)?;
    let q0 = target.start();
    let o = obstacle::play_obstacles(world, cfg, &mut *tr, &mut target, tree.start, q0)?;
    Ok((o, target))
}

fn record(
    label: String,
    o: &ObstacleOutcome,
    domain: &Arc<trackability_geometry::Domain>,
    marks: Vec<(f64, f64)>,
) -> Run {
    Run {
        label,
        trajectory: crate::trajectory::Trajectory::of_obstacles(o, domain.clone(), marks),
    }
}

/// T5 and its spread row.
pub(crate) fn t5_rows(
    scale: &Scale,
    out: &mut Report,
    progress: &mut impl FnMut(&str),
) -> Result<(), ReproduceError> {
    let dt = scale.gadget_dt;
    // Each chain and its world built once, for every tracker.
    let mut chains = Vec::new();
    for &l in &T5_LAMBDAS {
        let chain = UTrap::new(1.0, l).with_traps(PHASES).build()?;
        let tree = Arc::new(chain.tree.clone());
        let world = tree_world(&tree)?;
        chains.push((l, chain, tree, world));
    }
    for tracker in obstacle::OBSTACLE_TRACKER_NAMES {
        let mut measured = Vec::new();
        for (l, chain, tree, world) in &chains {
            let l = *l;
            let (o, _) = play_branch_on(
                world,
                tree,
                ObstacleSensor::Euclidean { lambda: l },
                tracker,
                true,
                dt,
                1.0,
            )?;
            let label = format!("T5-u-trap-{tracker}-lambda{l}");
            progress(&label);
            let row = t5_row(chain, &o, tracker, l);
            out.runs
                .push(record(label, &o, &tree.domain, o.target_phase_ends.clone()));
            measured.push(row.measured);
            if *tracker == "junction-wait" {
                out.rows
                    .push(t5_tight_row(tree, &o.target_phase_ends, row.measured, l));
            }
            out.rows.push(row);
        }
        out.rows.push(t5_spread_row(tracker, &measured));
    }
    Ok(())
}

/// The T5-spread row of one tracker: the largest over the smallest of its
/// T5 rates over the lambdas (the trap's rate does not depend on lambda).
pub(crate) fn t5_spread_row(tracker: &str, rates: &[f64]) -> Row {
    let (lo, hi) = rates.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &m| {
        (lo.min(m), hi.max(m))
    });
    Row {
        id: "T5-spread",
        setting:
            "the T5 rows of this tracker: largest over smallest measured rate over lambda 2, 8, 32"
                .into(),
        tracker: tracker.into(),
        target: "u-trap".into(),
        lambda: None,
        sigma: 1.0,
        measured: hi / lo,
        bound: 1.5,
        tolerance: 0.0,
        kind: Kind::Upper,
        phases: None,
        scale: 1.5,
    }
}

/// A T6 row: ModifiedGreedy's worst per-phase rate over its own phases
/// (its phase starts `(t, D)`) against 2/(lambda + 1). Tolerance: a phase's
/// end is seen at step resolution, which adds at most one step of the
/// target's motion: dt over the shortest phase.
pub(crate) fn t6_row(where_: &str, target: &str, l: f64, starts: &[(f64, f64)], dt: f64) -> Row {
    let (rates, shortest) = obstacle::phase_rates(None, starts);
    let bound = bounds::modified_greedy_rate(l);
    Row {
        id: "T6",
        setting: format!(
            "{where_}, geodesic error: max over ModifiedGreedy's phases of the per-phase rate; \
             tolerance = dt over the shortest phase"
        ),
        tracker: "modified-greedy".into(),
        target: target.into(),
        lambda: Some(l),
        sigma: 1.0,
        measured: rates.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        bound,
        tolerance: dt / shortest,
        kind: Kind::Upper,
        phases: Some(rates.len()),
        scale: bound,
    }
}

/// Trap k's prescribed length: the branches at depth k (all of one
/// length); NaN past the chain's end.
fn trap_length(tree: &trackability_gadgets::BranchTree, k: usize) -> f64 {
    tree.branches
        .iter()
        .find(|b| b.depth == k)
        .map_or(f64::NAN, |b| b.length)
}

/// A T5 row: the cumulative rate after each trap end against c = 1/2. The
/// theorem is cumulative: after each trap end t_k, (D(t_k) - D(0))/t_k >=
/// c. The realized guarantee there: D(t_k) >= l_k + the trap margin, t_k
/// the measured end (the phases' steps included); the tolerance is its
/// largest shortfall below c.
pub(crate) fn t5_row(
    chain: &trackability_gadgets::UTrapChain,
    o: &ObstacleOutcome,
    tracker: &str,
    l: f64,
) -> Row {
    let tree = &chain.tree;
    let c = &chain.certificate;
    let ends = &o.target_phase_ends;
    let rate = ends
        .iter()
        .map(|&(t, d)| (d - tree.d0) / t)
        .fold(f64::INFINITY, f64::min);
    let shortfall = ends
        .iter()
        .enumerate()
        .map(|(k, &(t, _))| {
            let realized = (trap_length(tree, k) + c.trap_margin.min(0.0) - tree.d0) / t;
            (trackability_gadgets::GUARANTEED_RATE - realized).max(0.0)
        })
        .fold(0.0, f64::max);
    Row {
        id: "T5",
        setting: format!(
            "U-trap chain ({} traps of lengths 2, 4, 8 d0; width {:.3e}, report offset {:.3e}), \
             Euclidean error, D geodesic: min over trap ends t_k of (D(t_k) - D(0))/t_k against c = 1/2 \
             (D >= l_k after trap k, t_k = l_1 + ... + l_k); tolerance = the largest shortfall of the \
             realized guarantee below c (steps of dt, the measured margin {:.1e} of the trap's \
             paths and junction)",
            tree.phases(),
            c.width,
            c.report_offset,
            c.trap_margin
        ),
        tracker: tracker.into(),
        target: "u-trap".into(),
        lambda: Some(l),
        sigma: 1.0,
        measured: rate,
        bound: trackability_gadgets::GUARANTEED_RATE,
        tolerance: shortfall,
        kind: Kind::Lower,
        phases: Some(ends.len()),
        scale: trackability_gadgets::GUARANTEED_RATE,
    }
}

/// T5-tight: junction-wait waits at each junction, so at trap k's end it
/// is exactly the branch's length l_k from the target, and its rate is
/// c up to the phases' rounding to whole steps and the length tuning:
/// (l_k - d0)/t_k with t_k at most k steps longer than l_0 + ... + l_k and
/// l_k tuned to [`trackability_gadgets::LENGTH_TOLERANCE`].
pub(crate) fn t5_tight_row(
    tree: &trackability_gadgets::BranchTree,
    ends: &[(f64, f64)],
    rate: f64,
    l: f64,
) -> Row {
    let c = trackability_gadgets::GUARANTEED_RATE;
    let mut prescribed = 0.0;
    let tolerance = ends
        .iter()
        .enumerate()
        .map(|(k, &(t, _))| {
            prescribed += trap_length(tree, k);
            let rounding = c * (t - prescribed).abs();
            let tuning = trackability_gadgets::LENGTH_TOLERANCE * (trap_length(tree, k) + tree.d0);
            (rounding + tuning) / t
        })
        .fold(0.0, f64::max);
    Row {
        id: "T5-tight",
        setting: format!(
            "junction-wait's T5 run: min over trap ends t_k of (D(t_k) - D(0))/t_k against c = 1/2 \
             (the trap's best response attains it); tolerance = max over k of (c (t_k - l_0 - ... - l_k) \
             + {:e} (l_k + d0))/t_k: phases rounded up to whole steps, lengths tuned",
            trackability_gadgets::LENGTH_TOLERANCE
        ),
        tracker: "junction-wait".into(),
        target: "u-trap".into(),
        lambda: Some(l),
        sigma: 1.0,
        measured: rate,
        bound: c,
        tolerance,
        kind: Kind::Approx,
        phases: Some(ends.len()),
        scale: c,
    }
}

/// T6 against the decoy target on the comb: the case in which
/// ModifiedGreedy's bound is attained (the T6-slope row is taken over
/// these rows).
/// ModifiedGreedy against the decoy target on a comb of `phases` teeth.
///
/// # Errors
/// A comb that cannot be built, a broken rule.
pub(crate) fn play_decoy(
    l: f64,
    phases: usize,
    dt: f64,
) -> Result<(ObstacleOutcome, Arc<trackability_gadgets::Comb>), ReproduceError> {
    let comb = Arc::new(DecoyComb::new(l, 1.0).with_phases(phases).build()?);
    let world = World::new(comb.domain.clone());
    let mut target = DecoyTarget::new(comb.clone(), l);
    let cfg = ObstacleConfig {
        sensor: ObstacleSensor::PathProportional { lambda: l },
        sigma: 1.0,
        horizon: comb.duration,
        dt,
        capture_radius: 0.0,
        max_steps: crate::simulation::DEFAULT_MAX_STEPS,
        tolerances: Default::default(),
        record_every: 1,
    };
    let mut mg = obstacle::GeodesicModifiedGreedy::default();
    let o = obstacle::play_obstacles(
        &world,
        &cfg,
        &mut mg,
        &mut target,
        comb.start,
        comb.target_start,
    )?;
    Ok((o, comb))
}

pub(crate) fn t6_decoy_rows(
    scale: &Scale,
    out: &mut Report,
    progress: &mut impl FnMut(&str),
) -> Result<(), ReproduceError> {
    let dt = scale.gadget_dt;
    for &l in &T7_LAMBDAS {
        let (o, comb) = play_decoy(l, 5, dt)?;
        let label = format!("T6-decoy-modified-greedy-lambda{l}");
        progress(&label);
        let row = t6_row(
            "decoy comb (teeth where ModifiedGreedy's phases start; attains the bound)",
            "decoy",
            l,
            &o.tracker_phase_starts,
            dt,
        );
        out.runs.push(record(
            label,
            &o,
            &comb.domain,
            o.tracker_phase_starts.clone(),
        ));
        out.rows.push(row);
    }
    Ok(())
}

/// What the gadget tree's certificate guarantees at each phase end: the
/// design distance d_(k+1) (d0 (1 + 1/(2 lambda))^(k+1) on the paper's
/// trees, d_k + g_k on the certified ones) less a deficit
/// carried from phase to phase. A phase loses at most its measured entry
/// slack (P4: a path may enter a gadget shorter than through Q(t_i)) and
/// the target's rest at its end (it walks its path, then stands until the
/// step is over while the tracker walks `sigma rest`); a tracker that starts
/// a phase that much nearer reaches that much beyond P3's region, and
/// max(d_a, d_b) is 1-Lipschitz, so the phase ends at least at d_(k+1) +
/// P3 margin - deficit - loss. Returns (d_(k+1), deficit_(k+1)) per phase.
fn t7_guarantee(net: &trackability_gadgets::GadgetNetwork, dt: f64) -> Vec<(f64, f64)> {
    let tree = &net.tree;
    let mut out = Vec::new();
    let mut deficit = 0.0f64;
    for (depth, steps) in tree.phase_steps(dt).into_iter().enumerate() {
        let at = || {
            tree.branches
                .iter()
                .zip(&net.certificates)
                .filter(move |(b, _)| b.depth == depth)
        };
        let rest = at()
            .map(|(b, _)| steps as f64 * dt - b.paths[0].length.min(b.paths[1].length))
            .fold(0.0, f64::max);
        let entry = at()
            .map(|(_, c)| (-c.entry_error).max(0.0))
            .fold(0.0, f64::max);
        // The certified P3 margin (a proved lower bound), not the sampled
        // one (an upper estimate of the true minimum).
        let margin = at()
            .map(|(_, c)| c.certified_growth_margin)
            .fold(f64::INFINITY, f64::min);
        deficit = (deficit + entry + rest - margin).max(0.0);
        out.push((net.design[depth + 1], deficit));
    }
    out
}

/// A row of the cumulative statistic of a game on a gadget tree (T7,
/// T7-tight): min over the target's phase ends t_k of (D(t_k) - D(0))/t_k,
/// lower, against `bound`; its tolerance the most the certificate's
/// guarantee (d_(k+1) - deficit - d0)/t_k, with t_k as played (rounded up
/// to whole steps), falls below the bound.
fn cumulative_row(
    id: &'static str,
    setting: String,
    net: &trackability_gadgets::GadgetNetwork,
    o: &ObstacleOutcome,
    tracker: &str,
    dt: f64,
    bound: f64,
) -> Row {
    let d0 = net.tree.d0;
    let ends = &o.target_phase_ends;
    let measured = ends
        .iter()
        .map(|&(t, d)| (d - d0) / t)
        .fold(f64::INFINITY, f64::min);
    let tolerance = ends
        .iter()
        .zip(&t7_guarantee(net, dt))
        .map(|(&(t, _), &(design, deficit))| (bound - (design - deficit - d0) / t).max(0.0))
        .fold(0.0, f64::max);
    Row {
        id,
        setting,
        tracker: tracker.into(),
        target: "gadget".into(),
        lambda: Some(net.lambda),
        sigma: 1.0,
        measured,
        bound,
        tolerance,
        kind: Kind::Lower,
        phases: Some(ends.len()),
        scale: bound,
    }
}

/// The T7 and T7-invariant rows of one run on a gadget tree.
pub(crate) fn t7_rows_of(
    net: &trackability_gadgets::GadgetNetwork,
    o: &ObstacleOutcome,
    tracker: &str,
    l: f64,
    dt: f64,
) -> [Row; 2] {
    let tree = &net.tree;
    let bound = bounds::gadget_rate(l);
    let ends = &o.target_phase_ends;
    let guarantee = t7_guarantee(net, dt);
    let invariant = ends
        .iter()
        .zip(&guarantee)
        .map(|(&(_, d), &(design, _))| d - design)
        .fold(f64::INFINITY, f64::min);
    let invariant_tolerance = guarantee.iter().map(|g| g.1).fold(0.0, f64::max);
    let phases = ends.len();
    let invariant_row = Row {
        id: "T7-invariant",
        setting:
            "the T7 run: min over phase ends k of D(t_k) - d_k, d_k = d0 (1 + 1/(2 lambda))^k the \
             design distances (the proof's induction); tolerance = the largest deficit the \
             certificate allows (measured P4 entry slack and the target's rest at each phase \
             end, less the certified P3 margin, carried over); scale d0/(2 lambda), the first \
             phase's design growth"
                .into(),
        tracker: tracker.into(),
        target: "gadget".into(),
        lambda: Some(l),
        sigma: 1.0,
        measured: invariant,
        bound: 0.0,
        tolerance: invariant_tolerance,
        kind: Kind::Lower,
        phases: Some(phases),
        scale: tree.d0 / (2.0 * l),
    };
    let setting = format!(
        "gadget tree ({} phases, {} straight depths, sep = d/({} lambda), 2 delta = {:.2e} wide, \
         P2 max {:.3}, P3 min margin {:.2e} sampled, {:.2e} certified), geodesic error: min \
         over phase ends t_k of (D(t_k) - D(0))/t_k (the theorem is cumulative); tolerance = \
         max over k of the bound less the certificate's guarantee (d_k - deficit_k - d0)/t_k \
         at the phase ends as played, with the certified P3 margin",
        tree.phases(),
        tree.straight_depths,
        net.sep_divisor,
        2.0 * net.delta,
        net.report_ratio(),
        net.growth_margin(),
        net.certified_growth_margin()
    );
    let t7_row = cumulative_row("T7", setting, net, o, tracker, dt, bound);
    [invariant_row, t7_row]
}

/// The T7-tight row of one run on a certified tree ([`CertifiedTree`]):
/// as T7, against the tree's certified rate min g_i / ((1 + 1/lambda) d_i).
pub(crate) fn t7_tight_row_of(
    net: &trackability_gadgets::GadgetNetwork,
    o: &ObstacleOutcome,
    tracker: &str,
    l: f64,
    dt: f64,
) -> Row {
    let bound = net.certified_rate();
    let growths: Vec<String> = net
        .certified_growths()
        .iter()
        .zip(&net.design)
        .map(|(g, d)| format!("{:.3}", g * l / d))
        .collect();
    let rung = if net.rung >= 1.0 {
        "a full d/lambda, the Lemma's limit".to_string()
    } else {
        format!(
            "{:.2} d/lambda: the longest on a grid of {} d/lambda that certifies",
            net.rung,
            trackability_gadgets::RUNG_STEP
        )
    };
    let setting = format!(
        "certified gadget tree ({} phases, rungs {rung}; certified P2 max {:.3}; design \
         d_(i+1) = d_i + g_i, certified growths g_i = [{}] d_i/lambda), geodesic error: as \
         T7, against min over phases of g_i/((1 + 1/lambda) d_i) from the certificate (the \
         paper's bound is 1/(2 + 2 lambda), the construction's limit 1/(1 + lambda)); \
         tolerance as T7's",
        net.tree.phases(),
        net.certified_report_ratio(),
        growths.join(", ")
    );
    cumulative_row("T7-tight", setting, net, o, tracker, dt, bound)
}

/// T6 against the gadget target, T7 and T7-invariant, on the paper's tree
/// of each lambda.
pub(crate) fn t7_rows(
    scale: &Scale,
    out: &mut Report,
    progress: &mut impl FnMut(&str),
) -> Result<(), ReproduceError> {
    let dt = scale.gadget_dt;
    for &l in &T7_LAMBDAS {
        let net = GadgetTree::new(l, 1.0, scale.tree_phases).build()?;
        games_on_tree(&net, dt, "T7-gadget", out, progress, |tracker, o, rows| {
            if tracker == "modified-greedy" {
                let where_ = format!("gadget tree ({} phases)", net.tree.phases());
                rows.push(t6_row(&where_, "gadget", l, &o.tracker_phase_starts, dt));
            }
            rows.extend(t7_rows_of(&net, o, tracker, l, dt));
        })?;
    }
    Ok(())
}

/// T7-tight: every tracker on the certified tree of each lambda
/// ([`Scale::tight_phases`] phases).
pub(crate) fn t7_tight_rows(
    scale: &Scale,
    out: &mut Report,
    progress: &mut impl FnMut(&str),
) -> Result<(), ReproduceError> {
    let dt = scale.gadget_dt;
    for &l in &T7_LAMBDAS {
        let net = CertifiedTree::new(l, 1.0, scale.tight_phases).build()?;
        games_on_tree(
            &net,
            dt,
            "T7-tight-gadget",
            out,
            progress,
            |tracker, o, rows| {
                rows.push(t7_tight_row_of(&net, o, tracker, l, dt));
            },
        )?;
    }
    Ok(())
}

/// Plays every obstacle tracker against the gadget target on `net`'s tree
/// (one world for all games) under geodesic error of the net's lambda,
/// keeps each run as `{prefix}-{tracker}-lambda{l}` and lets `rows` add
/// its rows.
fn games_on_tree(
    net: &trackability_gadgets::GadgetNetwork,
    dt: f64,
    prefix: &str,
    out: &mut Report,
    progress: &mut impl FnMut(&str),
    mut rows: impl FnMut(&str, &ObstacleOutcome, &mut Vec<Row>),
) -> Result<(), ReproduceError> {
    let l = net.lambda;
    let tree = Arc::new(net.tree.clone());
    let world = tree_world(&tree)?;
    for tracker in obstacle::OBSTACLE_TRACKER_NAMES {
        let (o, _) = play_branch_on(
            &world,
            &tree,
            ObstacleSensor::PathProportional { lambda: l },
            tracker,
            false,
            dt,
            1.0,
        )?;
        let label = format!("{prefix}-{tracker}-lambda{l}");
        progress(&label);
        out.runs
            .push(record(label, &o, &tree.domain, o.target_phase_ends.clone()));
        rows(tracker, &o, &mut out.rows);
    }
    Ok(())
}

#[cfg(test)]
mod oracle_games {
    use super::*;
    use trackability_gadgets::GadgetTree;

    #[test]
    fn a_game_on_the_oracle_is_the_game_on_the_mesh_engine_step_by_step() {
        // The oracle answers most of a step's questions from recorded
        // expansions and recent locations; the mesh engine searches from
        // scratch. Every step of a three-phase gadget game agrees. The
        // game's walks are answered from the target's forward simulation
        // (each one checked against its query, see `World::walk`).
        let tree = Arc::new(
            GadgetTree::new(4.0, 1.0, 3)
                .build()
                .expect("certified")
                .tree,
        );
        let knowledge = obstacle::Knowledge::of_tree(&tree);
        let oracle = tree_world(&tree).expect("tables within the budget");
        let mesh = World::new(tree.domain.clone()).with_knowledge(knowledge);
        let sensor = ObstacleSensor::PathProportional { lambda: 4.0 };
        let dt = 4e-3;
        let recalled = obstacle::walk_log::recalled();
        let (a, _) = play_branch_on(&oracle, &tree, sensor, "modified-greedy", false, dt, 1.0)
            .expect("rules hold");
        assert!(
            obstacle::walk_log::recalled() - recalled >= a.steps_checked as usize * 9 / 10,
            "the game's walks came from the forward simulation's log"
        );
        let (b, _) = play_branch_on(&mesh, &tree, sensor, "modified-greedy", false, dt, 1.0)
            .expect("rules hold");
        assert!(a.steps_checked > 1000);
        assert_eq!(a.steps_checked, b.steps_checked);
        assert_eq!(a.samples.len(), b.samples.len());
        for (x, y) in a.samples.iter().zip(&b.samples) {
            assert!(
                (x.d - y.d).abs() <= 1e-9 * y.d.max(1.0),
                "t {}: {} vs {}",
                x.t,
                x.d,
                y.d
            );
            assert!(
                (x.p - y.p).norm() <= 1e-9 && (x.q - y.q).norm() <= 1e-9,
                "t {}",
                x.t
            );
        }
    }
}
