"""Local worker processes that die with the process that started them (a sweep's points, the main job's
studies), even when that process is SIGKILLed, so that no orphaned worker or notebook kernel is left.

The parent decides when its workers stop: a worker ignores SIGINT (a Ctrl-C at the terminal reaches the
whole process group, and an idle worker would print a traceback of its own).  Leaving a :func:`pool`'s
``with`` block on a Ctrl-C (``KeyboardInterrupt``, or ``SystemExit``) cancels the queued tasks and stops the
workers at once (:func:`stop`: SIGTERM, which a worker turns into ``SystemExit`` so that its ``finally`` blocks
run, then SIGKILL after ``STOP_GRACE_S``); leaving it on a failed task cancels the queued tasks and waits for
the running ones only.  ``ProcessPoolExecutor`` itself would run every queued task first."""

from __future__ import annotations

import ctypes
import multiprocessing
import os
import signal
import sys
import threading
import time
from concurrent.futures import Executor, Future, ProcessPoolExecutor

#: How workers start: forked on Linux (no second import of the package; the worker's parent is the caller,
#: which PR_SET_PDEATHSIG needs, and a forkserver would not give), spawned elsewhere.
START_METHOD = "fork" if sys.platform.startswith("linux") else "spawn"


#: Seconds a stopped worker has to finish its ``finally`` blocks (remove a scratch file, kill its notebook
#: kernel) after SIGTERM before it is killed.
STOP_GRACE_S = 3.0


class Pool(ProcessPoolExecutor):
    """A process pool whose ``with`` block, left on an exception, runs no queued task, and on a Ctrl-C stops its
    running ones too (:func:`stop`)."""

    def submit(self, fn, /, *args, **kwargs):
        return super().submit(_task, fn, *args, **kwargs)

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            return super().__exit__(exc_type, exc, tb)
        if issubclass(exc_type, Exception):
            self.shutdown(wait=True, cancel_futures=True)
        else:
            stop(self)
        return False


def pool(workers: int) -> Pool:
    """``workers`` processes, each killed when the calling process dies (:func:`die_with_parent`) and
    stopped by its parent only (:func:`worker_signals`)."""
    return Pool(max_workers=workers, mp_context=multiprocessing.get_context(START_METHOD),
                initializer=_init_worker, initargs=(os.getpid(),))


def _init_worker(parent: int) -> None:
    die_with_parent(parent)
    worker_signals()


#: Set in a worker by SIGTERM (:func:`stop`): the task it was running unwinds, and the worker then leaves
#: instead of taking a task already queued for it (a pool queues one more task than it has workers).
_stopping = False


def _terminated(signum, frame):
    global _stopping
    _stopping = True
    raise SystemExit(128 + signum)


def _task(fn, *args, **kwargs):
    """A task in a :class:`Pool` worker: ``fn``, after which a stopped worker exits at once."""
    try:
        return fn(*args, **kwargs)
    except SystemExit:
        if _stopping:                                  # its finally blocks have run: leave now
            os._exit(143)
        raise


def worker_signals() -> None:
    """In a worker: ignore SIGINT (the parent gets it and stops its workers), and turn SIGTERM into
    ``SystemExit`` so that a stopped task unwinds (its scratch files removed, its kernel killed)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _terminated)


def stop(executor: ProcessPoolExecutor, grace: float = STOP_GRACE_S) -> None:
    """Cancel the queued tasks of ``executor`` and stop its workers now: SIGTERM, then SIGKILL for any
    still running ``grace`` seconds later; returns when every worker has exited."""
    processes = list((getattr(executor, "_processes", None) or {}).values())
    executor.shutdown(wait=False, cancel_futures=True)
    for proc in processes:
        if proc.is_alive():
            proc.terminate()
    deadline = time.monotonic() + grace
    for proc in processes:
        proc.join(max(0.0, deadline - time.monotonic()))
        if proc.is_alive():
            proc.kill()
            proc.join(5.0)


class InProcess(Executor):
    """An executor that runs each call at once, in this process: one worker needs no process of its own, and
    a dask worker (a daemonic process) may not start any."""

    def submit(self, fn, /, *args, **kwargs):
        done = Future()
        try:
            done.set_result(fn(*args, **kwargs))
        except BaseException as err:
            done.set_exception(err)
        return done


def executor(workers: int, jobs: int) -> Executor:
    """:func:`pool` of ``min(workers, jobs)`` processes, or :class:`InProcess` when that is one."""
    n = min(workers, jobs)
    return pool(n) if n > 1 else InProcess()


def die_with_parent(parent: int) -> None:
    """Worker initializer: the worker dies with ``parent``, even a SIGKILLed one (Linux: the kernel sends
    it SIGKILL; elsewhere a thread watches the parent).  Its papermill kernel, a child of the worker,
    polls its own parent (ipykernel's ParentPollerUnix, JPY_PARENT_PID) and exits within a second."""
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            if libc.prctl(1, signal.SIGKILL, 0, 0, 0) == 0:          # PR_SET_PDEATHSIG
                if os.getppid() != parent:                            # the parent died before prctl
                    os._exit(1)
                return
        except (OSError, AttributeError):
            pass
    threading.Thread(target=_watch_parent, args=(parent,), daemon=True, name="xr3-parent-watch").start()


def _watch_parent(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(0.5)
    os._exit(1)
