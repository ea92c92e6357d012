"""The one way many jobs run: tasks on a Dask cluster.

By default the cluster is a ``LocalCluster`` on this machine's cores, started on first use and
kept for the life of the process (starting one costs seconds); given a scheduler's address
(``tcp://HOST:PORT``) the same jobs run on an existing cluster. A job that itself runs many jobs
(a benchmark's whole inspection, say) submits them to the cluster it runs on, from a seceded
worker thread, instead of starting a pool inside a worker. Every caller (``run_batch``, the
benchmark suite, the optimiser, the sweeps, the whole inspection's sorties) goes through here.
"""

from __future__ import annotations

import atexit
import functools
import logging
from collections.abc import Callable, Iterator, Sequence
from contextlib import AbstractContextManager, nullcontext
from typing import Any, TypeVar

from distributed import Client, LocalCluster, as_completed, get_worker, worker_client
from tqdm import tqdm

PROGRESS = "springworm-progress"
"""The Dask event topic a long job's news travels on, to the progress bar that waits on it."""

Job = TypeVar("Job")
Result = TypeVar("Result")


@functools.cache
def _local(workers: int, processes: bool) -> Client:
    """A cluster of ``workers`` single-threaded worker processes (or one process of
    ``workers`` threads), kept until the interpreter exits."""
    cluster = LocalCluster(
        n_workers=workers if processes else 1,
        threads_per_worker=1 if processes else workers,
        processes=processes,
        dashboard_address="127.0.0.1:0",
        silence_logs=logging.ERROR,
    )
    client = Client(cluster, set_as_default=False)
    atexit.register(_close, client, cluster)
    return client


def _close(client: Client, cluster: LocalCluster) -> None:
    """Shut a local cluster down at exit."""
    client.close()
    cluster.close()


@functools.cache
def _remote(address: str) -> Client:
    """A client of the cluster whose scheduler listens at ``address``."""
    client = Client(address, set_as_default=False)
    atexit.register(client.close)
    return client


def _in_worker() -> bool:
    """Whether this code runs inside a Dask worker's task."""
    try:
        get_worker()
    except ValueError:
        return False
    return True


def cluster(
    workers: int, processes: bool = True, scheduler: str | None = None
) -> AbstractContextManager[Client]:
    """The client jobs are submitted to: the cluster this task runs on (from inside a worker),
    the one at ``scheduler``, or the local one."""
    if _in_worker():
        return worker_client()
    return nullcontext(_remote(scheduler) if scheduler else _local(workers, processes))


def dashboard(client: Client) -> str:
    """The cluster's dashboard address, or a note that it has none."""
    return str(client.dashboard_link or "no dashboard")


def tell(news: str) -> None:
    """Show ``news`` on the progress bar of whoever waits on this task (a job that runs for an
    hour, a whole inspection's sorties flown so far, say); nothing outside a worker."""
    if _in_worker():
        get_worker().log_event(PROGRESS, news)


def as_done(
    jobs: Sequence[Job],
    fn: Callable[[Job], Result],
    workers: int,
    processes: bool = True,
    scheduler: str | None = None,
    progress: bool = True,
    unit: str = "job",
) -> Iterator[tuple[int, Result]]:
    """``fn`` on every job on the cluster, each ``(index, result)`` as it finishes, with a
    progress bar that names the dashboard; jobs start in the order given. An exception that
    ``fn`` raises is raised here. What a job ``tell``s shows on the bar, beside the dashboard."""
    if not jobs:
        return
    with cluster(workers, processes, scheduler) as client:
        bar = tqdm(total=len(jobs), unit=unit, disable=not progress, leave=False)
        where = f"dashboard {dashboard(client)}"
        bar.set_postfix_str(where)
        if progress:  # before the jobs, on the same stream: the scheduler hears it first
            client.subscribe_topic(
                PROGRESS, lambda event: bar.set_postfix_str(f"{event[1]}, {where}")
            )
        futures = {client.submit(fn, job, pure=False, priority=-i): i for i, job in enumerate(jobs)}
        try:
            with bar:
                for future in as_completed(futures, loop=client.loop):
                    bar.update()
                    yield futures[future], future.result()
        finally:
            if progress:
                client.unsubscribe_topic(PROGRESS)


def in_order(
    jobs: Sequence[Job],
    fn: Callable[[Job], Result],
    workers: int,
    processes: bool = True,
    scheduler: str | None = None,
    progress: bool = True,
    unit: str = "job",
) -> Iterator[Result]:
    """``fn`` on every job on the cluster, the results in the order of ``jobs``, each as soon
    as it and every one before it has finished."""
    waiting: dict[int, Any] = {}
    ready = 0
    for i, result in as_done(jobs, fn, workers, processes, scheduler, progress, unit):
        waiting[i] = result
        while ready in waiting:
            yield waiting.pop(ready)
            ready += 1
