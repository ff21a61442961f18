"""A few seconds of the random-input harness (fuzz_bindings.py) over every public function: each call
raises ValueError / TypeError or returns finite results. Runs in a child interpreter so that a crash
of the extension fails this test with the harness's output instead of ending the session."""
import os
import subprocess
import sys

HARNESS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "fuzz_bindings.py")


def run_harness(*args):
    return subprocess.run([sys.executable, HARNESS, *args], capture_output=True, text=True, timeout=300)


def test_random_inputs_raise_documented_errors_or_give_finite_results():
    r = run_harness("--seed", "20261216", "--cases", "12000")
    assert r.returncode == 0, f"exit {r.returncode}\n{r.stdout}\n{r.stderr[-4000:]}"
    assert " 0 findings" in r.stdout, r.stdout
    calls = int(r.stdout.split(" calls,")[0].split()[-1])
    raised = int(r.stdout.split(" raised,")[0].split()[-1])
    returned = int(r.stdout.split(" returned,")[0].split()[-1])
    assert calls == 12000 and raised + returned == calls
    assert raised > calls // 10 and returned > calls // 10, r.stdout  # both branches are exercised


def test_harness_reports_a_silent_nan():
    # the harness's own check: a NaN in a result is a finding
    code = ("import sys; sys.path.insert(0, %r); import fuzz_bindings as f, numpy as np\n"
            "try:\n    f.check_finite('x', (1.0, np.array([0.0, np.nan])))\nexcept f.Finding:\n    print('found')\n"
            % os.path.dirname(HARNESS))
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.stdout.strip() == "found", r.stdout + r.stderr
