//! Tire heat and wear campaign C5 (issue 8).
