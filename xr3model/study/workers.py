"""Local worker processes that die with the process that started them (a sweep's points, the main job's
studies), even when that process is SIGKILLed, so that no orphaned worker or notebook kernel is left."""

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


def pool(workers: int) -> ProcessPoolExecutor:
    """``workers`` processes, each killed when the calling process dies (:func:`die_with_parent`)."""
    return ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context(START_METHOD),
                               initializer=die_with_parent, initargs=(os.getpid(),))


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
