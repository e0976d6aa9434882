"""isocont.folds and isocont.mount against the CLI's JSON (README tour)."""
import numpy as np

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
