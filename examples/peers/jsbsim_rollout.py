"""JSBSim peer: braking roll-out of JSBSim's bundled global5000 business jet from 50 m/s.

Starts on the runway at 50 m/s with idle thrust, applies full brakes at 2.5 s and stops below
1 m/s (or at 120 s). The argument is the time step in seconds (default 1/120, JSBSim's own
default). Prints steps, wall time and the real-time factor (simulated seconds per wall second).

The aircraft definition ships inside the `jsbsim` wheel (package data `aircraft/global5000`), so
nothing else has to be fetched. The model's own output directive writes a CSV log
(`global5000.csv`); the script runs in a temporary folder so that the log never lands in the
caller's folder.
"""
import os
import sys
import tempfile
import time

import jsbsim

FT_PER_M = 1 / 0.3048
TOUCHDOWN_SPEED_M_S = 50.0
BRAKES_ON_S = 2.5
STOP_SPEED_M_S = 1.0
TIME_CAP_S = 120.0


def main() -> None:
    dt = float(sys.argv[1]) if len(sys.argv) > 1 else 1 / 120
    os.chdir(tempfile.mkdtemp())
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.load_model("global5000")
    fdm.set_dt(dt)
    fdm["ic/h-agl-ft"] = 4.0
    fdm["ic/u-fps"] = TOUCHDOWN_SPEED_M_S * FT_PER_M
    fdm["ic/theta-deg"] = 0
    fdm["ic/psi-true-deg"] = 0
    fdm.run_ic()
    for i in range(fdm.get_propulsion().get_num_engines()):
        fdm[f"fcs/throttle-cmd-norm[{i}]"] = 0.0

    steps = 0
    t0 = time.perf_counter()
    while True:
        t = fdm.get_sim_time()
        if t > BRAKES_ON_S:
            fdm["fcs/left-brake-cmd-norm"] = 1
            fdm["fcs/right-brake-cmd-norm"] = 1
        fdm.run()
        steps += 1
        v = fdm["velocities/vg-fps"] / FT_PER_M
        if (t > BRAKES_ON_S + 0.5 and v < STOP_SPEED_M_S) or t > TIME_CAP_S:
            break
    wall = time.perf_counter() - t0
    sim = fdm.get_sim_time()
    print(
        f"dt={dt:g} s  simulated={sim:.1f} s  steps={steps}  wall={wall:.3f} s  "
        f"real-time factor={sim / wall:.0f}x  "
        f"path={fdm['position/distance-from-start-mag-mt']:.0f} m"
    )


if __name__ == "__main__":
    main()
