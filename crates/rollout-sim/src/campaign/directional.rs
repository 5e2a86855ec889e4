//! Directional-control campaigns C1–C4 and the calibration condition (issue 7).
