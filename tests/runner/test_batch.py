"""The batch API: rollouts on every core give what each gives alone."""

from springworm_sim.runner import engine
from springworm_sim.runner.batch import RolloutJob, run_batch, run_job


def test_batch_gives_the_same_metrics_as_one_by_one(params):
    jobs = [RolloutJob("flat", "forward", 1.5, seed=s, params=params) for s in (0, 3)]
    batched = run_batch(jobs, workers=2, progress=False)
    for job, result in zip(jobs, batched, strict=True):
        alone = run_job(job)
        timing = {"wall_time_s", "real_time_factor"}
        assert {k: v for k, v in result.items() if k not in timing} == {
            k: v for k, v in alone.items() if k not in timing
        }
    assert batched[0]["distance_mm"] != batched[1]["distance_mm"]  # the seeds differ


def _square(x: int) -> int:
    return x * x


def _sum_of_squares(n: int) -> int:
    """A job that runs jobs itself, as a benchmark's whole inspection runs its sorties."""
    return sum(run_batch(list(range(n)), workers=2, processes=True, progress=False, fn=_square))


def test_a_job_that_runs_jobs_runs_them_on_the_cluster_it_runs_on():
    # Each outer job waits on its inner ones from a seceded worker thread: with two worker
    # processes busy with the outer jobs, a pool started inside them could not run at all.
    outer = run_batch([2, 3], workers=2, processes=True, progress=False, fn=_sum_of_squares)
    assert outer == [1, 5]


def _telling(x: int) -> int:
    """A long job's news after jobs of its own, as a whole inspection tells the sorties it
    has flown (from its seceded worker thread)."""
    squares = []
    for y in engine.in_order([x], _square, workers=2, progress=False):
        engine.tell(f"job {x} half way")
        squares.append(y)
    return squares[0]


def test_a_jobs_news_shows_on_the_bar_that_waits_on_it(capsys):
    assert run_batch([7], workers=2, processes=True, fn=_telling) == [49]
    assert "job 7 half way" in capsys.readouterr().err
    engine.tell("outside a worker")  # tells no one, and does not fail
