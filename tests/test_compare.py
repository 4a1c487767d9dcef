"""harness compare: its numbers against a direct pandas computation on the runs' targets.csv."""

import json

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from harness.cli import main
from harness.compare import compare, flatten
from harness.io.results import summarize

PERIODS = (1.0, 0.5, 0.25)
SEEDS = (1, 2, 3)


def make_batch(root, rng, *, extra_metric=False):
    """A batch-shaped folder: <root>/default/seed<N>-<hash>/ with targets, summary and manifest."""
    for period in PERIODS:
        for seed in SEEDS:
            d = root / "default" / f"seed{seed}-{int(period * 100):03d}"
            d.mkdir(parents=True)
            n = 150
            key = pd.DataFrame({"time_s": np.repeat(np.arange(n // 3) * 0.5, 3), "ego_id": "e",
                                "target_id": np.tile(["a", "b", "c"], n // 3)})
            parts = []
            for m, s in (("mono", 0.05), ("bi", 0.03), ("coop", 0.02)):
                e = s / period * rng.lognormal(0, 0.8, n)
                e[rng.random(n) < 0.03] = np.nan
                parts.append(key.assign(method=m, err_m=e))
            t = pd.concat(parts).sort_values(["time_s", "target_id"], kind="stable")
            t.to_csv(d / "targets.csv", index=False)
            s = summarize(d / "targets.csv", ["mono", "bi", "coop"])
            if extra_metric:
                s["pd"] = rng.uniform(0.8, 1.0, len(s))
            s.to_csv(d / "summary.csv", index=False, float_format="%.9g")
            scen = {"name": "default", "demand": {"period_s": period, "kind": "random_trips"},
                    "simulation": {"seed": seed, "duration_s": 240.0}}
            (d / "manifest.json").write_text(json.dumps({"scenario": scen, "seed": seed,
                                                         "scenario_hash": f"h{seed}{period}"}))
    # an unfinished run (no manifest) is not a run
    (root / "default" / "seed9-broken").mkdir()
    (root / "default" / "seed9-broken" / "summary.csv").write_text("method\n")


def direct(root):
    """Per-run metrics straight from targets.csv with pandas, then mean and t-interval per group."""
    rows = []
    for d in sorted(p.parent for p in root.rglob("manifest.json")):
        period = json.loads((d / "manifest.json").read_text())["scenario"]["demand"]["period_s"]
        t = pd.read_csv(d / "targets.csv")
        mono = t[t.method == "mono"].set_index(["time_s", "ego_id", "target_id"]).err_m
        for m, g in t.groupby("method"):
            e = g.err_m.dropna()
            both = pd.concat([mono, g.set_index(["time_s", "ego_id", "target_id"]).err_m], axis=1,
                             keys=["mono", "m"], join="inner").dropna()
            rows.append({"period": period, "method": m, "rmse_m": np.sqrt((e ** 2).mean()), "median_m": e.median(),
                         "p95_m": e.quantile(0.95),
                         "gain_vs_mono": np.sqrt((both.mono ** 2).mean() / (both.m ** 2).mean())})
    per_run = pd.DataFrame(rows).melt(id_vars=["period", "method"], var_name="metric")
    g = per_run.groupby(["period", "method", "metric"]).value
    out = pd.DataFrame({"n": g.count(), "mean": g.mean(), "std": g.std()})
    half = stats.t.ppf(0.975, out.n - 1) * out["std"] / np.sqrt(out.n)
    return out.assign(ci_low=out["mean"] - half, ci_high=out["mean"] + half)


def test_compare_matches_pandas(tmp_path, rng):
    make_batch(tmp_path / "batch", rng)
    res = compare([tmp_path / "batch"], out=tmp_path / "cmp")  # the swept field found by itself
    assert res["keys"] == ["demand.period_s"] and res["runs"] == 9
    got = pd.read_csv(tmp_path / "cmp" / "compare.csv")
    assert set(got.metric) == {"rmse_m", "median_m", "p95_m", "gain_vs_mono"}
    got = got.rename(columns={"demand.period_s": "period"}).set_index(["period", "method", "metric"])
    want = direct(tmp_path / "batch")
    assert len(got) == len(want) == 3 * 3 * 4
    joined = got.merge(want, left_index=True, right_index=True, suffixes=("", "_pd"))
    assert (joined.n == 3).all() and (joined.n_pd == 3).all()
    for c in ("mean", "std", "ci_low", "ci_high"):
        # summary.csv and compare.csv print 9 significant digits
        np.testing.assert_allclose(joined[c], joined[f"{c}_pd"], rtol=2e-6, err_msg=c)
    assert (tmp_path / "cmp" / "compare.png").stat().st_size > 20_000
    runs = pd.read_csv(tmp_path / "cmp" / "compare_runs.csv")
    assert len(runs) == 27 and set(runs.seed) == set(SEEDS)


def test_compare_by_and_optional_metrics(tmp_path, rng):
    make_batch(tmp_path / "b", rng, extra_metric=True)
    res = compare([tmp_path / "b"], by=["demand.period_s"], out=tmp_path / "c")
    assert "pd" in set(res["table"].metric)
    # a single run: a mean without an interval
    one = next((tmp_path / "b").rglob("manifest.json")).parent
    res = compare([one], out=tmp_path / "one")
    assert res["keys"] == [] and res["table"]["n"].eq(1).all() and res["table"]["ci_low"].isna().all()


def test_compare_cli_errors(tmp_path, rng, capsys):
    make_batch(tmp_path / "b", rng)
    assert main(["compare", str(tmp_path / "b"), "--by", "demand.period", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--by demand.period: not a scenario field" in err[0] and "demand.period_s" in err[0]
    assert main(["compare", str(tmp_path / "nowhere"), "--out", str(tmp_path / "o")]) == 2
    assert "no such folder" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
    one = next((tmp_path / "b").rglob("manifest.json"))
    keep = one.read_text()
    for text in ("[]", '{"scenario": 5}'):
        one.write_text(text)
        assert main(["compare", str(tmp_path / "b"), "--out", str(tmp_path / "o")]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "manifest.json: scenario: expected a JSON object" in err[0], err
    one.write_text(keep)
    assert not (tmp_path / "o").exists()
    assert main(["compare", str(tmp_path / "b"), "--out", str(tmp_path / "o")]) == 0
    out = capsys.readouterr().out
    assert "9 runs, grouped by demand.period_s" in out


def test_flatten():
    assert flatten({"a": {"b": 1, "c": {"d": [1, 2]}}, "e": None}) == {"a.b": 1, "a.c.d": [1, 2], "e": None}
