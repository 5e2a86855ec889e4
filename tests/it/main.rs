//! End-to-end tests of the `rollout` binary and facade (one integration-test binary).

mod common;

mod brakes;
mod campaign;
mod gear;
mod life;
mod run;
mod scenario;
mod tire;
