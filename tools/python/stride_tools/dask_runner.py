"""Tasks on Dask: a LocalCluster on this machine or a running scheduler, one retry per task,
results handed to the caller as they arrive, and a progress bar.

A task is a call of a function of jobs.py on a plain dict; jobs.py goes to the workers by value
(cloudpickle), so a `dask worker` needs only the Stride binaries at the paths the tasks name.
"""

import contextlib
import logging
import os
import sys

import cloudpickle
import dask
from distributed import Client, LocalCluster, as_completed
from tqdm import tqdm

from . import common, jobs

cloudpickle.register_pickle_by_value(jobs)

# A worker that dies takes its task with it: the client retries the task once itself, so the
# LocalCluster's scheduler does not resubmit it on its own (a running scheduler keeps its own
# distributed.scheduler.allowed-failures).
dask.config.set({"distributed.scheduler.allowed-failures": 0})


@contextlib.contextmanager
def open_client(workers=None, scheduler=None):
    """A Dask client: of the scheduler at SCHEDULER, or of a LocalCluster of WORKERS processes
    (one thread each) on the loopback interface."""
    if scheduler:
        try:
            client = Client(scheduler, timeout="20s")
        except OSError as e:
            raise common.BadInput(f"--scheduler: {scheduler}: {e}") from None
        with client:
            try:
                client.wait_for_workers(1, timeout=60)
            except TimeoutError:
                raise common.BadInput(f"--scheduler: {scheduler}: no worker joined in 60 s "
                                      f"(dask worker {scheduler})") from None
            yield client
        return
    logging.getLogger("distributed").setLevel(logging.ERROR)
    n = workers or os.cpu_count() or 1
    with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None, silence_logs=logging.ERROR) as cluster, \
            Client(cluster) as client:
        yield client


def slots(client):
    """Tasks the cluster runs at once: its workers' threads."""
    info = client.scheduler_info()
    return max(1, sum(w.get("nthreads", 1) for w in info.get("workers", {}).values()))


class Progress:
    """tqdm's bar on stderr: done / failed / remaining."""

    def __init__(self, total, done=0, desc="runs"):
        self.total, self.done, self.failed = total, done, 0
        self.bar = tqdm(total=total, initial=done, desc=desc, file=sys.stderr, unit="run",
                        dynamic_ncols=True, disable=None)
        self._show()

    def _show(self):
        self.bar.set_postfix_str(f"done {self.done}, failed {self.failed}, "
                                 f"remaining {self.total - self.done - self.failed}")

    def finished(self, ok):
        if ok:
            self.done += 1
        else:
            self.failed += 1
        self.bar.update(1)
        self._show()

    def grow(self, n=1):
        self.total += n
        self.bar.total = self.total
        self._show()

    def note(self, line):
        self.bar.write(line, file=sys.stderr)

    def close(self):
        self.bar.close()


class Runner:
    """Submits tasks, retries a failed or killed one once, and yields each task's final
    (tag, result): result["ok"] false with result["error"] when both attempts failed;
    result["attempts"] says how many ran."""

    def __init__(self, client, tool, retries=1):
        self.client, self.tool, self.retries = client, tool, retries
        self.pending = as_completed()
        self.meta = {}

    def submit(self, function, spec, tag, attempt=1):
        future = self.client.submit(function, spec, pure=False)
        self.meta[future.key] = (function, spec, tag, attempt)
        self.pending.add(future)

    def __len__(self):
        return self.pending.count()

    def results(self, note=print):
        """Yields (tag, result) as tasks finish; note(line) reports failures and retries."""
        for future in self.pending:
            function, spec, tag, attempt = self.meta.pop(future.key)
            try:
                result = future.result()
            except Exception as e:  # a killed worker, a lost connection, a job that raised
                result = {"ok": False, "error": f"{type(e).__name__}: {e}"}
            finally:
                future.release()
            if not result.get("ok"):
                if attempt <= self.retries:
                    note(f"{self.tool}: {tag}: failed ({result['error']}); retrying")
                    self.submit(function, spec, tag, attempt + 1)
                    continue
                note(f"{self.tool}: {tag}: failed {attempt} times: {result['error']}")
            result["attempts"] = attempt
            yield tag, result

    def cancel(self):
        futures = list(self.pending.futures)
        if futures:
            self.client.cancel(futures)
