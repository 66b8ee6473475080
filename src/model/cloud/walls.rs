//! What the walls do with a parcel that ended its step outside the domain: located where it
//! reaches a face (`crossing.rs`), it leaves through an outlet or a `pass` face, stops on a
//! `deposit` wall, or bounces off a `reflect` wall and goes on to the step's end, bouncing again
//! where it must. A pure function of the parcel and the step, so that the parcels leaving in a
//! step are resolved on the pool, each on its own; the cloud then counts the outcomes in slot
//! order.

use crate::scene::{CloudDomain, Face, WallLaw};
use crate::solver::{Integrator, Problem};

use super::{Boundary, Leg, Motion, crossing};

/// At most this many bounces of one parcel in one step; then it rests on the wall.
const MAX_BOUNCES: usize = 8;
/// A bounce this close (as a fraction of the step) to the step's end ends the step on the wall.
const RESTING: f64 = 1e-12;

/// Where the walls left a parcel at the step's end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Fate {
    /// Still in the domain (after bouncing, or resting on a wall).
    Inside,
    /// Left through `face` at `time` after the step's start.
    Left {
        /// The face it crossed.
        face: Face,
        /// When, after the step's start \[s\].
        time: f64,
    },
    /// Stopped on the `deposit` wall `face`.
    Deposited(Face),
}

/// The parcel that was at `start` at time `begin` of the step (`span` = (begin, h)) and ended
/// it at `end`, outside the domain, under `problem` (seen from `begin`) with `template`'s method:
/// its motion at the step's end, or where it left or stopped, and its fate. Each leg of its
/// integration that it keeps goes to `ledger` (from, to, how long; not what a wall does to it).
pub(super) fn resolve(
    mut start: Motion,
    mut end: Motion,
    mut problem: Problem,
    template: Integrator,
    (mut begin, h): (f64, f64),
    boundary: Boundary,
    ledger: &mut impl FnMut(Leg),
) -> (Motion, Fate) {
    let domain = boundary.domain;
    for bounce in 0.. {
        let rest = h - begin;
        let (time, face, mut at) = match crossing::locate(&start, &end, &problem, template, rest, domain) {
            Some(c) => {
                ledger((&start, &c.motion, c.time));
                (c.time, c.face, c.motion)
            }
            None => {
                // The motion kept is the end of the whole integration.
                ledger((&start, &end, rest));
                let (time, face) = straight_crossing(&start, &end, domain, rest);
                (time, face, end)
            }
        };
        let (c, wall) = (face.axis(), domain.wall(face));
        match domain.walls[face.index()] {
            // It stays where and as it left.
            WallLaw::Pass => return (at, Fate::Left { face, time: begin + time }),
            WallLaw::Deposit => {
                at.position[c] = wall;
                at.velocity = [0.0; 3];
                return (at, Fate::Deposited(face));
            }
            WallLaw::Reflect => {
                at.position[c] = wall;
                for (k, v) in at.velocity.iter_mut().enumerate() {
                    *v *= if k == c { -boundary.restitution } else { 1.0 - boundary.friction };
                }
                // Velocity Verlet's carried acceleration belongs to the velocity before the bounce.
                at.carried = [f64::NAN; 3];
                begin += time;
                // From the bounce on, the parcel sees the fluid velocity of that time.
                problem = problem.later(time);
                let rest = h - begin;
                if bounce >= MAX_BOUNCES || rest <= RESTING * h {
                    // Bouncing ever lower against the wall (each bounce a shorter flight): it
                    // rests on it for the rest of the step, without its normal velocity.
                    at.velocity[c] = 0.0;
                    return (at, Fate::Inside);
                }
                let Ok((after, _)) = at.advanced(&problem, template, rest) else {
                    at.velocity[c] = 0.0;
                    return (at, Fate::Inside);
                };
                if domain.contains(after.position) {
                    ledger((&at, &after, rest));
                    return (after, Fate::Inside);
                }
                (start, end) = (at, after);
            }
        }
    }
    unreachable!("every bounce returns or goes on")
}

/// Where the straight path from `start` to `end` (outside `domain`) first crosses a face, and
/// after which part of the step of `h`: the fallback where a trial integration fails.
fn straight_crossing(start: &Motion, end: &Motion, domain: &CloudDomain, h: f64) -> (f64, Face) {
    let mut first: Option<(f64, Face)> = None;
    for (c, (&b, &e)) in start.position.iter().zip(&end.position).enumerate() {
        let crossing = if e < domain.min[c] {
            Some(((domain.min[c] - b) / (e - b), Face::of(c, false)))
        } else if e > domain.max[c] {
            Some(((domain.max[c] - b) / (e - b), Face::of(c, true)))
        } else {
            None
        };
        if let Some((fraction, face)) = crossing
            && first.is_none_or(|(f, _)| fraction < f)
        {
            first = Some((fraction, face));
        }
    }
    let (fraction, face) = first.expect("a parcel outside the box is beyond one of its faces");
    (fraction.clamp(0.0, 1.0) * h, face)
}
