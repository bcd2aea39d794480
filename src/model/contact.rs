//! (filled in by the dynamics commits)
