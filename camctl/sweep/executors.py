"""Where a sweep's trials run: local processes, or a Dask cluster.

Both expose ``submit(fn, *args)`` and ``wait()`` (the calls that finished), so the rounds of
many searches share the workers; a worker that dies costs a retried call, not the sweep.
``close()`` ends workers that have finished their work; ``abort()`` ends a sweep that was stopped
(Ctrl-C, SIGTERM, an error) at once, its calls in flight with it.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import itertools
import logging
import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures.process import BrokenProcessPool
from typing import Any, Protocol

from camctl.errors import CamctlError


class ExecutorError(CamctlError):
    """An executor cannot be started (missing package, unreachable scheduler)."""


class Executor(Protocol):
    """The operations a sweep needs: submit calls, collect them as they finish.

    Attributes:
        workers: How many calls run at once.
    """

    workers: int

    def submit(self, fn: Callable[..., Any], *args: Any) -> int:
        """Start fn(*args) on a worker; returns a key for ``wait``."""

    def wait(self) -> list[tuple[int, Any]]:
        """Block until at least one submitted call finishes; (key, result) of those finished."""

    def close(self) -> None:
        """Stop the workers (cancelling what has not started)."""

    def abort(self) -> None:
        """Stop the workers at once, the calls in flight with them."""


def run_all(
    executor: Executor, fn: Callable[..., Any], calls: Sequence[tuple[Any, ...]]
) -> Iterator[tuple[int, Any]]:
    """fn(*args) for every args in calls, yielded as (index, result) as each finishes.

    The executor must have nothing else in flight (``wait`` would hand over those results).
    """
    index = {executor.submit(fn, *args): i for i, args in enumerate(calls)}
    while index:
        for key, result in executor.wait():
            yield index.pop(key), result


PARENT_POLL_S = 1.0
"""How often a local worker checks that the sweep that started it is still alive (s)."""


def exit_with_parent(parent_pid: int) -> None:
    """Run in each local worker: exit as soon as the process that started it is gone.

    A sweep killed with SIGKILL cannot stop its pool; without this its workers (about 270 MB
    each) would run on as orphans. A daemon thread polls the parent pid.
    """

    def watch() -> None:
        while os.getppid() == parent_pid:
            time.sleep(PARENT_POLL_S)
        os._exit(1)

    threading.Thread(target=watch, name="exit-with-parent", daemon=True).start()


def start_worker(parent_pid: int) -> None:
    """Run in each local worker as it starts: Ctrl-C is the parent's; exit with the parent.

    Ctrl-C in a terminal reaches every process of its group: the sweep stops its workers
    itself (``LocalExecutor.abort``), so a worker ignores it rather than print a traceback.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    exit_with_parent(parent_pid)


def dask_setup(worker: object) -> None:
    """Run by Dask in each LocalCluster worker as it starts (a preload): ignore Ctrl-C.

    As for a local worker (``start_worker``): the sweep closes its cluster itself.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@contextlib.contextmanager
def signals_held() -> Iterator[None]:
    """SIGINT and SIGTERM ignored for the duration (in the main thread), then restored.

    While a stopped sweep terminates its workers, a second Ctrl-C or SIGTERM would raise out
    of the stopping and leave them running.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, signal.SIG_IGN) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


STOP_GRACE_S = 5.0
"""How long a terminated local worker has to exit before it is killed (s)."""


def stop_processes(processes: Sequence[multiprocessing.process.BaseProcess]) -> None:
    """Terminate the processes (SIGTERM); kill those still running ``STOP_GRACE_S`` later."""
    for process in processes:
        process.terminate()
    deadline = time.monotonic() + STOP_GRACE_S
    for process in processes:
        process.join(max(0.0, deadline - time.monotonic()))
    for process in processes:
        if process.is_alive() and _running(process.pid):
            process.kill()
            process.join()


def _running(pid: int | None) -> bool:
    """Whether a process of this id exists.

    The pool's own thread may reap a worker first; ``Process.is_alive`` then still says True,
    as its wait found no child.
    """
    if pid is None:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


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
        self._keys = itertools.count()
        self._calls: dict[int, tuple[Callable[..., Any], tuple[Any, ...]]] = {}
        self._attempts: dict[int, int] = {}
        self._futures: dict[cf.Future[Any], int] = {}

    def _new_pool(self) -> cf.ProcessPoolExecutor:
        return cf.ProcessPoolExecutor(
            self.workers,
            mp_context=multiprocessing.get_context("spawn"),
            initializer=start_worker,
            initargs=(os.getpid(),),
        )

    def submit(self, fn: Callable[..., Any], *args: Any) -> int:
        """Queue fn(*args) on the pool."""
        key = next(self._keys)
        self._calls[key] = (fn, args)
        self._attempts[key] = 0
        self._futures[self._pool.submit(fn, *args)] = key
        return key

    def wait(self) -> list[tuple[int, Any]]:
        """Finished calls; after a worker died, the pool is rebuilt and lost calls resubmitted.

        Raises:
            ExecutorError: A call's worker died more than ``retries`` times.
        """
        done, _ = cf.wait(self._futures, return_when=cf.FIRST_COMPLETED)
        finished, broken = [], False
        for future in done:
            key = self._futures.pop(future)
            try:
                result = future.result()
            except BrokenProcessPool:
                broken = True
                self._futures[future] = key  # lost with the pool; resubmitted below
                continue
            del self._calls[key], self._attempts[key]
            finished.append((key, result))
        if broken:
            lost = list(self._futures.values())
            self._futures.clear()
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = self._new_pool()
            for key in lost:
                self._attempts[key] += 1
                if self._attempts[key] > self.retries:
                    raise ExecutorError(
                        f"a worker died {self._attempts[key]} times running the same trial; "
                        "giving up"
                    )
                fn, args = self._calls[key]
                self._futures[self._pool.submit(fn, *args)] = key
        return finished

    def close(self) -> None:
        """Cancel pending work and stop the workers."""
        self._pool.shutdown(wait=False, cancel_futures=True)

    def abort(self) -> None:
        """Cancel pending work and terminate the workers, their calls in flight with them.

        ``shutdown`` alone returns at once, but the interpreter's exit would then wait for
        every call in flight to finish.
        """
        workers = list((self._pool._processes or {}).values())  # no public API (3.14 has one)
        self._pool.shutdown(wait=False, cancel_futures=True)
        stop_processes(workers)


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
                self._cluster = LocalCluster(
                    n_workers=n,
                    threads_per_worker=1,
                    processes=True,
                    silence_logs=logging.ERROR,  # not a warning per task cancelled by a Ctrl-C
                    preload=[__name__],  # dask_setup: Ctrl-C is the sweep's
                )
                self._client = Client(self._cluster)
        except (OSError, TypeError, ValueError) as exc:  # unreachable; TLS or UCX not set up
            raise ExecutorError(f"sweep.scheduler: cannot reach '{scheduler}' ({exc})") from exc
        self.workers = max(1, len(self._client.scheduler_info().get("workers", {})))
        self._retries = retries
        self._keys = itertools.count()
        self._futures: dict[Any, int] = {}

    def submit(self, fn: Callable[..., Any], *args: Any) -> int:
        """Submit fn(*args) to the cluster, retried by Dask if its worker dies."""
        key = next(self._keys)
        future = self._client.submit(fn, *args, retries=self._retries, pure=False)
        self._futures[future] = key
        return key

    def wait(self) -> list[tuple[int, Any]]:
        """Finished calls."""
        from dask.distributed import wait

        done, _ = wait(list(self._futures), return_when="FIRST_COMPLETED")
        return [(self._futures.pop(future), future.result()) for future in done]

    def close(self) -> None:
        """Close the client and the LocalCluster it started."""
        self._client.close()
        if self._cluster is not None:
            self._cluster.close()

    def abort(self) -> None:
        """Cancel this client's tasks, then close as ``close`` does.

        A LocalCluster's close does not wait for the tasks running on its workers: their
        processes are killed. On an external scheduler a task already running runs on (the
        workers are not this sweep's to stop), but nothing of this sweep starts any more.
        """
        self._client.cancel(list(self._futures), force=True)
        self._futures.clear()
        self.close()


def make_executor(name: str, jobs: int, scheduler: str, retries: int) -> Executor:
    """The executor named by ``sweep.executor``."""
    if name == "local":
        return LocalExecutor(jobs, retries)
    if name == "dask":
        return DaskExecutor(scheduler, jobs, retries)
    raise ExecutorError(f"sweep.executor: unknown executor '{name}'; choose one of: local, dask")
