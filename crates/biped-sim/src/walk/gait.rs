//! Gait measures: heel strikes and the step counter ([`StepCounter`]), and the fall rules
//! applied to a body state ([`fallen`]).

use super::{Fall, FallRules, StepRules, Walker};
use crate::state::SimState;
use serde::Serialize;

/// One touchdown of a foot after a swing.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct HeelStrike {
    /// Time, s.
    pub time: f64,
    /// 0 right, 1 left.
    pub side: usize,
    /// Landing foot's ankle position x, y (m, world).
    pub x: f64,
    /// See `x`.
    pub y: f64,
    /// Forward distance of the landing ankle ahead of the other ankle, m.
    pub length: f64,
    /// Lateral distance between the ankles, m.
    pub width: f64,
    /// True if it counted as a step (alternating side, long enough, not followed by a fall
    /// within `confirm_time`).
    pub counted: bool,
}

/// Detects heel strikes from the per-foot contact flags (usable on synthetic sequences).
#[derive(Clone, Debug, PartialEq)]
pub struct StepCounter {
    rules: StepRules,
    contact: [bool; 2],
    lift_off: [f64; 2],
    last_side: Option<usize>,
    /// Counted steps so far.
    pub steps: u32,
}

impl StepCounter {
    /// A counter with the feet's contact flags at the start. A foot that starts in the air has
    /// not lifted off, so its first touchdown is not a heel strike.
    pub fn new(rules: StepRules, contact: [bool; 2], time: f64) -> StepCounter {
        let lift = |c: bool| if c { time } else { f64::INFINITY };
        StepCounter {
            rules,
            contact,
            lift_off: [lift(contact[0]), lift(contact[1])],
            last_side: None,
            steps: 0,
        }
    }

    /// Feeds one sample: time (s), contact flags, ankle positions (m, world) of the two feet.
    /// Returns the heel strike if a foot touched down after at least `min_air_time` in the air.
    pub fn update(
        &mut self,
        time: f64,
        contact: [bool; 2],
        ankle: [[f64; 2]; 2],
    ) -> Option<HeelStrike> {
        let mut out = None;
        for side in 0..2 {
            let was = self.contact[side];
            let now = contact[side];
            if was && !now {
                self.lift_off[side] = time;
            }
            if !was && now && time - self.lift_off[side] >= self.rules.min_air_time {
                let o = 1 - side;
                let length = ankle[side][0] - ankle[o][0];
                let width = (ankle[side][1] - ankle[o][1]).abs();
                let counted = self.last_side != Some(side) && length >= self.rules.min_step_length;
                if counted {
                    self.last_side = Some(side);
                    self.steps += 1;
                }
                out = Some(HeelStrike {
                    time,
                    side,
                    x: ankle[side][0],
                    y: ankle[side][1],
                    length,
                    width,
                    counted,
                });
            }
        }
        self.contact = contact;
        out
    }
}
/// The angle of the upper torso's long axis from the vertical, rad (what the tilt rule of
/// [`FallRules`] reads).
pub(crate) fn trunk_tilt(walker: &Walker, st: &SimState) -> f64 {
    st.xrot[walker.trunk()][(2, 2)].clamp(-1.0, 1.0).acos()
}

/// The first fall rule ([`FallRules`]) the state `st` breaks, described; `None` if it stands.
/// `tilt` is [`trunk_tilt`] of `st`.
pub(crate) fn fallen(walker: &Walker, rules: &FallRules, st: &SimState, tilt: f64) -> Option<Fall> {
    // Heights above the ground under the point (a step's level; 0 on flat ground).
    let ground = |x: f64| st.config.step.map_or(0.0, |s| s.height_at(x));
    let z = st.xpos[0].z - ground(st.xpos[0].x);
    if z < rules.min_pelvis_height {
        return Some(Fall::PelvisLow {
            height: z,
            min: rules.min_pelvis_height,
        });
    }
    if tilt > rules.max_trunk_tilt {
        return Some(Fall::TrunkTilted {
            tilt,
            max: rules.max_trunk_tilt,
        });
    }
    if rules.max_pelvis_roll.is_finite() {
        // Pelvic obliquity: the angle of the pelvis's left-right (y) axis from the horizontal,
        // whatever the heading and pitch (the roll r1x when the pitch is 0; unlike that Euler
        // angle it does not jump to pi when the pelvis pitches past the vertical).
        let roll = st.xrot[0][(2, 1)].clamp(-1.0, 1.0).asin();
        if roll.abs() > rules.max_pelvis_roll {
            return Some(Fall::PelvisRolled {
                roll,
                max: rules.max_pelvis_roll,
            });
        }
    }
    if rules.non_foot_contact {
        for (b, (check, tip)) in walker.tips().iter().enumerate() {
            if *check {
                let end = st.xpos[b] + st.xrot[b] * tip;
                let low = (st.xpos[b].z - ground(st.xpos[b].x)).min(end.z - ground(end.x));
                if low <= 0.0 {
                    let segment = walker.body().segments[b].name.clone();
                    return Some(Fall::SegmentOnGround { segment });
                }
            }
        }
    }
    None
}
