//! A mission: the path driven `laps` times, with stations at which the robot stops, dwells and goes on.
//!
//! The route is the path's waypoints repeated, each lap's headings turned on by the lap's full turn, so the
//! joints stay G3 (a lap must end where it starts). A stop at arc length `at` of a lap holds in every lap. The
//! reference stops there as its speed profile says (the step profile at once, the limited one on its
//! deceleration and jerk bounds), waits `dwell` seconds, and starts again: each leg between two stops is one
//! profile from rest to rest.

use crate::spline::SplineEnd;
use agv_core::param::{within, ParamError};
use serde::{Deserialize, Serialize};

/// Most laps of a mission.
pub const MAX_LAPS: u32 = 1000;

/// Longest dwell at a stop (s): a day.
pub const MAX_DWELL: f64 = 86_400.0;

/// How far (m) a lap's end may lie from its start for the lap to repeat.
const CLOSURE: f64 = 1e-9;

/// A station of the mission.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stop {
    /// Where along each lap the robot stops: arc length (m) from the lap's start, strictly inside the lap.
    pub at: f64,
    /// How long it stands there (s). Default 0: it stops and goes on.
    #[serde(default)]
    pub dwell: f64,
}

/// The mission. `Default`: one lap and no stop, the path as it is.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Mission {
    /// How many times the path is driven (1 to [`MAX_LAPS`]); more than one needs a path that ends where it
    /// starts (the UMBmark squares, the figure eight, the warehouse loop). Default 1.
    pub laps: u32,
    /// The stations of each lap, in the order of their `at`.
    pub stops: Vec<Stop>,
}

impl Default for Mission {
    fn default() -> Self {
        Mission { laps: 1, stops: Vec::new() }
    }
}

/// One stretch of the route driven from rest to rest.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leg {
    /// Arc length (m) of the route where the leg starts.
    pub from: f64,
    /// Arc length (m) where it ends.
    pub to: f64,
    /// How long the robot stands at the leg's end before the next leg (s); 0 after the last.
    pub dwell: f64,
}

impl Mission {
    /// True for the default mission: one lap, no stop.
    pub fn is_plain(&self) -> bool {
        self.laps == 1 && self.stops.is_empty()
    }

    /// Checks the laps and the stops' dwells; where the stops lie is checked against the lap by [`Mission::legs`].
    pub fn validate(&self) -> Result<(), ParamError> {
        if !(1..=MAX_LAPS).contains(&self.laps) {
            return Err(ParamError::new("mission.laps", format!("must be in [1, {MAX_LAPS}], got {}", self.laps)));
        }
        for (i, stop) in self.stops.iter().enumerate() {
            within(&format!("mission.stops[{i}].dwell"), stop.dwell, 0.0, MAX_DWELL)?;
            agv_core::param::finite(&format!("mission.stops[{i}].at"), stop.at)?;
            if i > 0 && stop.at <= self.stops[i - 1].at {
                return Err(ParamError::new(
                    format!("mission.stops[{i}].at"),
                    format!("must lie beyond the stop before it, at {} m", self.stops[i - 1].at),
                ));
            }
        }
        Ok(())
    }

    /// The route's waypoints: `lap`'s, driven `laps` times. Refuses more than one lap of a path that does not
    /// end where it starts.
    pub fn route(&self, lap: &[SplineEnd]) -> Result<Vec<SplineEnd>, ParamError> {
        if self.laps == 1 {
            return Ok(lap.to_vec());
        }
        let (first, last) = (lap[0], lap[lap.len() - 1]);
        if first.pose().distance(&last.pose()) > CLOSURE {
            return Err(ParamError::new(
                "mission.laps",
                format!(
                    "more than one lap needs a path that ends where it starts; it ends at ({}, {}), {} m away",
                    last.x,
                    last.y,
                    first.pose().distance(&last.pose())
                ),
            ));
        }
        let turn = last.theta - first.theta;
        let mut route = lap.to_vec();
        for k in 1..self.laps {
            let on = f64::from(k) * turn;
            route.extend(lap[1..].iter().map(|w| SplineEnd { theta: w.theta + on, ..*w }));
        }
        Ok(route)
    }

    /// The legs of a route of `laps` laps of `lap_length` (m) each: one from each stop to the next, the last to
    /// the route's end. Refuses a stop outside (0, `lap_length`).
    pub fn legs(&self, lap_length: f64) -> Result<Vec<Leg>, ParamError> {
        for (i, stop) in self.stops.iter().enumerate() {
            if !(stop.at > 0.0 && stop.at < lap_length) {
                return Err(ParamError::new(
                    format!("mission.stops[{i}].at"),
                    format!("must lie inside the lap, in (0, {lap_length:.3}) m, got {}", stop.at),
                ));
            }
        }
        let mut legs = Vec::with_capacity(self.laps as usize * (self.stops.len() + 1));
        let mut from = 0.0;
        for k in 0..self.laps {
            let lap_start = f64::from(k) * lap_length;
            for stop in &self.stops {
                legs.push(Leg { from, to: lap_start + stop.at, dwell: stop.dwell });
                from = lap_start + stop.at;
            }
        }
        legs.push(Leg { from, to: f64::from(self.laps) * lap_length, dwell: 0.0 });
        Ok(legs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use agv_core::Pose;

    #[test]
    fn legs_run_from_stop_to_stop_in_every_lap() {
        let mission = Mission { laps: 2, stops: vec![Stop { at: 3.0, dwell: 5.0 }, Stop { at: 7.0, dwell: 0.0 }] };
        let legs = mission.legs(10.0).unwrap();
        let ends: Vec<(f64, f64, f64)> = legs.iter().map(|l| (l.from, l.to, l.dwell)).collect();
        assert_eq!(ends, [(0.0, 3.0, 5.0), (3.0, 7.0, 0.0), (7.0, 13.0, 5.0), (13.0, 17.0, 0.0), (17.0, 20.0, 0.0)]);
        assert!(mission.legs(7.0).is_err(), "a stop at the lap's end is refused");
    }

    #[test]
    fn a_route_repeats_a_closed_lap_and_refuses_an_open_one() {
        let closed = [
            SplineEnd::straight(Pose::new(0.0, 0.0, 0.0)),
            SplineEnd::straight(Pose::new(1.0, 1.0, 3.0)),
            SplineEnd::straight(Pose::new(0.0, 0.0, 6.0)),
        ];
        let route = Mission { laps: 3, stops: vec![] }.route(&closed).unwrap();
        let headings: Vec<f64> = route.iter().map(|w| w.theta).collect();
        assert_eq!(headings, [0.0, 3.0, 6.0, 9.0, 12.0, 15.0, 18.0]);
        let open = &closed[..2];
        assert!(Mission { laps: 2, stops: vec![] }.route(open).is_err());
        assert_eq!(Mission::default().route(open).unwrap(), open);
    }

    #[test]
    fn stops_out_of_order_and_bad_dwells_are_refused() {
        let unordered = Mission { laps: 1, stops: vec![Stop { at: 3.0, dwell: 0.0 }, Stop { at: 2.0, dwell: 0.0 }] };
        assert_eq!(unordered.validate().unwrap_err().name, "mission.stops[1].at");
        let negative = Mission { laps: 1, stops: vec![Stop { at: 3.0, dwell: -1.0 }] };
        assert_eq!(negative.validate().unwrap_err().name, "mission.stops[0].dwell");
        assert!(Mission { laps: 0, stops: vec![] }.validate().is_err());
    }
}
