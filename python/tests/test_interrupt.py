"""Ctrl-C during a computation: KeyboardInterrupt (isocont.Interrupted) with
the points so far kept, the JSON saying "interrupted"; the GIL is released
meanwhile (another thread runs)."""
import json
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

import isocont

# a long trace (tiny steps, about a minute); FORCE: in a Python force
CHILD = r'''
import json, signal, sys, time
signal.signal(signal.SIGINT, signal.default_int_handler)
import pytest

import isocont
model = "duffing" if sys.argv[1] == "builtin" else (lambda x, v: x * x * x)
print("go", flush=True)
t0 = time.monotonic()
try:
    r = isocont.frf(model, harmonics=7, ds_max=1e-5, max_points=10**7,
                    stability="none")
    print(json.dumps({"finished": True, "n": len(r)}))
except isocont.Interrupted as e:
    r = e.result
    print(json.dumps({"finished": False, "n": len(r.Omega),
                      "status": json.loads(r.to_json())["status"],
                      "points": json.loads(r.to_json())["points"],
                      "kb": isinstance(e, KeyboardInterrupt),
                      "t": time.monotonic() - t0}))
'''


@pytest.mark.parametrize("where", ["builtin", "force"])
def test_ctrl_c_keeps_points(where):
    env = dict(os.environ)
    p = subprocess.Popen([sys.executable, "-c", CHILD, where],
                         stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env)
    assert p.stdout.readline().strip() == "go"
    time.sleep(1.5)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    d = json.loads(out.strip().splitlines()[-1])
    assert d["finished"] is False, "the run ended before the signal"
    assert d["kb"] is True
    assert d["status"] == "interrupted"
    assert d["n"] == d["points"] and d["n"] > 0
    assert d["t"] < 10  # stopped soon after the signal, not at the end


def test_gil_released_during_frf():
    # the trace (about 1 s) runs in a worker thread; meanwhile the main
    # thread keeps running Python code, which it could not while the
    # worker held the GIL (it would get a turn only before and after)
    started = threading.Event()

    def work():
        started.set()
        isocont.frf("duffing", harmonics=3, ds_max=1e-4, max_points=60000,
                    stability="none")

    th = threading.Thread(target=work)
    th.start()
    started.wait()
    turns = 0
    while th.is_alive():
        turns += 1
        time.sleep(0.002)
    th.join()
    assert turns >= 20, turns
