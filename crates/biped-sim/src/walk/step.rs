//! One control step of a walk ([`walk_step`]): the pipeline, one call per stage, each stage a
//! function of (walker, config, data). The order and what each stage reads and writes are in
//! the [`crate::walk`] module doc.

use super::gait::{fallen, trunk_tilt};
use super::push;
use super::{EndReason, Feedback, Frame, Recorder, WalkConfig, WalkData, WalkDivergence, Walker};
use crate::sim::StepOutcome;
use crate::terminals::{NUM_READABLE_SENSORS, NUM_SENSORS};
use crate::timers::Stage;
use crate::{muscle, neural};

/// What [`walk_step`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepStatus {
    /// The step was taken and the walk goes on.
    Running,
    /// The walk has ended ([`WalkData::end`] says why); further calls do nothing.
    Ended,
}

impl StepStatus {
    /// True for [`StepStatus::Running`].
    pub fn is_running(self) -> bool {
        self == StepStatus::Running
    }
}

/// Advances the walk by one control step (`cfg.dt`): sensors, feedback, neurons, muscles, aid,
/// body, gait. Returns [`StepStatus::Ended`] without doing anything once the walk has ended (a
/// fall, a divergence, the step stop rule, or the time limit when no step is left). `cfg` must
/// be the configuration `data` was made with.
#[inline]
pub fn walk_step(
    walker: &Walker,
    cfg: &WalkConfig,
    data: &mut WalkData,
    fb: &mut dyn Feedback,
) -> StepStatus {
    step_observed(walker, cfg, data, fb, None)
}

/// [`walk_step`], showing `rec` the state after the sensor stage when a frame is due (every
/// [`Recorder::interval`] seconds, from the first step on).
#[inline]
pub fn walk_step_recorded(
    walker: &Walker,
    cfg: &WalkConfig,
    data: &mut WalkData,
    fb: &mut dyn Feedback,
    rec: &mut dyn Recorder,
) -> StepStatus {
    step_observed(walker, cfg, data, fb, Some(rec))
}

#[inline(always)]
fn step_observed(
    walker: &Walker,
    cfg: &WalkConfig,
    data: &mut WalkData,
    fb: &mut dyn Feedback,
    rec: Option<&mut dyn Recorder>,
) -> StepStatus {
    if data.end.is_some() {
        return StepStatus::Ended;
    }
    if data.steps_taken >= data.step_limit {
        data.end = Some(EndReason::TimeLimit);
        return StepStatus::Ended;
    }
    data.steps_taken += 1;
    if let Some(t) = data.timers.as_mut() {
        t.begin_step();
    }
    // 1. Sensors: the sensor vector from the body state and the neuron outputs (the extra
    //    sensors only for a controller or a recorder that reads them).
    let all = rec.is_some() || fb.sensors_read() > NUM_SENSORS;
    if let Err(end) = sensors(walker, data, all) {
        return ended(data, end);
    }
    if let Some(r) = rec {
        record_due(walker, data, r);
    }
    lap(data, Stage::Terminals);
    // 2. Feedback networks: f_{2k} of each oscillator.
    if let Err(e) = fb.feedback(&data.sensors, &mut data.feedback) {
        return ended(data, EndReason::Diverged(WalkDivergence::Feedback(e)));
    }
    lap(data, Stage::Feedback);
    // 3. Neural oscillators: one Euler step.
    neural::step(walker.neural(), &mut data.neurons, &data.feedback, cfg.dt);
    lap(data, Stage::Neural);
    // 4. Muscles: neuron outputs -> activations -> forces -> joint torques.
    muscles(walker, cfg, data);
    lap(data, Stage::Muscles);
    // 5. Aid, ground and pushes: the training-only balance aid (off by default; its size
    //    integrated as `aid_impulse`), a slope's tilt of gravity (flat by default), then the
    //    pushes active in this step, the last two as J^T F (none by default).
    let aid = cfg.assist.apply(
        walker.body(),
        walker.trunk(),
        &mut data.state,
        &mut data.tau,
    );
    data.aid_impulse += aid * cfg.dt;
    cfg.ground.apply(walker.body(), &data.state, &mut data.tau);
    if !data.pushes.is_empty() {
        let step = data.steps_taken - 1;
        let (st, strikes) = (&data.state, &data.strikes);
        push::apply(
            walker.body(),
            st,
            strikes,
            step,
            cfg.dt,
            &mut data.pushes,
            &mut data.tau,
        );
    }
    lap(data, Stage::Aid);
    // 6. Body: one physics step.
    let outcome = crate::sim::step(walker.body(), &mut data.state, &data.tau);
    lap(data, Stage::Body);
    if let Err(end) = body_outcome(data, outcome) {
        return ended(data, end);
    }
    // 7. Gait: heel strikes, falls, the step stop rule.
    let status = gait(walker, cfg, data);
    lap(data, Stage::Gait);
    status
}

/// Ends the walk with `end`.
fn ended(data: &mut WalkData, end: EndReason) -> StepStatus {
    data.end = Some(end);
    StepStatus::Ended
}

/// Adds the time since the last lap to `stage` when timing.
#[inline(always)]
fn lap(data: &mut WalkData, stage: Stage) {
    if let Some(t) = data.timers.as_mut() {
        t.lap(stage);
    }
}

/// Sensor stage: fills `data.sensors` (the GP terminals, and with `all` the extra sensors); a
/// non-finite sensor ends the walk as diverged.
#[inline(always)]
fn sensors(walker: &Walker, data: &mut WalkData, all: bool) -> Result<(), EndReason> {
    let y = &data.neurons.y;
    let n = if all {
        NUM_READABLE_SENSORS
    } else {
        NUM_SENSORS
    };
    let out = &mut data.sensors[..n];
    walker.layout().fill(walker.body(), &data.state, y, out);
    match out.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(i) => Err(EndReason::Diverged(WalkDivergence::Sensor {
            name: walker.sensor_names()[i].clone(),
            value: data.sensors[i],
        })),
    }
}

/// Shows `rec` the current state if a frame is due (with the pushes acting in this step, their
/// phase starts resolved first as the push stage would).
fn record_due(walker: &Walker, data: &mut WalkData, rec: &mut dyn Recorder) {
    if data.state.time >= data.next_frame - 1e-12 {
        if !data.pushes.is_empty() {
            push::resolve_starts(&data.strikes, data.state.config.dt, &mut data.pushes);
        }
        rec.record(&Frame::now(walker, data, data.steps_taken - 1));
        data.next_frame += rec.interval().max(0.0);
        data.last_frame = data.state.time;
    }
}

/// Shows `rec` the final state unless it was just recorded (so a recording shows the end, the
/// fall); a walk that never started shows nothing. Call once the walk has ended.
pub fn record_final(walker: &Walker, data: &mut WalkData, rec: &mut dyn Recorder) {
    if data.started && data.state.time > data.last_frame {
        let y = &data.neurons.y;
        walker
            .layout()
            .fill(walker.body(), &data.state, y, &mut data.sensors);
        if !data.pushes.is_empty() {
            push::resolve_starts(&data.strikes, data.state.config.dt, &mut data.pushes);
        }
        // The frame before the step that was not taken.
        rec.record(&Frame::now(walker, data, data.steps_taken));
    }
}

/// Muscle stage: writes the joint torques into `data.tau`.
#[inline(always)]
fn muscles(walker: &Walker, cfg: &WalkConfig, data: &mut WalkData) {
    muscle::muscles(
        walker.resolved_muscles(),
        walker.body(),
        &data.state,
        &data.neurons.y,
        &mut data.muscles,
        &mut data.tau,
        cfg.dt,
    );
    // The muscles' damping goes with their torques: the body step treats it implicitly.
    data.state
        .dof_damping
        .copy_from_slice(&data.muscles.damping);
}

/// The body step's outcome: a diverged step or rejected torques end the walk as diverged;
/// otherwise the step is the last good one.
#[inline(always)]
fn body_outcome(data: &mut WalkData, outcome: StepOutcome) -> Result<(), EndReason> {
    let st = &data.state;
    match outcome {
        StepOutcome::Ok => {
            data.last_good_x = st.sensors.com.x;
            Ok(())
        }
        StepOutcome::Diverged(divergence) => Err(EndReason::Diverged(WalkDivergence::Body {
            time: st.time,
            divergence,
        })),
        StepOutcome::BadInput { reason } => Err(EndReason::Diverged(WalkDivergence::Torques {
            time: st.time,
            reason,
        })),
    }
}

/// Gait stage: counts heel strikes, applies the fall rules (a fall takes back the strikes of
/// the collapse) and the stop rule.
#[inline(always)]
fn gait(walker: &Walker, cfg: &WalkConfig, data: &mut WalkData) -> StepStatus {
    let st = &data.state;
    let feet = walker.feet();
    let ankles = feet.map(|b| [st.xpos[b].x, st.xpos[b].y]);
    if let Some(h) = data
        .counter
        .update(st.time, st.sensors.foot_contact, ankles)
    {
        data.strikes.push(h);
    }
    let confirm = cfg.steps.confirm_time;
    let tilt = trunk_tilt(walker, st);
    data.lean.add(tilt);
    if let Some(why) = fallen(walker, &cfg.fall, st, tilt) {
        let now = st.time;
        data.fall_time = Some(now);
        // Strikes just before the fall are part of the collapse, not steps.
        for h in data.strikes.iter_mut() {
            if h.counted && h.time > now - confirm {
                h.counted = false;
                data.counter.steps -= 1;
            }
        }
        return ended(data, EndReason::Fell(why));
    }
    let now = st.time;
    let confirmed = data
        .strikes
        .iter()
        .filter(|h| h.counted && h.time <= now - confirm)
        .count() as u32;
    if cfg.stop_after_steps > 0 && confirmed >= cfg.stop_after_steps {
        // Timed as gait, as the rest of this stage.
        data.end = Some(EndReason::Steps);
        return StepStatus::Ended;
    }
    StepStatus::Running
}
