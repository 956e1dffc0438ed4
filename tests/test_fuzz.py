"""The fuzz suite (issue 10): damaged inputs, odd paths and options, damaged results files.

Every run goes through tests.fuzz.runner (a forked child per run, with its own workspace) and
must end with exit 0/3, 2 (bad input, one line naming the file) or 1 (one line), with no
traceback, no hang, no file left on failure and no input changed. The quick sample runs in
`make test`; the long one is `pytest -m slow tests/test_fuzz.py`, and the campaign behind the
table of the issue's closing note is ``python -m tests.fuzz.campaign --runs 10000``.
"""

from __future__ import annotations

import random

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.fuzz import jobs
from tests.fuzz.damage import WEIGHTS
from tests.fuzz.runner import Job, run_jobs, run_one

QUICK = settings(max_examples=15, deadline=None, suppress_health_check=list(HealthCheck))
LONG = settings(max_examples=600, deadline=None, suppress_health_check=list(HealthCheck))
# The quick sample keeps to the commands that take well under a second on a valid input.
FAST = [(c, i) for c, i in jobs.PAIRS if c in ("hydrostatics", "spectrum")]
CHEAP_KINDS = [k for k in WEIGHTS if k not in ("bomb", "huge_grid")]


def assert_clean(job: Job) -> None:
    outcome = run_one(job, timeout=60)
    assert not outcome.problems, (job.argv, job.line, outcome.problems, outcome.stderr[-2000:])


def _damaged(seed: int, pairs, kinds) -> Job:
    rng = random.Random(seed)
    saved = jobs.PAIRS
    jobs.PAIRS = pairs
    try:
        return jobs.damaged_input(rng, kinds)
    finally:
        jobs.PAIRS = saved


@QUICK
@given(seed=st.integers(0, 2**32))
def test_quick_damaged_inputs(seed):
    assert_clean(_damaged(seed, FAST, CHEAP_KINDS))


@pytest.mark.slow  # the quick suite reads damaged copies in tests/test_io_hardening.py
@QUICK
@given(seed=st.integers(0, 2**32))
def test_corrupt_results_files(seed, tmp_path_factory):
    valid = _valid_results(tmp_path_factory)
    _, content = jobs.corrupt_results(valid, random.Random(seed))
    job = jobs.show_job("show: corrupt HDF5", content)
    job.argv += ["--timeout", "2"]  # a read that loops inside HDF5 is stopped sooner here
    assert_clean(job)


@pytest.mark.slow  # as are the foreign kinds, there
def test_foreign_results_files(tmp_path):
    for content in jobs.foreign_files(tmp_path).values():
        assert_clean(jobs.show_job("show: foreign HDF5", content))


def _fixed(every: int) -> list[Job]:
    return [*jobs.path_jobs(), *jobs.option_jobs()][::every]


def test_odd_options_and_paths():
    """One in five of the fixed jobs (all of them in the slow run)."""
    failures = [(o.job.argv[:4], o.problems) for o in run_jobs(_fixed(5)) if o.problems]
    assert not failures


@pytest.mark.slow
def test_every_odd_option_and_path():
    failures = [(o.job.argv[:4], o.problems) for o in run_jobs(_fixed(1)) if o.problems]
    assert not failures


_VALID: dict[str, bytes] = {}


def _valid_results(factory) -> bytes:
    if "h" not in _VALID:
        path = factory.mktemp("valid") / "hydrostatics.h5"
        o = run_one(
            Job("setup", ["hydrostatics", str(jobs.REPO / "hulls/box-barge.toml"), "-o", str(path)])
        )
        assert o.code == 0, o.stderr
        _VALID["h"] = path.read_bytes()
    return _VALID["h"]


@pytest.mark.slow
def test_every_pair_runs_undamaged():
    """The campaign's starting points: each (command, input) of PAIRS succeeds as shipped."""
    runs = [
        Job("pairs", [c, f"../{i}", "-o", "out.h5"], output="results/out.h5") for c, i in jobs.PAIRS
    ]
    bad = [
        (o.job.argv, o.code, o.problems)
        for o in run_jobs(runs)
        if o.code not in (0, 3) or o.problems
    ]
    assert not bad


@pytest.mark.slow
@LONG
@given(seed=st.integers(0, 2**32))
def test_long_damaged_inputs(seed):
    assert_clean(jobs.damaged_input(random.Random(seed)))
