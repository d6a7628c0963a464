"""Where a sweep's trials run: local processes, or a Dask cluster.

Both expose ``call(fn, *args)`` and ``run(fn, calls)`` (results as they finish); a worker that
dies costs a retried call, not the sweep.
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures.process import BrokenProcessPool
from typing import Any, Protocol

from camctl.errors import CamctlError


class ExecutorError(CamctlError):
    """An executor cannot be started (missing package, unreachable scheduler)."""


class Executor(Protocol):
    """The operations a sweep needs.

    Attributes:
        workers: How many calls run at once.
    """

    workers: int

    def call(self, fn: Callable[..., Any], *args: Any) -> Any:
        """fn(*args) on a worker, waited for."""

    def run(
        self, fn: Callable[..., Any], calls: Sequence[tuple[Any, ...]]
    ) -> Iterator[tuple[int, Any]]:
        """fn(*args) for every args in calls, yielded as (index, result) as each finishes."""

    def close(self) -> None:
        """Stop the workers (cancelling what has not started)."""


class LocalExecutor:
    """A pool of local processes (spawned, so no state leaks from the parent).

    A worker process that dies (killed, out of memory) breaks a ``ProcessPoolExecutor``; the pool
    is then rebuilt and only the calls that did not finish are submitted again, each at most
    ``retries`` times, so a dead worker costs its trials, not the sweep.

    Args:
        jobs: Worker processes; 0 means one per core.
        retries: Times a call whose worker died is submitted again.
    """

    def __init__(self, jobs: int = 0, retries: int = 1) -> None:
        self.workers = jobs if jobs > 0 else (os.cpu_count() or 1)
        self.retries = retries
        self._pool = self._new_pool()

    def _new_pool(self) -> cf.ProcessPoolExecutor:
        return cf.ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("spawn"))

    def call(self, fn: Callable[..., Any], *args: Any) -> Any:
        """fn(*args) in a worker process."""
        return next(self.run(fn, [args]))[1]

    def run(
        self, fn: Callable[..., Any], calls: Sequence[tuple[Any, ...]]
    ) -> Iterator[tuple[int, Any]]:
        """Every call, in completion order, resubmitting those whose worker died."""
        pending = dict(enumerate(calls))
        attempts = dict.fromkeys(pending, 0)
        while pending:
            futures = {self._pool.submit(fn, *args): i for i, args in pending.items()}
            try:
                for future in cf.as_completed(futures):
                    i = futures[future]
                    result = future.result()
                    del pending[i]
                    yield i, result
            except BrokenProcessPool:
                self._pool.shutdown(wait=False, cancel_futures=True)
                self._pool = self._new_pool()
                for i in pending:
                    attempts[i] += 1
                    if attempts[i] > self.retries:
                        raise ExecutorError(
                            f"a worker died {attempts[i]} times running the same trial; giving up"
                        ) from None

    def close(self) -> None:
        """Cancel pending work and stop the workers."""
        self._pool.shutdown(wait=False, cancel_futures=True)


class DaskExecutor:
    """A Dask distributed client: an existing scheduler, or a LocalCluster.

    Args:
        scheduler: Scheduler address (``tcp://host:8786``); empty starts a LocalCluster.
        jobs: Workers of the LocalCluster (0: one per core).
        retries: Retries of a task whose worker died.
    """

    def __init__(self, scheduler: str = "", jobs: int = 0, retries: int = 1) -> None:
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError as exc:
            raise ExecutorError(
                "sweep.executor=dask needs Dask distributed (pip install 'dask[distributed]')"
            ) from exc
        self._cluster = None
        try:
            if scheduler:
                self._client = Client(scheduler, timeout="10s")
            else:
                n = jobs if jobs > 0 else (os.cpu_count() or 1)
                self._cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True)
                self._client = Client(self._cluster)
        except OSError as exc:
            raise ExecutorError(f"sweep.scheduler: cannot reach '{scheduler}' ({exc})") from exc
        self.workers = max(1, len(self._client.scheduler_info().get("workers", {})))
        self._retries = retries

    def call(self, fn: Callable[..., Any], *args: Any) -> Any:
        """fn(*args) on the cluster."""
        return self._client.submit(fn, *args, retries=self._retries, pure=False).result()

    def run(
        self, fn: Callable[..., Any], calls: Sequence[tuple[Any, ...]]
    ) -> Iterator[tuple[int, Any]]:
        """Every call on the cluster, retried by Dask if its worker dies; in completion order."""
        from dask.distributed import as_completed

        futures = {
            self._client.submit(fn, *args, retries=self._retries, pure=False): i
            for i, args in enumerate(calls)
        }
        for future in as_completed(list(futures)):
            yield futures[future], future.result()

    def close(self) -> None:
        """Close the client and the LocalCluster it started."""
        self._client.close()
        if self._cluster is not None:
            self._cluster.close()


def make_executor(name: str, jobs: int, scheduler: str, retries: int) -> Executor:
    """The executor named by ``sweep.executor``."""
    if name == "local":
        return LocalExecutor(jobs, retries)
    if name == "dask":
        return DaskExecutor(scheduler, jobs, retries)
    raise ExecutorError(f"sweep.executor: unknown executor '{name}'; choose one of: local, dask")
