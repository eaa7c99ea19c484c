//! The floor: a uniform grip, and zones (parry2d shapes) with their own.

use super::params::{FrictionZone, Tire, ZoneShape};
use super::tire::Grip;
use parry2d_f64::math::Vector;
use parry2d_f64::query::PointQuery;
use parry2d_f64::shape::{Ball, ConvexPolygon};

enum Area {
    Circle { center: Vector, ball: Ball },
    Polygon(ConvexPolygon),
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
            .filter_map(|z| {
                let area = match &z.shape {
                    ZoneShape::Circle { x, y, radius } => {
                        Area::Circle { center: Vector::new(*x, *y), ball: Ball::new(*radius) }
                    }
                    ZoneShape::Polygon { points } => {
                        let points: Vec<Vector> = points.iter().map(|p| Vector::new(p[0], p[1])).collect();
                        Area::Polygon(ConvexPolygon::from_convex_hull(&points)?)
                    }
                };
                Some((area, Grip { mu_adhesion: z.mu_adhesion, mu_slide: z.mu_slide }))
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
                Area::Polygon(polygon) => polygon.contains_local_point(p),
            };
            if inside {
                grip = *zone_grip;
            }
        }
        grip
    }
}
