"""``fleetsim bench report``: docs/results.md, the study pages and README's headline table,
rendered from benchmarks/results/ and nowhere else."""
import json
import shutil
import sys
import types

import pytest

from fleetsim import benchmarks
from fleetsim.benchmarks.runner import results_page as rp
from fleetsim.benchmarks.runner.report import Row, comparison
from fleetsim.benchmarks.runner.suite import Study
from fleetsim.cli import main

FAKE_README = f"# fake\n\nabove\n\n{rp.BEGIN}\nold table\n{rp.END}\n\nbelow\n"


def test_the_committed_pages_are_what_the_result_files_give(tmp_path):
    """Regenerated into a copy of the checkout, every generated file equals the committed one."""
    (tmp_path / "benchmarks").mkdir()
    shutil.copytree(rp.RESULTS_DIR, tmp_path / "benchmarks" / "results")
    shutil.copy(rp.ROOT / rp.README, tmp_path / rp.README)
    (tmp_path / "docs").mkdir()
    shutil.copy(rp.ROOT / rp.PAGE, tmp_path / rp.PAGE)
    stale = rp.write_report(tmp_path)
    assert [p.relative_to(tmp_path) for p in stale] == [], "run `fleetsim bench report` and commit what it writes"
    for rel in (rp.PAGE, rp.README):
        assert (tmp_path / rel).read_text() == (rp.ROOT / rel).read_text()
    for name in benchmarks.STUDIES:
        if not (rp.RESULTS_DIR / name / "results.json").is_file():     # a study not run yet has no page
            continue
        assert ((tmp_path / "benchmarks" / "results" / name / "results.md").read_text()
                == (rp.RESULTS_DIR / name / "results.md").read_text())


def test_bench_report_check_on_the_checkout_finds_nothing_stale(capsys):
    assert main(["bench", "report", "--check"]) == 0
    assert "up to date" in capsys.readouterr().out


def _fake_studies(monkeypatch):
    """A study on the sweep runner ('fake') and one with only table() ('plain'), registered."""
    fake = types.ModuleType("fake_results_study")
    fake.__doc__ = "fake: counts things per second.\n\nSecond paragraph, not shown."

    def tables(s):
        return [comparison("fake throughput", [Row(f"{name}/s", v, target=">= 3") for name, v in s["rows"].items()])]

    fake.STUDY = Study("fake", object, lambda cfg: [], lambda cfg, res, quick: {}, tables,
                       plots=lambda s: {"bars": None, "never_drawn": None})
    plain = types.ModuleType("plain_results_study")
    plain.__doc__ = "plain: one line of text."
    plain.table = lambda s: f"### plain\n\nvalue {s['value']}"
    for mod in (fake, plain):
        monkeypatch.setitem(sys.modules, mod.__name__, mod)
    monkeypatch.setattr(benchmarks, "STUDIES", {"fake": fake.__name__, "missing": "fleetsim.benchmarks.studies.gridmap",
                                                "plain": plain.__name__})


def _results(tmp_path, rows):
    res = tmp_path / "benchmarks" / "results"
    machine = {"cpu": "Test CPU", "cores": 2, "python": "3.11", "date": "2030-01-02T03:04:05+0000"}
    (res / "fake").mkdir(parents=True)
    (res / "fake" / "results.json").write_text(json.dumps(
        {"study": "fake", "code_version": "0123456789abcdef", "config_file": "benchmarks/fake.yaml", "config": {},
         "backend": "pool", "summary": {"quick": False, "machine": machine, "rows": rows},
         "cells": {"s": [{"cell": {}, "result": {}}]}}))
    (res / "fake" / "bars.png").write_bytes(b"png")
    (res / "plain").mkdir()
    (res / "plain" / "results.json").write_text(json.dumps({"study": "plain", "code_version": "c",
                                                            "summary": {"value": 7, "machine": machine}}))
    (res / "suite.json").write_text(json.dumps({"quick": False, "code_version": "c" * 16, "machine": machine,
                                                "total_seconds": 600.0, "studies": [
                                                    {"study": "fake", "status": "ok", "seconds": 60.0},
                                                    {"study": "plain", "status": "failed", "seconds": 6.0}]}))
    run = {"scenario": "corridor", "detector": "oracle", "seeds": [0, 1], "target_rmse_m": 0.5,
           "target_rmse_after_first_view_m": None, "rmse_m": 0.25, "mean_nees": 3.0, "accepted": 0,
           "hypotheses": 1234, "wrong_associations": 0, "diverged_runs": 0}
    (res / "coop-fake.json").write_text(json.dumps({"comparison": {"none": run, "ci": {**run, "target_rmse_m": 0.3,
                                                                                         "accepted": 1000}}}))
    (res / "evals").mkdir()
    (res / "evals" / "points.json").write_text(json.dumps(
        {"model": "cls-points", "weights": "shipped", "world": "warehouse", "preset": "thesis-field", "scan_hz": 10.0,
         "trained_scan_hz": 10.0, "localization": "ekf", "track": True, "seeds": [1000, 1001], "minutes": 1.5,
         "precision": 0.5, "recall": 0.25, "pos_error_m": 0.045, "ap_0.3": 0.125,
         "details": {"class_agnostic": {"precision": 0.75, "recall": 0.625}}}))
    (tmp_path / "README.md").write_text(FAKE_README)
    return res


HEADLINES = (rp.Headline("things", "fake", lambda s: f"{s['rows']['cls']:.1f}/s", thesis="2/s"),
             rp.Headline("suite", "suite", lambda s: f"{s['total_seconds'] / 60:.0f} min"))


def test_the_generator_renders_every_study_row_and_run_from_the_files(tmp_path, monkeypatch):
    _fake_studies(monkeypatch)
    res = _results(tmp_path, {"cls": 12.0})
    written = rp.write_report(tmp_path, headlines=HEADLINES)
    assert sorted(p.relative_to(tmp_path).as_posix() for p in written) == [
        "README.md", "benchmarks/results/fake/results.md", "benchmarks/results/plain/results.md", "docs/results.md"]
    page = (tmp_path / "docs" / "results.md").read_text()
    assert "## fake\n\nCounts things per second.\n" in page and "Second paragraph" not in page
    assert "Test CPU (2 cores), 2030-01-02, code version `0123456789ab`" in page
    assert "| cls/s | 12 | — | — | >= 3 |" in page
    assert "(../benchmarks/results/fake/bars.png)" in page and "never_drawn" not in page   # only PNGs on disk
    assert "## plain\n\nOne line of text." in page and "value 7" in page
    assert "missing" not in page                                  # a study without results is left out
    assert "| [plain](#plain) | failed | 0.1 |" in page and "| **total** | 1/2 ok | **10.0** |" in page
    assert "| coop-fake.json | corridor | oracle | ci | 0.300 | — | 0.250 | 3.00 | 1,000 / 1,234 | 0 | 0/2 | — |" in page
    assert ("| points.json | cls-points | shipped | warehouse | thesis-field (10 / 10) | ekf | yes | 2 x 1.5 | 50.00 | "
            "25.00 | 75.00 / 62.50 | 0.045 | 12.50 |") in page
    readme = (tmp_path / "README.md").read_text()
    assert readme.startswith("# fake\n\nabove\n\n") and readme.endswith(f"{rp.END}\n\nbelow\n")
    assert "old table" not in readme
    assert "| [things](docs/results.md#fake) | 12.0/s | 2/s |" in readme
    assert "| [suite](docs/results.md#suite) | 10 min | — |" in readme
    study_md = (res / "fake" / "results.md").read_text()
    assert study_md.startswith("# fake\n\nConfiguration `benchmarks/fake.yaml`") and "![bars](bars.png)" in study_md
    assert (res / "plain" / "results.md").read_text().startswith(      # off the runner: where it ran, still
        "# plain\n\nMachine: Test CPU, 2 cores, Python 3.11, 2030-01-02T03:04:05+0000. Raw numbers")

    # Deterministic: a second run writes nothing; --check-style runs only list.
    assert rp.write_report(tmp_path, headlines=HEADLINES) == []
    # A new row in a study's results appears on the page without touching the generator.
    _results(tmp_path / "again", {"cls": 12.0, "cls-points": 45.0})
    rp.write_report(tmp_path / "again", headlines=HEADLINES)
    assert "| cls-points/s | 45 | — | — | >= 3 |" in (tmp_path / "again" / "docs" / "results.md").read_text()
    before = page
    (res / "fake" / "results.json").write_text((res / "fake" / "results.json").read_text().replace("12.0", "13.0"))
    stale = rp.write_report(tmp_path, check=True, headlines=HEADLINES)
    assert {p.name for p in stale} == {"results.md", "README.md"} and len(stale) == 3
    assert (tmp_path / "docs" / "results.md").read_text() == before            # check writes nothing


def test_another_run_of_a_study_is_rendered_after_the_study(tmp_path, monkeypatch):
    _fake_studies(monkeypatch)
    res = _results(tmp_path, {"cls": 12.0})
    (res / "fake-field").mkdir()
    head = json.loads((res / "fake" / "results.json").read_text())
    (res / "fake-field" / "results.json").write_text(json.dumps({**head, "summary": {**head["summary"],
                                                                                     "rows": {"cls": 4.0}}}))
    (res / "fake-other").mkdir()                                  # another study's directory: not fake's run
    (res / "fake-other" / "results.json").write_text(json.dumps({"study": "plain", "summary": {"value": 1}}))
    written = rp.write_report(tmp_path, headlines=HEADLINES)
    assert "benchmarks/results/fake-field/results.md" in [p.relative_to(tmp_path).as_posix() for p in written]
    page = (tmp_path / "docs" / "results.md").read_text()
    assert "Other runs: [fake-field](#fake-field)." in page and "fake-other" not in page
    fake, field, plain = page.index("## fake\n"), page.index("## fake-field\n"), page.index("## plain\n")
    assert fake < field < plain
    section = page[field:plain]
    assert "Another run of [fake](#fake): Counts things per second." in section and "| cls/s | 4 |" in section
    assert "(../benchmarks/results/fake-field/results.json)" in section
    assert (res / "fake-field" / "results.md").read_text().startswith("# fake-field\n")
    assert "| [things](docs/results.md#fake) | 12.0/s |" in (tmp_path / "README.md").read_text()   # the study's own


def test_the_generator_says_what_is_wrong(tmp_path, monkeypatch):
    _fake_studies(monkeypatch)
    _results(tmp_path, {"cls": 12.0})
    (tmp_path / "README.md").write_text("# no markers\n")
    with pytest.raises(ValueError, match="README.md: needs the lines"):
        rp.write_report(tmp_path, headlines=HEADLINES)
    (tmp_path / "README.md").write_text(FAKE_README)
    bad = (rp.Headline("gone", "fake", lambda s: s["rows"]["dyn-map"]),)
    with pytest.raises(ValueError, match="headline 'gone': fake's summary lacks 'dyn-map'"):
        rp.write_report(tmp_path, headlines=bad)
    with pytest.raises(ValueError, match="study 'absent' has no results.json"):
        rp.write_report(tmp_path, headlines=(rp.Headline("x", "absent", str),))
    (tmp_path / "benchmarks" / "results" / "plain" / "results.json").write_text("{not json")
    with pytest.raises(ValueError, match="plain/results.json: not a study's results.json"):
        rp.write_report(tmp_path, headlines=HEADLINES)
