"""Every bad input of the CLI's error table (doc/errors.md, "isocont exit
codes": CLI_EUSAGE; README, "Exit status") raises isocont.Error with the
library's message, the one the CLI prints."""
import subprocess

import pytest

import isocont
from conftest import src

# (python call, CLI arguments whose stderr carries the same library message
# or None, a fragment the message must contain)
CASES = [
    ("unknown model", lambda: isocont.frf("nosuch"), None, "unknown model 'nosuch'"),
    ("misspelt model", lambda: isocont.frf("dufing"), None, "did you mean 'duffing'"),
    ("unknown parameter", lambda: isocont.frf("duffing", nosuch=1),
     ["frf", "duffing", "--set", "nosuch=1"], "nosuch"),
    ("unknown preset", lambda: isocont.frf("duffing", preset="nosuch"),
     ["frf", "duffing", "--preset", "nosuch"], "nosuch"),
    ("NaN value", lambda: isocont.frf("duffing", zeta=float("nan")),
     ["frf", "duffing", "--set", "zeta=nan"], "zeta"),
    ("negative mass", lambda: isocont.frf("duffing", m=-1.0),
     ["frf", "duffing", "--set", "m=-1"], "mass m must be > 0"),
    ("negative damping", lambda: isocont.frf("duffing", zeta=-0.1),
     ["frf", "duffing", "--set", "zeta=-0.1"], "zeta must be >= 0"),
    ("invalid parameter", lambda: isocont.frf("qzs", delta=0.5),
     ["frf", "qzs", "--set", "delta=0.5"], "delta"),
    ("not a number", lambda: isocont.frf("duffing", xi="abc"), None, "xi"),
    ("H = 0", lambda: isocont.frf("duffing", harmonics=0), None, "harmonics must be >= 1"),
    ("H too large", lambda: isocont.frf("duffing", harmonics=10**6), None, "<= 1000"),
    ("W0 >= W1", lambda: isocont.frf("duffing", range=(2, 1)), None, "W0 < W1"),
    ("W0 <= 0", lambda: isocont.frf("duffing", range=(0, 1)), None, "0 < W0"),
    ("bad range", lambda: isocont.frf("duffing", range="0.5:3"), None, "range"),
    ("bad stability", lambda: isocont.frf("duffing", stability="hil"), None, "not 'hil'"),
    ("bad harmonic set", lambda: isocont.frf("duffing", harmonic_set="even"), None, "'all' or 'odd'"),
    ("too few samples", lambda: isocont.frf("duffing", harmonics=7, samples=8), None, "too few"),
    ("monodromy of a hysteretic model",
     lambda: isocont.frf("friction1", stability="monodromy", harmonics=1), None, "monodromy"),
    ("missing system file", lambda: isocont.System.from_json("/nonexistent.json"),
     ["frf", "system", "--model", "/nonexistent.json"], "nonexistent"),
    ("bad system dict", lambda: isocont.System.from_dict({"dofs": 3}), None, "missing \"M\""),
    ("bad model argument", lambda: isocont.frf(3.5), None, "model"),
    ("folds: unknown parameter",
     lambda: isocont.folds("duffing", param="nosuch", range=(0.01, 0.2)), None, "nosuch"),
    ("folds: Q0 >= Q1",
     lambda: isocont.folds("duffing", param="F", range=(0.2, 0.01)), None, "Q0 < Q1"),
    ("mount random: bad PSD",
     lambda: isocont.mount("random", src("examples/mount/thesis_table2.json"),
                           psd="10:abc"), None, "psd"),
    ("mount: bad axis",
     lambda: isocont.mount("harmonic", src("examples/mount/thesis_table2.json"),
                           axis="W"), None, "X, Y or Z"),
    ("mount: missing file", lambda: isocont.mount("modal", "/nonexistent.json"), None, "nonexistent"),
]


@pytest.mark.parametrize("what,call,args,frag", CASES, ids=[c[0].replace(" ", "_").replace(":", "") for c in CASES])
def test_bad_input_raises(what, call, args, frag, cli):
    with pytest.raises(isocont.Error) as e:
        call()
    msg = str(e.value)
    assert frag in msg, msg
    assert isinstance(e.value, ValueError)
    if args is not None:
        p = subprocess.run([cli] + args, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True, timeout=60)
        assert p.returncode == 1
        assert msg in p.stderr, (msg, p.stderr)
