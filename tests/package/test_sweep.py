"""terradyn.sweep: SandBot grids in local processes and on Ray, the same rows, resumable CSV."""
import csv

import pytest

import terradyn
from terradyn import sweep as sw

ray = pytest.importorskip("ray")

PHIS, OMEGAS, SECONDS = (0.58, 0.64), (12.0,), 0.5


def test_ray_and_local_sweeps_give_the_same_rows_and_resume(tmp_path, capfd):
    local_csv, ray_csv = str(tmp_path / "local.csv"), str(tmp_path / "ray.csv")
    local = sw.sweep(PHIS, OMEGAS, local_csv, seconds=SECONDS, backend="local", workers=2)
    assert [(r["phi"], r["omega"]) for r in local] == [(0.58, 12.0), (0.64, 12.0)]
    assert all(r["distance"] > 0.005 for r in local)  # it walks forward
    assert local[0]["distance"] != local[1]["distance"]  # and phi matters
    assert local[0] == sw.walk(0.58, 12.0, SECONDS)  # the workers ran walk
    assert "sweep: 2/2 (0 skipped)" in capfd.readouterr().err
    ray.init(num_cpus=2, include_dashboard=False)
    try:
        on_ray = terradyn.sweep.sweep(PHIS, OMEGAS, ray_csv, seconds=SECONDS, backend="ray")
    finally:
        ray.shutdown()
    assert on_ray == local  # bit-identical: the same function, deterministic
    # The CSVs hold the same rows, exactly (floats written with repr), whatever their order.
    assert sw.read_rows(ray_csv) == sw.read_rows(local_csv)
    assert sorted(sw.read_rows(ray_csv).values(), key=lambda r: r["phi"]) == local
    # Resumable: a grid with one new point runs only that one and keeps the others' rows.
    capfd.readouterr()
    more = sw.sweep(PHIS + (0.61,), OMEGAS, local_csv, seconds=SECONDS, workers=1)
    assert more[:2] == local and more[2]["phi"] == 0.61
    assert "sweep: 3/3 (2 skipped)" in capfd.readouterr().err
    with open(local_csv, newline="") as f:
        assert len(list(csv.DictReader(f))) == 3
    # Everything present: nothing runs, nothing is appended.
    assert sw.sweep(PHIS, OMEGAS, local_csv, seconds=SECONDS, progress=False) == local
    with open(local_csv, newline="") as f:
        assert len(list(csv.DictReader(f))) == 3


def test_a_bad_backend_is_refused(tmp_path):
    with pytest.raises(ValueError, match="backend 'dask'"):
        sw.sweep(PHIS, OMEGAS, str(tmp_path / "x.csv"), backend="dask")
