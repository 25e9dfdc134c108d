//! The order in which the recursions visit the body: [`Schedule`], computed once per
//! [`crate::SimState`] from the model's tree.
//!
//! The kinematics (root to leaves over segments) and the articulated-body algorithm (leaves to
//! root, then root to leaves, over DOFs) are chains: each DOF needs the result of its child (or
//! parent) just before it in depth-first order, so the processor waits out the whole latency
//! of one DOF's arithmetic before it can start the next. The limbs are independent chains, so
//! visiting them interleaved (a DOF of the left leg, then one of the right arm, ...) lets the
//! processor overlap one DOF's arithmetic with the next one's.
//!
//! An order changes no value, bit for bit: every quantity of a DOF is computed from the same
//! operands by the same operations whatever the order, as long as (a) every DOF comes after
//! what it reads (children before parents in the backward pass, parents before children in
//! the forward pass and the kinematics) and (b) the articulated inertias that several
//! children *add* into one parent (or into the root) are added in the original order
//! (floating-point addition is not associative). [`Schedule::new`] keeps both; the tests check
//! them and compare the results bit for bit with the depth-first order.

use crate::model::BodyModel;

/// Visiting orders of the body's recursions (indices into `model.segments` / `model.dofs`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Schedule {
    /// Segments, every parent before its children (kinematics).
    pub segments: Vec<usize>,
    /// Joint DOFs, every child before its parent, and the children a parent sums in
    /// decreasing index order (the ABA's backward pass).
    pub backward: Vec<usize>,
    /// Joint DOFs, every parent before its children (the ABA's forward pass).
    pub forward: Vec<usize>,
}

/// Slots a result takes before a dependent may use it, in the list scheduling below: with 2,
/// consecutive items are independent wherever the tree allows (two chains interleaved), which
/// is what one DOF's length of instructions lets the processor overlap.
const LATENCY: usize = 2;

impl Schedule {
    /// The depth-first orders of the model itself (no interleaving): what the recursions did
    /// before the schedule existed, and the reference the tests compare with.
    pub fn depth_first(model: &BodyModel) -> Schedule {
        let n = model.dofs.len();
        Schedule {
            segments: (0..model.segments.len()).collect(),
            backward: (0..n).rev().collect(),
            forward: (0..n).collect(),
        }
    }

    /// Interleaved orders for `model` (module doc).
    pub fn new(model: &BodyModel) -> Schedule {
        let n = model.dofs.len();
        let parent: Vec<Option<usize>> = model.dofs.iter().map(|d| d.parent).collect();
        // Forward pass: a DOF after its parent; prefer the one with the longest chain below.
        let mut height = vec![0usize; n];
        for j in (0..n).rev() {
            if let Some(p) = parent[j] {
                height[p] = height[p].max(height[j] + 1);
            }
        }
        let fwd_preds: Vec<Vec<(usize, usize)>> = parent
            .iter()
            .map(|p| p.map(|p| (p, LATENCY)).into_iter().collect())
            .collect();
        let forward = list_schedule(&fwd_preds, &height, false);

        // Backward pass: a DOF after its children; the children that add into one parent (a
        // parent in another segment) or into the root, in decreasing index order.
        let mut depth = vec![0usize; n];
        for j in 0..n {
            if let Some(p) = parent[j] {
                depth[j] = depth[p] + 1;
            }
        }
        let mut back_preds: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
        // The last child seen (in decreasing index order) that adds into each parent / the root.
        let mut last_adder: Vec<Option<usize>> = vec![None; n];
        let mut last_root_adder: Option<usize> = None;
        for j in (0..n).rev() {
            match parent[j] {
                Some(p) => {
                    back_preds[p].push((j, LATENCY));
                    if model.dofs[p].segment != model.dofs[j].segment {
                        if let Some(prev) = last_adder[p] {
                            back_preds[j].push((prev, 0));
                        }
                        last_adder[p] = Some(j);
                    }
                }
                None => {
                    if let Some(prev) = last_root_adder {
                        back_preds[j].push((prev, 0));
                    }
                    last_root_adder = Some(j);
                }
            }
        }
        let backward = list_schedule(&back_preds, &depth, true);

        // Segments: after the parent segment; prefer the deepest subtree below.
        let nb = model.segments.len();
        let mut seg_height = vec![0usize; nb];
        for b in (0..nb).rev() {
            if let Some(p) = model.segments[b].parent {
                seg_height[p] = seg_height[p].max(seg_height[b] + 1);
            }
        }
        let seg_preds: Vec<Vec<(usize, usize)>> = model
            .segments
            .iter()
            .map(|s| s.parent.map(|p| (p, LATENCY)).into_iter().collect())
            .collect();
        let segments = list_schedule(&seg_preds, &seg_height, false);
        Schedule {
            segments,
            backward,
            forward,
        }
    }

    /// Whether the orders satisfy the rules of the module doc for `model`: each a permutation,
    /// every item after what it reads, the children adding into one parent (or the root) in
    /// decreasing index order.
    pub fn is_valid_for(&self, model: &BodyModel) -> bool {
        let n = model.dofs.len();
        let nb = model.segments.len();
        let position = |order: &[usize], len: usize| -> Option<Vec<usize>> {
            let mut pos = vec![usize::MAX; len];
            if order.len() != len {
                return None;
            }
            for (k, &i) in order.iter().enumerate() {
                if i >= len || pos[i] != usize::MAX {
                    return None;
                }
                pos[i] = k;
            }
            Some(pos)
        };
        let (Some(fwd), Some(back), Some(seg)) = (
            position(&self.forward, n),
            position(&self.backward, n),
            position(&self.segments, nb),
        ) else {
            return false;
        };
        let segments_ok = model
            .segments
            .iter()
            .enumerate()
            .all(|(b, s)| s.parent.is_none_or(|p| seg[p] < seg[b]));
        let mut dofs_ok = true;
        let mut last_adder: Vec<Option<usize>> = vec![None; n];
        let mut last_root_adder: Option<usize> = None;
        for j in (0..n).rev() {
            match model.dofs[j].parent {
                Some(p) => {
                    dofs_ok &= fwd[p] < fwd[j] && back[j] < back[p];
                    if model.dofs[p].segment != model.dofs[j].segment {
                        dofs_ok &= last_adder[p].is_none_or(|prev| back[prev] < back[j]);
                        last_adder[p] = Some(j);
                    }
                }
                None => {
                    dofs_ok &= last_root_adder.is_none_or(|prev| back[prev] < back[j]);
                    last_root_adder = Some(j);
                }
            }
        }
        segments_ok && dofs_ok
    }
}

/// Greedy list scheduling of `preds.len()` items, one per slot: item `i` may take a slot once
/// every `(p, latency)` in `preds[i]` has been placed, and is ready (takes a slot without a
/// wait) from `latency` slots after `p`'s on. Each slot takes a ready item if one is, else the one that will be ready
/// soonest; ties go to the highest `priority`, then to the highest index (`high_first`) or the
/// lowest. Deterministic.
fn list_schedule(
    preds: &[Vec<(usize, usize)>],
    priority: &[usize],
    high_first: bool,
) -> Vec<usize> {
    let n = preds.len();
    let mut slot_of: Vec<Option<usize>> = vec![None; n];
    let mut order = Vec::with_capacity(n);
    for t in 0..n {
        let mut best: Option<(usize, usize, usize)> = None; // (ready slot, item, priority)
        for i in 0..n {
            if slot_of[i].is_some() {
                continue;
            }
            let mut ready = 0;
            let mut placed = true;
            for &(p, lat) in &preds[i] {
                match slot_of[p] {
                    Some(s) => ready = ready.max(s + lat),
                    None => placed = false,
                }
            }
            if !placed {
                continue;
            }
            let ready = ready.max(t);
            let better = match best {
                None => true,
                Some((br, bi, bp)) => {
                    (ready, std::cmp::Reverse(priority[i])) < (br, std::cmp::Reverse(bp))
                        || (ready == br && priority[i] == bp && (i > bi) == high_first)
                }
            };
            if better {
                best = Some((ready, i, priority[i]));
            }
        }
        let (_, i, _) = best.expect("a tree always has an item whose predecessors are placed");
        slot_of[i] = Some(t);
        order.push(i);
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedules_are_valid_and_interleave_the_limbs() {
        for model in [BodyModel::default_3d(), BodyModel::planar()] {
            let s = Schedule::new(&model);
            assert!(s.is_valid_for(&model), "{}: {s:?}", model.name);
            assert!(Schedule::depth_first(&model).is_valid_for(&model));
            // Interleaved: in the backward pass, consecutive DOFs are rarely child and parent.
            let chained = s
                .backward
                .windows(2)
                .filter(|w| model.dofs[w[0]].parent == Some(w[1]))
                .count();
            assert!(chained * 4 < model.dofs.len(), "{}: {s:?}", model.name);
        }
    }

    #[test]
    fn a_wrong_order_is_invalid() {
        let model = BodyModel::default_3d();
        let good = Schedule::new(&model);
        // Children before parents, but the right leg (which adds into the root last) before
        // the left leg and the trunk: the root's sum in another order.
        let mut s = Schedule::depth_first(&model);
        let right_leg: Vec<usize> = (0..model.dofs.len())
            .rev()
            .filter(|&j| {
                let seg = model.segments[model.dofs[j].segment].name.as_str();
                ["thigh_r", "shank_r", "foot_r"].contains(&seg)
            })
            .collect();
        assert_eq!(right_leg.len(), 6, "{right_leg:?}");
        let rest: Vec<usize> = s
            .backward
            .iter()
            .copied()
            .filter(|j| !right_leg.contains(j))
            .collect();
        s.backward = right_leg.iter().copied().chain(rest).collect();
        assert!(!s.is_valid_for(&model));
        // A parent before its child.
        let mut s = good.clone();
        s.forward.reverse();
        assert!(!s.is_valid_for(&model));
        let mut s = good.clone();
        s.segments.reverse();
        assert!(!s.is_valid_for(&model));
        let mut s = good;
        s.backward.pop();
        assert!(!s.is_valid_for(&model));
    }

    /// Steps `model` from joint velocities that disturb the posture under a PD controller with torques that vary
    /// every step, with `schedule`, and returns the bits of every qpos, qvel and qacc of every
    /// step.
    fn trajectory_bits(model: &BodyModel, schedule: Schedule) -> Vec<u64> {
        let cfg = crate::SimConfig::default();
        let pd = crate::PostureController::new(model, 2000.0, 20.0, cfg.dt);
        let mut st = crate::SimState::with_config(model, cfg);
        st.schedule = schedule;
        let nv = st.qvel.len();
        for (i, v) in st.qvel.iter_mut().enumerate().skip(nv - model.dofs.len()) {
            *v = 0.5 * ((i as f64) * 1.7).sin();
        }
        let mut tau = vec![0.0; model.nv()];
        let mut bits = Vec::new();
        for step in 0..1500 {
            pd.torques(model, &st, &mut tau);
            for (i, t) in tau.iter_mut().enumerate() {
                *t += 20.0 * ((step * 7 + i * 13) as f64 * 0.01).sin();
            }
            // The dampings the implicit step reads, as the muscles would set them.
            for (j, d) in st.dof_damping.iter_mut().enumerate() {
                *d = 1.0 + (j as f64) * 0.5;
            }
            let outcome = crate::step(model, &mut st, &tau);
            assert!(outcome.is_ok(), "step {step}: {outcome:?}");
            let all = st.qpos.iter().chain(&st.qvel).chain(&st.qacc);
            bits.extend(all.map(|x| x.to_bits()));
        }
        bits
    }

    #[test]
    fn interleaved_orders_give_the_depth_first_bits() {
        for model in [BodyModel::default_3d(), BodyModel::planar()] {
            let new = trajectory_bits(&model, Schedule::new(&model));
            let old = trajectory_bits(&model, Schedule::depth_first(&model));
            assert!(new == old, "{}: trajectories differ", model.name);
        }
    }

    #[test]
    fn a_wrong_root_sum_order_changes_the_bits() {
        // The check above can fail: adding the root's children in another order changes the
        // last bits of the trajectory.
        let model = BodyModel::default_3d();
        let mut s = Schedule::depth_first(&model);
        let right_leg: Vec<usize> = (0..6).rev().collect();
        let rest: Vec<usize> = s.backward.iter().copied().filter(|j| *j >= 6).collect();
        s.backward = right_leg.into_iter().chain(rest).collect();
        assert!(!s.is_valid_for(&model));
        assert!(
            trajectory_bits(&model, s) != trajectory_bits(&model, Schedule::depth_first(&model))
        );
    }
}
