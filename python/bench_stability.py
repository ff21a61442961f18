"""Speed of the numpy-vectorised bindings: thmc.stability_distance over 1e6 points against the same
loop in C++ (thmc._core._bench, compiled with the same flags, calling the same checked C++ function).

    .venv/bin/python python/bench_stability.py [--points N] [--repeats R] [--check]

Prints the best-of-R times; with --check, exits 1 if the Python call is more than 3x the C++ loop.
"""
import argparse
import sys
import time

import numpy as np

import thmc
from thmc import _core


def best_time(function, repeats):
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--check", action="store_true", help="fail if Python / C++ > 3")
    args = parser.parse_args()

    n = args.points
    rng = np.random.default_rng(2024)
    T = rng.uniform(250.0, 300.0, n)
    P = rng.uniform(1e6, 50e6, n)
    w = rng.uniform(0.0, 10.0, n)
    thmc.stability_distance(T[:1000], P[:1000], w[:1000])  # warm up

    cpp_checked, _ = _core._bench.stability_distance_loop(T, P, w, 0, args.repeats, True)
    cpp_unchecked, _ = _core._bench.stability_distance_loop(T, P, w, 0, args.repeats, False)
    python = best_time(lambda: thmc.stability_distance(T, P, w), args.repeats)
    side = int(round(n ** 0.5))
    grid = best_time(lambda: thmc.stability_distance(T[:side, None], P[None, :side], 3.0), args.repeats)
    T32, P32 = T.astype(np.float32), P.astype(np.float32)
    float32 = best_time(lambda: thmc.stability_distance(T32, P32, w), args.repeats)
    T_strided = np.repeat(T, 2)[::2]  # a view with stride 16 bytes
    strided = best_time(lambda: thmc.stability_distance(T_strided, P, w), args.repeats)

    ratio = python / cpp_checked
    print(f"thmc.stability_distance over {n} points, best of {args.repeats} (ns per point):")
    print(f"  C++ loop, checked thmc::stability_distance       {cpp_checked / n * 1e9:8.1f}")
    print(f"  C++ loop, thmc::unchecked::stability_distance    {cpp_unchecked / n * 1e9:8.1f}")
    print(f"  Python, contiguous float64 arrays                {python / n * 1e9:8.1f}   ({ratio:.2f}x the C++ loop)")
    print(f"  Python, broadcast ({side},1) x ({side},)            {grid / side ** 2 * 1e9:8.1f}")
    print(f"  Python, float32 input (converted)                {float32 / n * 1e9:8.1f}")
    print(f"  Python, strided (non-contiguous) input           {strided / n * 1e9:8.1f}")
    if args.check and ratio > 3.0:
        print(f"FAIL: Python is {ratio:.2f}x the C++ loop (limit 3x)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
