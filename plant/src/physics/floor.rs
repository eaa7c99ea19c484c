//! The floor: a uniform grip, and zones with their own: circles (parry2d balls) and simple polygons, convex
//! or not (parry2d's winding-number test; `params.rs` refuses a polygon that crosses itself or has no area).

use super::params::{FrictionZone, Tire, ZoneShape};
use super::tire::Grip;
use parry2d_f64::math::Vector;
use parry2d_f64::query::PointQuery;
use parry2d_f64::shape::Ball;
use parry2d_f64::utils::point_in_poly2d;

enum Area {
    Circle {
        center: Vector,
        ball: Ball,
    },
    /// The vertices in order, and their bounding box (min, max) for a quick rejection.
    Polygon {
        points: Vec<Vector>,
        min: Vector,
        max: Vector,
    },
}

/// Where the floor's grip differs, and what it is elsewhere.
pub struct Floor {
    default: Grip,
    zones: Vec<(Area, Grip)>,
}

impl Floor {
    /// A floor with the tire's coefficients everywhere but in `zones` (the last zone containing a point wins).
    pub fn new(tire: &Tire, zones: &[FrictionZone]) -> Floor {
        let zones = zones
            .iter()
            .map(|z| {
                let area = match &z.shape {
                    ZoneShape::Circle { x, y, radius } => {
                        Area::Circle { center: Vector::new(*x, *y), ball: Ball::new(*radius) }
                    }
                    ZoneShape::Polygon { points } => {
                        let points: Vec<Vector> = points.iter().map(|p| Vector::new(p[0], p[1])).collect();
                        let min = points.iter().fold(Vector::splat(f64::INFINITY), |m, p| m.min(*p));
                        let max = points.iter().fold(Vector::splat(f64::NEG_INFINITY), |m, p| m.max(*p));
                        Area::Polygon { points, min, max }
                    }
                };
                (area, Grip { mu_adhesion: z.mu_adhesion, mu_slide: z.mu_slide })
            })
            .collect();
        Floor { default: Grip { mu_adhesion: tire.mu_adhesion, mu_slide: tire.mu_slide }, zones }
    }

    /// The grip at a floor point (m).
    pub fn grip_at(&self, x: f64, y: f64) -> Grip {
        let p = Vector::new(x, y);
        let mut grip = self.default;
        for (area, zone_grip) in &self.zones {
            let inside = match area {
                Area::Circle { center, ball } => ball.contains_local_point(p - *center),
                Area::Polygon { points, min, max } => {
                    p.x >= min.x && p.y >= min.y && p.x <= max.x && p.y <= max.y && point_in_poly2d(p, points)
                }
            };
            if inside {
                grip = *zone_grip;
            }
        }
        grip
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::params::PhysicsParams;

    fn zone(points: &[[f64; 2]]) -> FrictionZone {
        FrictionZone { shape: ZoneShape::Polygon { points: points.to_vec() }, mu_adhesion: 0.2, mu_slide: 0.15 }
    }

    #[test]
    fn a_non_convex_zone_holds_exactly_its_own_area_not_its_hull() {
        // An L: the notch at (1.5, 1.5) is inside the hull but not the zone.
        let l = zone(&[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]]);
        let params = PhysicsParams { zones: vec![l.clone()], ..Default::default() };
        assert!(params.validate().is_ok());
        let floor = Floor::new(&params.tire, &params.zones);
        assert_eq!(floor.grip_at(0.5, 0.5).mu_adhesion, 0.2);
        assert_eq!(floor.grip_at(1.5, 0.5).mu_adhesion, 0.2);
        assert_eq!(floor.grip_at(1.5, 1.5).mu_adhesion, params.tire.mu_adhesion, "the notch is not in the zone");
        assert_eq!(floor.grip_at(3.0, 0.5).mu_adhesion, params.tire.mu_adhesion);
    }

    #[test]
    fn a_polygon_that_crosses_itself_or_has_no_area_is_refused_by_name() {
        let cases = [
            (zone(&[[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]), "crosses itself"),
            (zone(&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]), "crosses itself"),
            (zone(&[[1.0, 1.0], [1.0, 1.0], [1.0, 1.0]]), "no area"),
            (zone(&[[0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 1.0]]), "crosses itself"),
        ];
        for (z, why) in cases {
            let params =
                PhysicsParams { zones: vec![zone(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]), z], ..Default::default() };
            let e = params.validate().unwrap_err();
            assert_eq!(e.name, "zones[1].points");
            assert!(e.reason.contains(why), "{}", e.reason);
        }
    }
}
