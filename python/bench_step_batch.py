"""Cost per contact of thmc.step_batch, pure (a new state array every call) against in place
(out=states), over bonded contacts of the 'full' model, calls interleaved.

    .venv/bin/python python/bench_step_batch.py [--contacts N] [--steps S] [--repeats R]

Prints the median over R repeats of S steps of each form, in ns per contact and step, and their
ratio.
"""
import argparse
import statistics
import time

import numpy as np

import thmc


def same_fields(a, b):
    """Bit-equal in every field (the dtype's padding bytes carry no state and are not compared)."""
    for name in a.dtype.names:
        x, y = a[name], b[name]
        if not (same_fields(x, y) if x.dtype.names else x.tobytes() == y.tobytes()):
            return False
    return True


def contacts(n, rng):
    r1 = rng.uniform(0.8e-4, 1.2e-4, n)
    r2 = rng.uniform(0.8e-4, 1.2e-4, n)
    gap = rng.uniform(0.0, 2e-6, n)
    direction = rng.normal(size=(n, 3))
    direction /= np.linalg.norm(direction, axis=1)[:, None]
    xi = rng.normal(size=(n, 3)) * 1e-3
    xj = xi + direction * (r1 + r2 + gap)[:, None]
    kin = thmc.make_kinematics(xi, xj, r1, r2, velocity_i=rng.normal(size=(n, 3)) * 1e-3,
                               angular_velocity_i=rng.normal(size=(n, 3)) * 10)
    hydrate = thmc.hydrate_properties(278.0, 10e6, 3.0)
    states = thmc.create_bond(thmc.contact_state("full", n), thmc.bond_properties(r1, r2, gap, hydrate))
    return states, kin


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--contacts", type=int, default=100_000)
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()
    params = thmc.ContactParameters()
    states, kin = contacts(args.contacts, np.random.default_rng(1))
    pure_states, own = states.copy(), states.copy()

    def pure():
        nonlocal pure_states
        for step in range(args.steps):
            _, pure_states = thmc.step_batch(params, pure_states, kin, 1e-9, step)

    def in_place():
        for step in range(args.steps):
            thmc.step_batch(params, own, kin, 1e-9, step, out=own)

    times = {"pure": [], "in place": []}
    for _ in range(args.repeats):
        for name, run in (("pure", pure), ("in place", in_place)):
            start = time.perf_counter()
            run()
            times[name].append((time.perf_counter() - start) / (args.steps * args.contacts) * 1e9)
    assert same_fields(own, pure_states)  # the same steps, the same states
    median = {name: statistics.median(t) for name, t in times.items()}
    for name, value in median.items():
        print(f"step_batch {name:8s}: {value:7.1f} ns per contact and step (median of {args.repeats})")
    print(f"in place / pure: {median['in place'] / median['pure']:.3f}  ({args.contacts} contacts)")


if __name__ == "__main__":
    main()
