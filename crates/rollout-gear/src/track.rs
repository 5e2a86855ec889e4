//! Main-gear wheel-track geometry: a fixed half-track or the tripod gear whose half-track grows
//! with stroke (docs/model.md §2, §7.1).

use crate::error::GearError;
use serde::{Deserialize, Serialize};

/// Main half-track at full extension, m \[T\] (docs/model.md §2: nominal 1.255 m).
pub const MAIN_HALF_TRACK_EXTENDED_M: f64 = 1.255;
/// Main half-track at full compression of the tripod gear, m \[T\] (docs/model.md §2: +0.35 m).
pub const MAIN_HALF_TRACK_COMPRESSED_M: f64 = 1.605;

/// How the lateral position of the contact point (the half-track) depends on the stroke.
///
/// ```
/// use rollout_gear::TrackGeometry;
/// let tripod = TrackGeometry::reference_tripod();
/// // Linear between the extended and compressed half-tracks.
/// assert!((tripod.half_track_m(0.11, 0.22) - 0.5 * (1.255 + 1.605)).abs() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub enum TrackGeometry {
    /// A half-track independent of the stroke (also the nose gear, with 0).
    Fixed {
        /// Distance from the aircraft centreline to the contact point, m.
        half_track_m: f64,
    },
    /// The tripod main gear \[T\]: the half-track grows linearly with stroke, from
    /// `extended_half_track_m` at s = 0 to `compressed_half_track_m` at s = s_max, and is
    /// held at those values outside the stroke range.
    Tripod {
        /// Half-track at full extension, m. Default 1.255 \[T\].
        extended_half_track_m: f64,
        /// Half-track at full compression, m. Default 1.605 \[T\].
        compressed_half_track_m: f64,
    },
}

impl TrackGeometry {
    /// The reference tripod main gear: 1.255 m extended → 1.605 m compressed \[T\].
    pub fn reference_tripod() -> Self {
        Self::Tripod {
            extended_half_track_m: MAIN_HALF_TRACK_EXTENDED_M,
            compressed_half_track_m: MAIN_HALF_TRACK_COMPRESSED_M,
        }
    }

    /// Checks every half-track is finite and ≥ 0.
    pub fn validate(&self) -> Result<(), GearError> {
        match *self {
            Self::Fixed { half_track_m } => crate::limits::TRACK_HALF_TRACK_M.check(half_track_m),
            Self::Tripod {
                extended_half_track_m,
                compressed_half_track_m,
            } => {
                crate::limits::TRACK_EXTENDED_HALF_TRACK_M.check(extended_half_track_m)?;
                crate::limits::TRACK_COMPRESSED_HALF_TRACK_M.check(compressed_half_track_m)
            }
        }
    }

    /// The half-track at a stroke, for a strut of maximum stroke `max_stroke_m`, m.
    /// The stroke is clamped to [0, s_max] (end-stop penetration does not move the wheel).
    #[inline]
    pub fn half_track_m(&self, stroke_m: f64, max_stroke_m: f64) -> f64 {
        match *self {
            Self::Fixed { half_track_m } => half_track_m,
            Self::Tripod {
                extended_half_track_m,
                compressed_half_track_m,
            } => {
                let fraction = if max_stroke_m > 0.0 {
                    (stroke_m / max_stroke_m).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                extended_half_track_m + fraction * (compressed_half_track_m - extended_half_track_m)
            }
        }
    }
}
