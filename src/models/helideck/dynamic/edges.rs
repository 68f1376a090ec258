//! The flight deck's edges around the landing spot (MODEL.md section 9): a wheel's contact point past one
//! is off the deck (status 5 in the dynamic mode).

use nalgebra::Vector2;

/// The landing spot's distances to the flight deck's edges, m, deck axes (the FMU's `deck.edgeForward`,
/// `deck.edgeAft`, `deck.edgePort`, `deck.edgeStarboard`). The landing spot is the deck point below the
/// c.g. in its level static state; a wheel's contact point past an edge is off the deck (status 5 in the
/// dynamic mode). MODEL.md section 9.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeckEdges {
    /// To the hangar face (deck +x).
    pub forward_m: f64,
    /// To the aft edge (deck -x).
    pub aft_m: f64,
    /// To the port edge (deck +y).
    pub port_m: f64,
    /// To the starboard edge (deck -y).
    pub starboard_m: f64,
}

impl DeckEdges {
    /// A frigate's flight deck, estimates: about 20-25 m long and 13-15 m wide, hangar door forward, safety
    /// nets at the edges (issue 19); the spot (the deck's landing circle) about 10 m aft of the hangar face on
    /// a 22 m deck, on the centre line of a 14 m wide deck.
    pub const FRIGATE: DeckEdges = DeckEdges { forward_m: 10.0, aft_m: 12.0, port_m: 7.0, starboard_m: 7.0 };

    // `validate` (each distance within [`EDGE_RANGE_M`](super::EDGE_RANGE_M)) is the field declaration's
    // (super::super::conditions).

    /// The distance in the deck plane from a point (H x, y relative to the landing spot, m) to the nearest
    /// edge, m: negative past an edge. The heading `psi` turns H into deck axes (`x_D = Rz(psi) x_H`).
    pub fn margin(&self, heading_rad: f64, p_h: Vector2<f64>) -> f64 {
        let (s, c) = heading_rad.sin_cos();
        let (x, y) = (c * p_h.x - s * p_h.y, s * p_h.x + c * p_h.y);
        (self.forward_m - x).min(self.aft_m + x).min(self.port_m - y).min(self.starboard_m + y)
    }

    /// The least [`DeckEdges::margin`] over `points` (`f64::INFINITY` for none).
    pub fn least_margin(&self, heading_rad: f64, points: impl Iterator<Item = Vector2<f64>>) -> f64 {
        points.map(|p| self.margin(heading_rad, p)).fold(f64::INFINITY, f64::min)
    }
}

impl Default for DeckEdges {
    fn default() -> DeckEdges {
        DeckEdges::FRIGATE
    }
}
