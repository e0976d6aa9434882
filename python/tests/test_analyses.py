"""isocont.folds and isocont.mount against the CLI's JSON (README tour)."""
import numpy as np
import pytest

import isocont
from conftest import cli_json, src


def test_folds_tour_equals_cli(cli, tmp_path):
    # tour: folds duffing --set zeta=0.05 --param F --range 0.01:0.2 --harmonics 1
    r = isocont.folds("duffing", param="F", range=(0.01, 0.2), harmonics=1,
                      zeta=0.05)
    _, d = cli_json(["folds", "duffing", "--set", "zeta=0.05", "--param", "F",
                     "--range", "0.01:0.2", "--harmonics", "1"], tmp_path)
    assert r.status == d["status"] and r.param == d["param"] == "F"
    assert r.folds_at_start == d["folds_at_start"]
    assert len(r.curves) == len(d["curves"])
    for c, dc in zip(r.curves, d["curves"]):
        assert c["status"] == dc["status"]
        for k in ("param", "Omega", "A1"):
            ref = np.array([p[k] for p in dc["points"]], dtype=float)
            assert c[k].dtype == np.float64 and c[k].shape == ref.shape
            # the CLI's JSON has 12 significant digits
            assert np.allclose(c[k], ref, rtol=1e-11, atol=0)
    cusp = np.array([[p["param"], p["Omega"], p["A1"]] for p in d["cusps"]])
    assert len(d["cusps"]) == 1
    assert np.allclose([r.cusps["param"][0], r.cusps["Omega"][0],
                        r.cusps["A1"][0]], cusp[0], rtol=1e-11)


def test_mount_modal_tour_equals_cli(cli, tmp_path):
    # tour: mount modal --model examples/mount/thesis_table2.json
    path = src("examples/mount/thesis_table2.json")
    r = isocont.mount("modal", path)
    _, d = cli_json(["mount", "modal", "--model", path], tmp_path)
    for k in ("frequencies_hz", "loss_factors", "modes",
              "effective_mass_fraction", "effective_mass"):
        a = np.asarray(d[k], dtype=float)
        assert r[k].dtype == np.float64 and r[k].shape == a.shape, k
        assert np.allclose(r[k], a, rtol=1e-9, atol=1e-12), k
    assert np.allclose(r["elastic_centre"]["position"],
                       d["elastic_centre"]["position"], rtol=1e-9, atol=1e-12)


def test_mount_static_and_harmonic_tour_equal_cli(cli, tmp_path):
    # tour: mount harmonic --model examples/mount/thesis_table2.json
    #       --axis Z --range 5:60
    path = src("examples/mount/thesis_table2.json")
    h = isocont.mount("harmonic", path, axis="Z", range=(5, 60))
    _, d = cli_json(["mount", "harmonic", "--model", path, "--axis", "Z",
                     "--range", "5:60"], tmp_path)
    assert h.axis == d["axis"] == "z"
    assert list(h.points) == list(d["points"])
    for loc, e in d["points"].items():
        assert np.allclose(h.points[loc]["freq_hz"], e["freq_hz"], rtol=1e-11)
        for a in "xyz":
            for k in ("mag", "phase_deg"):
                got = h.points[loc][a][k]
                assert got.dtype == np.float64
                assert np.allclose(got, e[a][k], rtol=1e-10, atol=1e-12)
    s = isocont.mount("static", path)
    _, d = cli_json(["mount", "static", "--model", path], tmp_path, "s.json")
    assert np.allclose(s.cg, d["cg"], rtol=1e-10, atol=1e-18)
    assert set(s.isolators) == set(d["isolators"])
    for name, e in d["isolators"].items():
        for k in ("global", "local"):
            assert np.allclose(s.isolators[name][k], e[k], rtol=1e-10,
                               atol=1e-18)


def test_taylor_map_tour_equals_cli(cli, tmp_path):
    # tour: taylor-map --orders 3 --Zhat 0.030,0.034,0.036,0.040
    #       --xi 0.015,0.017,0.02,0.022 --harmonics 1
    zh, xi = [0.030, 0.034, 0.036, 0.040], [0.015, 0.017, 0.02, 0.022]
    r = isocont.taylor_map(orders=[3], Zhat=zh, xi=xi, harmonics=1)
    _, d = cli_json(["taylor-map", "--orders", "3", "--Zhat",
                     ",".join(map(str, zh)), "--xi", ",".join(map(str, xi)),
                     "--harmonics", "1", "--quiet"], tmp_path)
    assert r.status == d["status"] and r.orders == d["orders"] == [3]
    assert r.cells == len(d["cells"]) == 16 and r.E.shape == (16, 1)
    for i, c in enumerate(d["cells"]):
        for k in ("delta", "gamma", "xi", "Zhat", "Zhat_cubic"):
            assert abs(r[k][i] - c[k]) <= 1e-11 * abs(c[k])
        assert abs(r.exact_Tmax[i] - c["exact"]["Tmax"]) <= 1e-11 * c["exact"]["Tmax"]
        o = c["orders"]["3"]
        if o.get("unbounded"):
            assert r.unbounded[i, 0] == 1 and np.isnan(r.E[i, 0])
        else:
            assert abs(r.E[i, 0] - o["E"]) <= 1e-10 * max(1.0, abs(o["E"]))
            assert abs(r.Tmax[i, 0] - o["Tmax"]) <= 1e-11 * o["Tmax"]


def test_optimise_tour_equals_cli(cli, tmp_path):
    # tour: optimise friction2 --preset table3-6 --set Zhat=0.045
    #       --vars Fs:1:40 --objective peak --harmonics 1 (a short run:
    #       --maxeval 6; the optimum itself is checked by tests/t_opt_fs)
    r = isocont.optimise("friction2", preset="table3-6", Zhat=0.045,
                         vars="Fs:1:40", objective="peak", harmonics=1,
                         maxeval=6)
    _, d = cli_json(["optimise", "friction2", "--preset", "table3-6", "--set",
                     "Zhat=0.045", "--vars", "Fs:1:40", "--objective", "peak",
                     "--harmonics", "1", "--maxeval", "6", "--quiet"],
                    tmp_path)
    for k in ("model", "algorithm", "objective_spec", "evaluations",
              "failed_evaluations", "traces", "direct_solves", "status",
              "status_text", "nlopt_result", "verified", "folds"):
        assert r[k] == d[k], k
    assert abs(r.design["Fs"] - d["design"]["Fs"]) <= 1e-11 * d["design"]["Fs"]
    assert abs(r.objective - d["objective"]) <= 1e-11 * d["objective"]
    for k, v in d["groups"].items():
        assert abs(r.groups[k] - v) <= 1e-11 * abs(v)
    assert r.history["x"].shape == (r.evaluations, 1)
    assert r.A1.dtype == np.float64 and abs(r.A1.max() - r.peak["A1"]) < 1e-6


def test_mount_random_equals_cli(cli, tmp_path):
    path = src("examples/mount/thesis_table2.json")
    psd = src("examples/mount/psd_mil810_example.txt")
    r = isocont.mount("random", path, psd=psd, axis="Z")
    _, d = cli_json(["mount", "random", "--model", path, "--psd", psd,
                     "--axis", "Z"], tmp_path)
    assert r.axis == d["axis"] and list(r.range_hz) == d["range_hz"]
    assert abs(r.input_grms - d["input_grms"]) <= 1e-11 * d["input_grms"]
    assert list(r.grms) == list(d["grms"])
    for loc, g in d["grms"].items():
        for a in "xyz":
            assert abs(r.grms[loc][a] - g[a]) <= 1e-11 * abs(g[a])
    # the response PSD integrates to the grms (trapezoid on the grid)
    z = np.trapz(r.psd["cg"]["z"], r.freq_hz)
    assert abs(np.sqrt(z) - r.grms["cg"]["z"]) <= 1e-9 * r.grms["cg"]["z"]


def test_mount_shock_tour_equals_cli(cli, tmp_path):
    # tour: mount shock --model examples/mount/thesis_table2.json
    path = src("examples/mount/thesis_table2.json")
    r = isocont.mount("shock", path)
    _, d = cli_json(["mount", "shock", "--model", path], tmp_path)
    assert r.axis == d["axis"] == "z"
    assert r.pulse == d["pulse"]
    assert r.pulse["amplitude_g"] == 20 and r.pulse["duration_s"] == 0.011
    for k in ("peak_accel_g", "peak_rel_disp_m"):
        assert list(r[k]) == list(d[k])
        for loc, v in d[k].items():
            assert list(r[k][loc]) == list(v) == ["x", "y", "z"]
            assert np.allclose([r[k][loc][a] for a in "xyz"],
                               [v[a] for a in "xyz"], rtol=1e-11, atol=0)
    assert r.srs["zeta"] == d["srs"]["zeta"] == 0.05
    for k in ("freq_hz", "accel_g"):
        assert np.allclose(r.srs[k], d["srs"][k], rtol=1e-11, atol=0)
    assert r.t_s.shape == (2000,) and r.t_s[0] == 0
    # other settings reach the computation: a shorter pulse along X,
    # the time and samples set, another SRS damping
    args = dict(axis="x", amplitude=15, duration=0.006, time=0.3,
                npoints=1500, zeta=0.1)
    r = isocont.mount("shock", path, **args)
    _, d = cli_json(["mount", "shock", "--model", path, "--axis", "X",
                     "--amplitude", "15", "--duration", "0.006", "--time",
                     "0.3", "--npoints", "1500", "--zeta", "0.1"], tmp_path,
                    "x.json")
    assert r.axis == d["axis"] == "x" and r.pulse == d["pulse"]
    assert r.t_s.shape == (1500,) and abs(r.t_s[-1] - 0.3) < 1e-15
    for k in ("peak_accel_g", "peak_rel_disp_m"):
        for loc, v in d[k].items():
            assert list(r[k][loc]) == list(v) == ["x", "y", "z"]
            assert np.allclose([r[k][loc][a] for a in "xyz"],
                               [v[a] for a in "xyz"], rtol=1e-11, atol=0)
    assert np.allclose(r.srs["accel_g"], d["srs"]["accel_g"], rtol=1e-11)
    # the pulse along X moves the C.G. along X
    assert abs(r.peak_accel_g["cg"]["x"]) > 0


def test_mount_shock_bad_input(tmp_path):
    path = src("examples/mount/thesis_table2.json")
    import pytest
    for kw in (dict(duration=0), dict(duration=-1), dict(zeta=1.0),
               dict(amplitude=float("nan")), dict(npoints=1), dict(axis="W"),
               dict(time=-1)):
        with pytest.raises(isocont.Error):
            isocont.mount("shock", path, **kw)


def test_cont_tour_equals_cli(cli, tmp_path):
    # tour: cont duffing --set zeta=0.05 --param F --range 0.01:0.8 --omega 1.5
    r = isocont.cont("duffing", param="F", range=(0.01, 0.8), omega=1.5,
                     zeta=0.05)
    _, d = cli_json(["cont", "duffing", "--set", "zeta=0.05", "--param", "F",
                     "--range", "0.01:0.8", "--omega", "1.5"], tmp_path)
    assert r.param == d["param"] == "F" and r.status == d["status"]
    assert r.harmonics == d["harmonics"]
    assert r.npoints == d["npoints"] == len(d["points"])
    for k in ("param", "Omega", "A1", "phase_deg", "xmax"):
        ref = np.array([p[k] for p in d["points"]], dtype=float)
        assert r.points[k].dtype == np.float64
        assert np.allclose(r.points[k], ref, rtol=1e-11, atol=1e-14)
    st = [-1 if p["stable"] is None else int(p["stable"]) for p in d["points"]]
    assert r.points["stable"].dtype == np.int8
    assert list(r.points["stable"]) == st
    # the Duffing response at Omega = 1.5 folds twice in F (the jump)
    assert len(r.folds["param"]) == len(d["folds"]) == 2
    for k in ("param", "Omega", "A1"):
        assert np.allclose(r.folds[k], [f[k] for f in d["folds"]], rtol=1e-11)
    with pytest.raises(isocont.Error):
        isocont.cont("duffing", param="nosuch", range=(0.01, 0.8), omega=1.5)
    with pytest.raises(isocont.Error):
        isocont.cont("duffing", param="F", range=(0.8, 0.01), omega=1.5)
    # harmonics reach the computation: H = 1 gives another branch
    r1 = isocont.cont("duffing", param="F", range=(0.01, 0.8), omega=1.5,
                      harmonics=1, zeta=0.05)
    assert r1.harmonics == 1 and r1.npoints != r.npoints


def test_backbone_equals_cli(cli, tmp_path):
    # isocont backbone duffing --set zeta=0.02 --range 0.01:1.5
    r = isocont.backbone("duffing", range=(0.01, 1.5), zeta=0.02)
    _, d = cli_json(["backbone", "duffing", "--set", "zeta=0.02", "--range",
                     "0.01:1.5"], tmp_path)
    assert r.status == d["status"] and r.harmonics == d["harmonics"]
    assert r.npoints == d["npoints"] == len(d["points"]) > 10
    assert np.isclose(r.omega_linear, d["omega_linear"], rtol=1e-11)
    for k in ("Omega", "A1", "xmax", "damping_ratio", "amplitude", "xi"):
        ref = np.array([p[k] for p in d["points"]], dtype=float)
        assert np.allclose(r.points[k], ref, rtol=1e-10, atol=1e-14)
    # the damping ratio of the linear viscous part is zeta (doc/methods.md)
    assert np.allclose(r.points["damping_ratio"][:3], 0.02, rtol=1e-3)
    # the hardening Duffing backbone bends to higher frequency
    assert r.points["Omega"][-1] > r.points["Omega"][0] > 0
    with pytest.raises(isocont.Error):
        isocont.backbone("duffing", range=(1.0, 0.5))
    with pytest.raises(isocont.Error):
        isocont.backbone("duffing", mode=2)


def test_orbit_equals_cli(cli, tmp_path):
    # isocont orbit duffing --set zeta=0.05 --set F=0.5 --omega 1.8
    # --branch all: the three solutions of the Duffing S-curve, the middle
    # one unstable
    r = isocont.orbit("duffing", 1.8, branch="all", zeta=0.05, F=0.5)
    _, d = cli_json(["orbit", "duffing", "--set", "zeta=0.05", "--set",
                     "F=0.5", "--omega", "1.8", "--branch", "all"], tmp_path)
    assert r.nsolutions == d["nsolutions"] == len(r.solutions) == 3
    assert r.harmonics == d["harmonics"] and r.status == d["status"]
    for a, b in zip(r.solutions, d["solutions"]):
        assert a["index"] == b["index"] and a["stable"] == b["stable"]
        assert np.isclose(a["A1"], b["A1"], rtol=1e-11)
        assert np.isclose(a["xmax"], b["xmax"], rtol=1e-11)
        for k in ("q", "v", "f"):
            got = a["dofs"]["q"][k]
            assert got.dtype == np.float64 and got.shape == a["t"].shape
            assert np.allclose(got, b["dofs"]["q"][k], rtol=1e-10,
                               atol=1e-13)
    assert [s["stable"] for s in r.solutions] == [True, False, True]
    # the Duffing force is beta q^3 at every sample
    s = r.solutions[2]
    assert np.allclose(s["dofs"]["q"]["f"], s["dofs"]["q"]["q"] ** 3,
                       rtol=1e-9, atol=1e-12)
    up = isocont.orbit("duffing", 1.8, zeta=0.05, F=0.5)
    assert len(up.solutions) == 1 and up.solutions[0]["index"] == 2
    with pytest.raises(isocont.Error):
        isocont.orbit("duffing", -1.0)
    with pytest.raises(isocont.Error):
        isocont.orbit("duffing", 1.0, branch="middle")
