"""isocont.frf and isocont.System against ``isocont frf --json`` (the README
tour), and the numpy types of the results."""
import json

import numpy as np
import pytest

import isocont
from conftest import cli_json, src, strip_time_text, without_time


def same_as_cli(r, args, tmp_path):
    text, d = cli_json(["frf"] + args, tmp_path)
    # the whole JSON text, byte for byte, but for the wall-clock time
    assert strip_time_text(r.to_json()) == strip_time_text(text)
    assert without_time(r.summary) == without_time(d)
    return d


def test_duffing_default_equals_cli(cli, tmp_path):
    r = isocont.frf("duffing", zeta=0.01)
    d = same_as_cli(r, ["duffing", "--set", "zeta=0.01"], tmp_path)
    assert d["points"] == len(r.Omega)
    assert len(r.folds) == 2 and r.peak["exact"]


def test_qzs_tour_equals_cli(cli, tmp_path):
    # tour: frf qzs --preset table3-1 --set Zhat=0.045 --range 0.01:3
    r = isocont.frf("qzs", preset="table3-1", Zhat=0.045, range=(0.01, 3))
    same_as_cli(r, ["qzs", "--preset", "table3-1", "--set", "Zhat=0.045",
                    "--range", "0.01:3"], tmp_path)
    assert r.unstable and r.folds


def test_system_file_tour_equals_cli(cli, tmp_path):
    # tour: frf system --model examples/systems/two_mass_cubic.json --harmonics 5
    path = src("examples/systems/two_mass_cubic.json")
    s = isocont.System.from_json(path)
    r = s.frf(harmonics=5)
    same_as_cli(r, ["system", "--model", path, "--harmonics", "5"], tmp_path)


def test_system_from_dict_equals_file(cli, tmp_path):
    path = src("examples/systems/two_mass_cubic.json")
    with open(path) as f:
        d = json.load(f)
    a = isocont.System.from_json(path)
    b = isocont.System.from_dict(d)
    for k in ("M", "C", "K"):
        m = getattr(b, k)
        assert isinstance(m, np.ndarray) and m.dtype == np.float64
        assert m.shape == (len(b.dofs), len(b.dofs))
        assert np.array_equal(m, getattr(a, k))
    ra, rb = a.frf(harmonics=3), b.frf(harmonics=3)
    assert np.array_equal(ra.A1, rb.A1)
    sa, sb = without_time(ra.summary), without_time(rb.summary)
    assert sa.pop("model_file") == path and sb.pop("model_file") is None
    assert sa == sb


def test_mount_nonlinear_tour_equals_cli(cli, tmp_path):
    # tour: frf system --model examples/mount/thesis_nonlinear.json
    #       --harmonics 5 --range 40:70
    path = src("examples/mount/thesis_nonlinear.json")
    r = isocont.System.from_json(path).frf(harmonics=5, range=(40, 70))
    same_as_cli(r, ["system", "--model", path, "--harmonics", "5",
                    "--range", "40:70"], tmp_path)


def test_dtypes_and_shapes():
    r = isocont.frf("duffing", harmonics=3)
    n = len(r)
    for k in ("Omega", "A1", "phase_deg", "xmax", "Tr"):
        a = getattr(r, k)
        assert isinstance(a, np.ndarray) and a.dtype == np.float64
        assert a.shape == (n,)
    assert r.stable.dtype == np.int8 and r.stable.shape == (n,)
    assert set(np.unique(r.stable)) <= {-1, 0, 1}
    # odd harmonic set of the Duffing oscillator: a1, b1, a3, b3
    assert r.X.shape == (n, len(r.coef_names)) and r.X.dtype == np.float64
    assert r.coef_names == ["a1", "b1", "a3", "b3"]
    assert np.allclose(np.hypot(r.coeff("a1"), r.coeff("b1")), r.A1,
                       rtol=1e-12, atol=0)
    assert len(r.events) == n and r.events.count("fold") == 2
    assert r.harmonics == 3 and r.samples > 0


def test_stability_none_and_csv_points(cli, tmp_path):
    r = isocont.frf("duffing", harmonics=1, stability="none")
    assert (r.stable == -1).all()
    same_as_cli(r, ["duffing", "--harmonics", "1", "--stability", "none"],
                tmp_path)


def test_models_lists_groups_units_presets():
    ms = {m["name"]: m for m in isocont.models()}
    assert {"duffing", "qzs", "friction1", "friction2", "rubber"} <= set(ms)
    q = ms["qzs"]
    assert q["base_excited"] is True
    kinds = {p["name"]: p["kind"] for p in q["params"]}
    assert kinds["Zhat"] == "group" and "physical" in kinds.values()
    assert any(p["name"] == "table3-1" for p in q["presets"])
    d = {p["name"]: p for p in ms["duffing"]["params"]}
    assert d["zeta"]["default"] == 0.01 and d["m"]["unit"] == "kg"
    assert d["c"]["default"] is None  # derived, no default
    assert ms["duffing"]["default_range"] == (0.5, 3.0)
