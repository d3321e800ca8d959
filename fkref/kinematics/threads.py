"""When a compiled kernel runs on numba's threads.

Each parallel kernel (FK, the centre of mass, the Jacobians' assembly) is a function of a
block of poses, compiled once, and a parallel loop over blocks that calls it; every call
picks one (`parallel_worth_it`). (Not one function compiled both ways: numba's disk cache
keys a function by its signature, not by ``parallel=``, so the two would overwrite each
other.) A parallel call pays for waking the other threads and, at its end, for waiting
on the slowest: when another process holds a core, that wait is a scheduler time slice
(milliseconds), which made small parallel calls up to 45x slower than one thread
(issue 15). So calls below `PARALLEL_MIN_WORK` stay on one thread;
above it a time slice is small beside the call, and the threads still halve it on a
quiet machine. `benchmarks/fk_threads.py` measures the policy quiet and with a core busy.
"""

from __future__ import annotations

import os

try:
    import numba
except ImportError:  # pragma: no cover - numba is a dependency; this keeps fkref importable
    numba = None  # type: ignore[assignment]

__all__ = ["PARALLEL_MIN_WORK", "parallel_worth_it", "usable_cores"]

# Work is counted in joint steps (one joint's transform composed for one pose, about 30 ns
# on one core since the FK kernel went SIMD): 200 000 of them are about 6 ms, more than a
# time slice's wait. (At 50 000, with a core busy, panda at B = 10 000 took 1.56x its
# one-thread time: benchmarks/fk_threads.py.)
PARALLEL_MIN_WORK = 200_000


def parallel_worth_it(work: int) -> bool:
    """Whether a call of ``work`` joint steps runs on numba's threads."""
    return numba is not None and work >= PARALLEL_MIN_WORK and numba.get_num_threads() > 1


def usable_cores() -> int:
    """The cores this process may run on: its CPU affinity where the OS tells it (a job
    pinned by ``taskset`` or a container's cpuset), else every core."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1
