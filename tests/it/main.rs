//! Integration tests of the `rollout` facade's own library code (the jet-life composition).
//! The command-line program is tested end to end in the `rollout-cli` package.

mod life;
mod repo_hygiene;
