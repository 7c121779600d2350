"""Run one export over several models, in parallel processes, so one failure stops nothing.

``run_batch(task, models, jobs, progress)`` calls ``task(model, progress)`` for each model.
With ``jobs > 1`` every model runs in its own *spawned* process (a fresh interpreter with
its own EGL context: GL state is never shared across a fork), at most ``jobs`` at a time;
a model that raises, or whose process dies, becomes one line in the report and the others
go on. ``task`` must then be picklable: a module-level function, or a
``functools.partial`` of one with plain arguments.

``progress(done, total) -> bool`` sees the frames of all models summed; returning False
cancels: no new model starts and running workers are stopped.
"""
from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Any

from s25d.errors import S25DError

ProgressFn = Callable[[int, int], bool]
ModelTask = Callable[[str, ProgressFn], Any]


@dataclass(frozen=True)
class BatchFailure:
    """One model that failed, and the one line that says why."""

    model: str
    message: str


@dataclass
class BatchReport:
    """What a batch did: models completed, failures (in input order), and whether it was cancelled."""

    completed: list[str] = field(default_factory=list)
    failures: list[BatchFailure] = field(default_factory=list)
    cancelled: bool = False

    @property
    def ok(self) -> bool:
        return not self.failures and not self.cancelled


def failure_line(model: str, error: BaseException) -> str:
    """One line naming the model: a user error's own message, or the type of an internal one."""
    text = str(error).strip().splitlines()[0] if str(error).strip() else ""
    if not isinstance(error, S25DError):
        text = f"{type(error).__name__}: {text}" if text else type(error).__name__
    name = Path(model).name
    return text if text.startswith((model, name)) else f"{model}: {text}"


class _Tally:
    """Frames done over all models, with the totals of models not yet started estimated."""

    def __init__(self, models: Sequence[str], progress: ProgressFn | None) -> None:
        self.progress = progress
        self.done = dict.fromkeys(models, 0)
        self.total: dict[str, int] = {}

    def update(self, model: str, done: int, total: int) -> bool:
        self.done[model], self.total[model] = done, total
        return self._report()

    def finish(self, model: str) -> bool:
        total = self.total.get(model, max(self.total.values(), default=1))
        self.done[model] = self.total[model] = total
        return self._report()

    def _report(self) -> bool:
        if self.progress is None:
            return True
        guess = max(self.total.values(), default=1)
        total = sum(self.total.get(model, guess) for model in self.done)
        return self.progress(sum(self.done.values()), total) is not False


def run_batch(task: ModelTask, models: Sequence[str], jobs: int = 1, progress: ProgressFn | None = None) -> BatchReport:
    """Run ``task`` on every model; never raises for a model's failure (see the module doc)."""
    models = list(models)
    tally = _Tally(models, progress)
    if jobs <= 1 or len(models) == 1:
        report = _run_here(task, models, tally)
    else:
        report = _run_spawned(task, models, min(jobs, len(models)), tally)
    order = {model: index for index, model in enumerate(models)}
    report.failures.sort(key=lambda failure: order[failure.model])
    return report


def _run_here(task: ModelTask, models: list[str], tally: _Tally) -> BatchReport:
    report = BatchReport()
    for model in models:
        cancelled = False

        def model_progress(done: int, total: int, model: str = model) -> bool:
            nonlocal cancelled
            cancelled = cancelled or not tally.update(model, done, total)
            return not cancelled

        try:
            task(model, model_progress)
        except Exception as error:  # noqa: BLE001 - one model's failure is reported, the rest go on
            report.failures.append(BatchFailure(model, failure_line(model, error)))
            tally.finish(model)
            continue
        if cancelled:
            report.cancelled = True
            break
        report.completed.append(model)
        if not tally.finish(model):
            report.cancelled = True
            break
    return report


def _worker(task: ModelTask, model: str, conn: Connection) -> None:
    """The body of a spawned worker: run one model, send progress and the outcome."""

    def send_progress(done: int, total: int) -> bool:
        conn.send(("progress", done, total))
        return True

    try:
        task(model, send_progress)
        conn.send(("done", ""))
    except BaseException as error:  # noqa: BLE001 - everything goes back as one line
        conn.send(("failed", failure_line(model, error)))
    finally:
        conn.close()


def _run_spawned(task: ModelTask, models: list[str], jobs: int, tally: _Tally) -> BatchReport:
    context = multiprocessing.get_context("spawn")
    report = BatchReport()
    pending = list(reversed(models))
    running: dict[Connection, tuple[str, Any]] = {}
    try:
        while (pending and not report.cancelled) or running:
            while pending and len(running) < jobs and not report.cancelled:
                model = pending.pop()
                receiver, sender = context.Pipe(duplex=False)
                process = context.Process(target=_worker, args=(task, model, sender), daemon=True)
                process.start()
                sender.close()
                running[receiver] = (model, process)
            for ready in wait(list(running)):
                assert isinstance(ready, Connection)  # wait() hands back the objects it was given
                conn = ready
                model, process = running[conn]
                if _handle_message(conn, model, process, tally, report):
                    conn.close()
                    del running[conn]
                if report.cancelled:
                    break
            if report.cancelled:
                _stop(running)
    finally:
        _stop(running)
    return report


def _handle_message(conn: Connection, model: str, process: Any, tally: _Tally, report: BatchReport) -> bool:
    """Read one message from a worker; True when that worker is finished."""
    try:
        message = conn.recv()
    except (EOFError, OSError):
        process.join(timeout=5)
        report.failures.append(BatchFailure(model, f"{model}: export process died (exit code {process.exitcode})"))
        tally.finish(model)
        return True
    kind = message[0]
    if kind == "progress":
        report.cancelled = report.cancelled or not tally.update(model, message[1], message[2])
        return False
    process.join(timeout=30)
    if kind == "done":
        report.completed.append(model)
    else:
        report.failures.append(BatchFailure(model, message[1]))
    if not tally.finish(model):
        report.cancelled = True
    return True


def _stop(running: dict[Connection, tuple[str, Any]]) -> None:
    """Terminate and reap the workers still running (after a cancel or an interrupt)."""
    for conn, (_model, process) in list(running.items()):
        process.terminate()
        process.join(timeout=5)
        conn.close()
    running.clear()
