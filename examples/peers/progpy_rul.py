"""ProgPy peer: Monte Carlo RUL of a one-state tread-wear model, one time unit = one landing.

Worn volume starts ~N(20, 1) cm³ and grows 0.35 cm³ per landing with normal process noise
σ = 0.1 cm³; the end of life is the critical volume, 100 cm³. The argument is the number of
Monte Carlo samples (default 1,000). `rollout-phm` solves the same problem in
`crates/rollout-phm/benches/progpy_rul.rs` (docs/benchmarks.md, "PHM vs ProgPy").
"""
import sys
import time

import numpy as np
from progpy import PrognosticsModel
from progpy.predictors import MonteCarlo
from progpy.uncertain_data import MultivariateNormalDist


class TreadWear(PrognosticsModel):
    """Worn tread volume v [cm³] as the degradation state; event `worn_out` at v_crit."""

    inputs = []
    states = ["v"]
    outputs = ["v_meas"]
    events = ["worn_out"]
    default_parameters = {
        "x0": {"v": 0.0},
        "rate": 0.35,
        "v_crit": 100.0,
        "process_noise": {"v": 0.1},
        "measurement_noise": {"v_meas": 0.5},
    }

    def dx(self, x, u):
        return self.StateContainer({"v": self["rate"]})

    def output(self, x):
        return self.OutputContainer({"v_meas": x["v"]})

    def event_state(self, x):
        return {"worn_out": max(0.0, 1 - x["v"] / self["v_crit"])}

    def threshold_met(self, x):
        return {"worn_out": x["v"] >= self["v_crit"]}


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    m = TreadWear()
    x0 = MultivariateNormalDist(["v"], [20.0], [[1.0]])
    pred = MonteCarlo(m)
    t0 = time.perf_counter()
    res = pred.predict(
        x0,
        lambda t, x=None: m.InputContainer({}),
        n_samples=n,
        dt=1.0,
        save_freq=50,
        horizon=1000,
    )
    wall = time.perf_counter() - t0
    toe = np.array([s["worn_out"] for s in res.time_of_event if s["worn_out"] is not None])
    print(
        f"progpy MonteCarlo n={n}: wall={wall:.2f}s  "
        f"RUL mean={toe.mean():.1f} std={toe.std():.2f} landings"
    )


if __name__ == "__main__":
    main()
