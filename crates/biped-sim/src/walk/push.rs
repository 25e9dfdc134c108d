//! Pushes: force pulses on named segments ([`Push`], the `[walk] pushes` array) and the push
//! stage of [`super::walk_step`], which adds each active push to the generalized forces as
//! `J^T F` ([`crate::external::add_point_force`]) at the segment's centre of mass.
//!
//! A push starts at a time (`start_s`) or at a phase of the right foot's stride (`start =
//! { heel_strike = n, phase = x }`): `x` of the way from the right foot's n-th heel strike (every
//! touchdown the step counter detects, counted or not, 1 = the first) to the next, the stride's
//! duration taken as the one that ended at strike n (the previous right-foot stride, the only
//! one known then), so `phase > 0` needs `n >= 2`. Start and duration are rounded to whole
//! control steps: a push of `duration_s` at `dt` acts for `round(duration_s / dt)` steps from
//! the first step that begins at its start, and its impulse is `magnitude_n` times that many
//! `dt`.

use super::config::{err, ConfigError, MAX_SECONDS};
use super::gait::HeelStrike;
use crate::external::add_point_force;
use crate::model::BodyModel;
use crate::state::SimState;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// One push (a `[[walk.pushes]]` entry).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Push {
    /// The segment pushed (a body model segment name, e.g. `"pelvis"`); the force acts at its
    /// centre of mass.
    pub segment: String,
    /// Direction in the world (x forward, y left, z up); normalised, so only its direction
    /// matters.
    pub direction: [f64; 3],
    /// Force, N (>= 0).
    pub magnitude_n: f64,
    /// How long the force acts, s (> 0; rounded to whole control steps).
    pub duration_s: f64,
    /// Start time, s (>= 0). Exactly one of `start_s` and `start`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start_s: Option<f64>,
    /// Start at a phase of the right foot's stride (module doc).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<PhaseStart>,
}

/// A push's start as a phase of the right foot's stride (module doc).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhaseStart {
    /// The right foot's heel strike the phase counts from, 1 = the first.
    pub heel_strike: u32,
    /// Fraction of the stride after that strike, in [0, 1).
    pub phase: f64,
}

impl Push {
    /// Checks the push; errors name the key as `pushes[i].key`.
    pub(crate) fn validate(&self, i: usize) -> Result<(), ConfigError> {
        let key = |k: &str| format!("pushes[{i}].{k}");
        if self.segment.is_empty() {
            return err(key("segment"), "must name a segment");
        }
        let d = Vector3::from(self.direction);
        if !(d.iter().all(|x| x.is_finite()) && d.norm() > 0.0) {
            return err(
                key("direction"),
                format!("must be a finite non-zero vector, got {:?}", self.direction),
            );
        }
        if !(self.magnitude_n.is_finite() && self.magnitude_n >= 0.0) {
            let v = self.magnitude_n;
            return err(
                key("magnitude_n"),
                format!("must be a force >= 0 N, got {v}"),
            );
        }
        if !(self.duration_s.is_finite() && self.duration_s > 0.0 && self.duration_s <= MAX_SECONDS)
        {
            let v = self.duration_s;
            return err(
                key("duration_s"),
                format!("must be in (0, {MAX_SECONDS}] s, got {v}"),
            );
        }
        match (self.start_s, self.start) {
            (Some(_), Some(_)) | (None, None) => err(
                key("start_s"),
                "give exactly one of start_s (a time, s) and start (= { heel_strike, phase })",
            ),
            (Some(t), None) if !(t.is_finite() && (0.0..=MAX_SECONDS).contains(&t)) => err(
                key("start_s"),
                format!("must be a time in [0, {MAX_SECONDS}] s, got {t}"),
            ),
            (None, Some(s)) if s.heel_strike == 0 => {
                err(key("start.heel_strike"), "counts from 1 (the first strike)")
            }
            (None, Some(s)) if !(s.phase.is_finite() && (0.0..1.0).contains(&s.phase)) => err(
                key("start.phase"),
                format!("must be in [0, 1), got {}", s.phase),
            ),
            (None, Some(s)) if s.phase > 0.0 && s.heel_strike < 2 => err(
                key("start.heel_strike"),
                "must be >= 2 with phase > 0 (the stride's duration is the previous one's)",
            ),
            _ => Ok(()),
        }
    }

    /// Checks the segment name against `body`.
    pub(crate) fn check_body(&self, i: usize, body: &BodyModel) -> Result<(), ConfigError> {
        if body.segment_index(&self.segment).is_some() {
            return Ok(());
        }
        let names: Vec<&str> = body.segments.iter().map(|s| s.name.as_str()).collect();
        err(
            format!("pushes[{i}].segment"),
            format!(
                "no segment {:?} in body {:?} (segments: {})",
                self.segment,
                body.name,
                names.join(", ")
            ),
        )
    }
}

/// A push during a walk (in [`super::WalkData`]): its segment, force and steps.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PushRun {
    /// Segment index.
    segment: usize,
    /// Force, N, world.
    force: Vector3<f64>,
    /// The phase start, if it is one.
    phase: Option<PhaseStart>,
    /// First control step (0-based) the force acts in; `None` until a phase start is known.
    start_step: Option<u64>,
    /// Control steps the force acts in.
    steps: u64,
}

impl PushRun {
    /// The pushes of `pushes` for `body` at time step `dt` (the config is valid).
    pub(crate) fn resolve(pushes: &[Push], body: &BodyModel, dt: f64) -> Vec<PushRun> {
        pushes
            .iter()
            .map(|p| PushRun {
                segment: body.segment_index(&p.segment).unwrap_or(0),
                force: Vector3::from(p.direction).normalize() * p.magnitude_n,
                phase: p.start,
                start_step: p.start_s.map(|t| (t / dt).round() as u64),
                steps: ((p.duration_s / dt).round() as u64).max(1),
            })
            .collect()
    }

    /// The pushed segment's index.
    pub(crate) fn segment(&self) -> usize {
        self.segment
    }

    /// The force acting in control step `step` (0-based), N, world: zero outside the push's
    /// steps or while its start is unknown.
    pub(crate) fn force_in(&self, step: u64) -> Vector3<f64> {
        match self.start_step {
            Some(start) if (start..start + self.steps).contains(&step) => self.force,
            _ => Vector3::zeros(),
        }
    }

    /// Control step the push ends before (`None` while its start is unknown).
    pub(crate) fn end_step(&self) -> Option<u64> {
        self.start_step.map(|s| s + self.steps)
    }

    /// The push's report (`dt`, s, the walk's time step).
    pub(crate) fn report(&self, spec: &Push, dt: f64) -> PushReport {
        PushReport {
            segment: spec.segment.clone(),
            direction: self
                .force
                .try_normalize(0.0)
                .map_or(spec.direction, |d| d.into()),
            magnitude_n: spec.magnitude_n,
            duration_s: self.steps as f64 * dt,
            start_s: self.start_step.map(|s| s as f64 * dt),
            impulse_ns: spec.magnitude_n * self.steps as f64 * dt,
        }
    }
}

/// What a push did, in the walk's report ([`super::WalkResult::pushes`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PushReport {
    /// The segment pushed.
    pub segment: String,
    /// Unit direction, world.
    pub direction: [f64; 3],
    /// Force, N.
    pub magnitude_n: f64,
    /// Duration as applied (whole control steps), s.
    pub duration_s: f64,
    /// When it started, s; `None` if the walk ended before its start.
    pub start_s: Option<f64>,
    /// Impulse, N s (`magnitude_n * duration_s`; delivered whole only if the walk lasted).
    pub impulse_ns: f64,
}

/// Resolves the phase starts whose heel strike has happened (`strikes`, the walk's so far; `dt`,
/// s, its time step). A pure function of the strikes, so calling it again in the same step (the
/// recorder's frame, then the push stage) changes nothing.
pub(crate) fn resolve_starts(strikes: &[HeelStrike], dt: f64, pushes: &mut [PushRun]) {
    for p in pushes.iter_mut() {
        if p.start_step.is_none() {
            p.start_step = p.phase.and_then(|ph| phase_start(strikes, ph, dt));
        }
    }
}

/// The push stage of control step `step` (0-based): resolves phase starts from the heel strikes
/// so far and adds every active push's generalized forces to `tau`.
pub(crate) fn apply(
    body: &BodyModel,
    st: &SimState,
    strikes: &[HeelStrike],
    step: u64,
    dt: f64,
    pushes: &mut [PushRun],
    tau: &mut [f64],
) {
    resolve_starts(strikes, dt, pushes);
    for p in pushes.iter() {
        let Some(start) = p.start_step else { continue };
        if (start..start + p.steps).contains(&step) {
            let b = p.segment;
            add_point_force(body, st, b, &st.xcom[b], &p.force, tau);
        }
    }
}

/// The start step of a phase start once the right foot's `heel_strike`-th strike has happened.
fn phase_start(strikes: &[HeelStrike], ph: PhaseStart, dt: f64) -> Option<u64> {
    let n = ph.heel_strike as usize;
    let mut right = strikes.iter().filter(|h| h.side == 0).map(|h| h.time);
    let (prev, at) = if n >= 2 {
        let prev = right.nth(n - 2)?;
        (prev, right.next()?)
    } else {
        let at = right.next()?;
        (at, at)
    };
    Some(((at + ph.phase * (at - prev)) / dt).round() as u64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensors::momentum;
    use crate::walk::{walk_step, WalkConfig, WalkData, Walker, ZeroFeedback};

    fn push_at(t: f64) -> Push {
        Push {
            segment: "pelvis".into(),
            direction: [1.0, 0.5, 0.2],
            magnitude_n: 50.0,
            duration_s: 0.1,
            start_s: Some(t),
            start: None,
        }
    }

    /// Linear momentum at the configuration of `at` with the velocities of `vel`.
    fn momentum_with(walker: &Walker, at: &SimState, vel: &SimState) -> Vector3<f64> {
        let mut s = at.clone();
        s.qvel.copy_from_slice(&vel.qvel);
        s.refresh(walker.body());
        momentum(walker.body(), &s).0
    }

    /// The 3D walker lifted 1.5 m into the air, muscles and oscillators running: the momentum
    /// a push adds over its 200 steps, each step against the same step without it, is its
    /// impulse to 1e-9 N s; and the whole walk's momentum change is gravity's impulse plus the
    /// push's up to the integrator's error.
    #[test]
    fn momentum_change_equals_impulse_on_an_airborne_body() {
        let walker = Walker::default_3d();
        let cfg = WalkConfig {
            seconds: 0.15,
            stop_after_steps: 0,
            pushes: vec![push_at(0.01)],
            ..WalkConfig::default()
        };
        let mut data = WalkData::new(&walker, &cfg);
        data.state.qpos[2] += 1.5;
        data.state.refresh(walker.body());
        let (p_start, _) = momentum(walker.body(), &data.state);
        let mut added = Vector3::zeros();
        loop {
            let before = data.state.clone();
            let mut unpushed = data.clone();
            unpushed.pushes.clear();
            walk_step(&walker, &cfg, &mut unpushed, &mut ZeroFeedback);
            if !walk_step(&walker, &cfg, &mut data, &mut ZeroFeedback).is_running() {
                break;
            }
            added += momentum_with(&walker, &before, &data.state)
                - momentum_with(&walker, &before, &unpushed.state);
        }
        assert!(data.state.contacts.iter().all(|c| !c.active));
        let r = data.result(&walker, &cfg);
        assert_eq!(r.end.reason(), "time_limit", "{}", r.end);
        let report = &r.pushes[0];
        assert_eq!(report.start_s, Some(0.01));
        assert!((report.duration_s - 0.1).abs() < 1e-12);
        let impulse = Vector3::from(report.direction) * report.impulse_ns;
        assert!((report.impulse_ns - 5.0).abs() < 1e-12);
        assert!((added - impulse).norm() < 1e-9, "{added} vs {impulse}");
        let (p_end, _) = momentum(walker.body(), &data.state);
        let m = walker.body().total_mass();
        let gravity = Vector3::new(0.0, 0.0, -m * walker.body().gravity * data.state.time);
        let err = (p_end - p_start - gravity - impulse).norm();
        assert!(err < 1e-2 * impulse.norm(), "integrator error {err} N s");
    }

    /// Phase starts: from the right foot's n-th strike plus the phase of the previous right
    /// stride; left strikes are ignored; unknown until the strike has happened.
    #[test]
    fn phase_start_counts_right_strikes_and_the_previous_stride() {
        let strike = |time: f64, side: usize| HeelStrike {
            time,
            side,
            x: 0.0,
            y: 0.0,
            length: 0.1,
            width: 0.1,
            counted: true,
        };
        let s = [
            strike(0.5, 0),
            strike(0.9, 1),
            strike(1.5, 0),
            strike(2.0, 1),
        ];
        let dt = 0.0005;
        let at = |n, phase| {
            phase_start(
                &s,
                PhaseStart {
                    heel_strike: n,
                    phase,
                },
                dt,
            )
        };
        assert_eq!(at(1, 0.0), Some(1000));
        assert_eq!(at(2, 0.0), Some(3000));
        assert_eq!(at(2, 0.25), Some(3500));
        assert_eq!(at(3, 0.0), None);
    }

    /// Bad pushes are errors naming the key.
    #[test]
    fn bad_pushes_are_errors_naming_the_key() {
        fn ph(heel_strike: u32, phase: f64) -> Option<PhaseStart> {
            Some(PhaseStart { heel_strike, phase })
        }
        // Each case edits a good push (started at 1 s, or by phase where `start_s` is None).
        type Edit = fn(&mut Push);
        let cases: [(Edit, &str); 11] = [
            (|q| q.direction = [0.0; 3], "direction"),
            (|q| q.direction = [f64::NAN, 0.0, 1.0], "direction"),
            (|q| q.magnitude_n = -1.0, "magnitude_n"),
            (|q| q.duration_s = 0.0, "duration_s"),
            (|q| q.start_s = Some(-1.0), "start_s"),
            (|q| q.start_s = None, "start_s"),
            (|q| q.start = ph(2, 0.0), "start_s"),
            (
                |q| (q.start_s, q.start) = (None, ph(0, 0.0)),
                "start.heel_strike",
            ),
            (
                |q| (q.start_s, q.start) = (None, ph(1, 0.5)),
                "start.heel_strike",
            ),
            (|q| (q.start_s, q.start) = (None, ph(2, 1.0)), "start.phase"),
            (|q| q.segment = "tail".into(), "segment"),
        ];
        for (edit, key) in cases {
            let mut p = push_at(1.0);
            edit(&mut p);
            let cfg = WalkConfig {
                pushes: vec![push_at(1.0), p],
                ..WalkConfig::default()
            };
            let e = cfg.validate_for(&BodyModel::default_3d()).unwrap_err();
            assert_eq!(e.field, format!("pushes[1].{key}"), "{e}");
        }
    }

    /// Pushes whose end overflows the walk's clock, an unknown segment (the error names the
    /// segments there are) and an unknown key in TOML are errors too.
    #[test]
    fn huge_times_unknown_segments_and_keys_are_errors() {
        let p = push_at(1.0);
        for huge in [
            Push {
                duration_s: 1e300,
                ..p.clone()
            },
            Push {
                start_s: Some(1e300),
                ..p.clone()
            },
        ] {
            let e = WalkConfig {
                pushes: vec![huge],
                ..WalkConfig::default()
            }
            .validate()
            .unwrap_err();
            assert!(
                e.field == "pushes[0].duration_s" || e.field == "pushes[0].start_s",
                "{e}"
            );
        }
        let e = WalkConfig {
            pushes: vec![Push {
                segment: "tail".into(),
                ..p
            }],
            ..WalkConfig::default()
        }
        .validate_for(&BodyModel::default_3d())
        .unwrap_err()
        .to_string();
        assert!(e.contains("\"tail\"") && e.contains("pelvis"), "{e}");
        // From TOML: serde names unknown keys.
        let e = toml::from_str::<WalkConfig>(
            "pushes = [{ segment = \"pelvis\", direction = [1, 0, 0], magnitude_n = 5, duration_s = 0.1, start_s = 1, strat = 2 }]",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("strat"), "{e}");
    }

    /// No pushes: nothing is written to files (so run hashes stay), and a push round-trips.
    #[test]
    fn pushes_are_written_only_when_there_are_some() {
        let plain = toml::to_string(&WalkConfig::default()).unwrap();
        assert!(!plain.contains("pushes"), "{plain}");
        let cfg = WalkConfig {
            pushes: vec![
                push_at(2.0),
                Push {
                    start_s: None,
                    start: Some(PhaseStart {
                        heel_strike: 3,
                        phase: 0.25,
                    }),
                    ..push_at(0.0)
                },
            ],
            ..WalkConfig::default()
        };
        let text = toml::to_string(&cfg).unwrap();
        assert_eq!(toml::from_str::<WalkConfig>(&text).unwrap(), cfg, "{text}");
    }
}
