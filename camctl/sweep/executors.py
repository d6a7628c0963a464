"""Where a sweep's trials run: local processes, or a Dask cluster.

Both expose ``submit(fn, *args) -> future`` and ``as_completed(futures)``; everything else is
the sweep's.
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import os
from collections.abc import Callable, Iterable, Iterator
from typing import Any, Protocol

from camctl.errors import CamctlError


class ExecutorError(CamctlError):
    """An executor cannot be started (missing package, unreachable scheduler)."""


class Executor(Protocol):
    """The two operations a sweep needs."""

    workers: int

    def submit(self, fn: Callable[..., Any], *args: Any) -> Any:
        """Start fn(*args) somewhere; a future."""

    def as_completed(self, futures: Iterable[Any]) -> Iterator[Any]:
        """The futures as they finish."""

    def close(self) -> None:
        """Stop the workers (cancelling what has not started)."""


class LocalExecutor:
    """A pool of local processes (spawned, so no state leaks from the parent).

    Args:
        jobs: Worker processes; 0 means one per core.
    """

    def __init__(self, jobs: int = 0) -> None:
        self.workers = jobs if jobs > 0 else (os.cpu_count() or 1)
        self._pool = cf.ProcessPoolExecutor(
            self.workers, mp_context=multiprocessing.get_context("spawn")
        )

    def submit(self, fn: Callable[..., Any], *args: Any) -> cf.Future[Any]:
        """Run fn(*args) in a worker process."""
        return self._pool.submit(fn, *args)

    def as_completed(self, futures: Iterable[cf.Future[Any]]) -> Iterator[cf.Future[Any]]:
        """Futures in completion order."""
        return cf.as_completed(list(futures))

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

    def submit(self, fn: Callable[..., Any], *args: Any) -> Any:
        """Run fn(*args) on the cluster, retried if its worker dies."""
        return self._client.submit(fn, *args, retries=self._retries, pure=False)

    def as_completed(self, futures: Iterable[Any]) -> Iterator[Any]:
        """Futures in completion order."""
        from dask.distributed import as_completed

        return iter(as_completed(list(futures)))

    def close(self) -> None:
        """Close the client and the LocalCluster it started."""
        self._client.close()
        if self._cluster is not None:
            self._cluster.close()


def make_executor(name: str, jobs: int, scheduler: str, retries: int) -> Executor:
    """The executor named by ``sweep.executor``."""
    if name == "local":
        return LocalExecutor(jobs)
    if name == "dask":
        return DaskExecutor(scheduler, jobs, retries)
    raise ExecutorError(f"sweep.executor: unknown executor '{name}'; choose one of: local, dask")
