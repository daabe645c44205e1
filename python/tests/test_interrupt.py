"""Ctrl-C during a solve stops it with KeyboardInterrupt (raised by run_problem), not a crash."""

import os
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))

SCRIPT = """
import time
import dymos_rs as dm
from brachistochrone import BrachistochroneODE, problem

class SlowODE(BrachistochroneODE):
    def compute(self, inputs, outputs):
        time.sleep(0.01)
        super().compute(inputs, outputs)

p, _ = problem(ode_class=SlowODE)
try:
    dm.run_problem(p, print_level=1, max_iter=1000)
except KeyboardInterrupt:
    print("interrupted", flush=True)
    raise
print("finished", p.result.status, flush=True)
"""


def test_ctrl_c_stops_the_solve():
    proc = subprocess.Popen([sys.executable, "-u", "-c", SCRIPT], cwd=HERE, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    # Wait for the first iteration line: the solve is running.
    first = proc.stdout.readline()
    assert first.split()[0] == "0", first
    proc.send_signal(signal.SIGINT)
    t0 = time.time()
    out, err = proc.communicate(timeout=60)
    assert "interrupted" in out, (out, err)
    assert "KeyboardInterrupt" in err
    assert "finished" not in out
    # Python ends on an uncaught KeyboardInterrupt by re-raising SIGINT (not SIGSEGV/SIGABRT).
    assert proc.returncode == -signal.SIGINT
    assert time.time() - t0 < 30
