//! The jet life: the physical simulator composed with the on-board PHM model and the
//! Remaining-Useful-Life prognostics (issue 9).
