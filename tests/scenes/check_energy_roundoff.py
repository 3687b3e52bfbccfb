#!/usr/bin/python3
"""check_energy_roundoff.py RUN_DIR: Σ m (e + v²/2) of a planar run with walls at rest only
is conserved to round-off (tests/extremes/invariants.py: ENERGY_ULPS_PER_STEP ε per step), at
every history.csv row. Free-slip walls at rest do no work, whether or not they hold tension.
That holds in the discrete sums only if each ghost pair and its mirror partner are exact
mirrors (solver/shard/interaction/pair_vector.hpp). Before that, the coarse BC4 run of
tests/scenes ended 20 times over this bound (3.3e-10). Exit 1 with the numbers if the bound
is exceeded."""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "extremes"))
import invariants  # noqa: E402
import run_reader  # noqa: E402


def main():
    run_dir = sys.argv[1]
    case = run_reader.read_case(run_dir)
    if case["scene"]["geometry"] != "planar":
        print("FAIL: %s is not planar: no round-off bound applies" % run_dir)
        return 1
    err, ratio = invariants.energy_error(run_reader.read_history(run_dir))
    print("energy error %.3g, %.3g x the round-off bound" % (err, ratio))
    if not ratio <= 1.0:
        print("FAIL: energy error exceeds %g eps per step" % invariants.ENERGY_ULPS_PER_STEP)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
