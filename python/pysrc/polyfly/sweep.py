"""``python -m polyfly.sweep``: the runs of ``polyfly bench`` as Ray tasks.

::

    python -m polyfly.sweep SCENE... [--trials T] [--model M]... [--ablation KEY=V,...]...
        [--table 1|2|3] [--max-iter K] [--address ADDR] [--num-cpus N]
        [--summary FILE] [--markdown]

Every scene × model × variant × trial of ``polyfly bench`` with the same flags is one
Ray task (the same seeds and variants: the runs are listed and planned by the same
Rust code, ``polyfly::benchmark``). Stdout gets the same JSON lines as
``polyfly bench --json``, one per run in the CLI's order; stderr the CLI's progress
lines, then the table of ``polyfly bench`` (Table I with ``--table 1``) and its
summaries, which ``--summary FILE`` also writes to FILE. The exit code is the CLI's:
0 every run solved, 3 some stopped, 1 a run could not start, 4 an invalid scene or
value, 2 a usage error.

Ray runs locally (``ray.init()``, all cores unless ``--num-cpus``) unless
``--address`` names a cluster (``auto``, or ``HOST:PORT`` of its head; see
docs/python.md). The scene files are read once here and their text is sent to the
tasks, so the cluster's nodes need polyfly installed but not the files.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from typing import Any, List, Optional, Sequence, Tuple

from . import _native

#: The flags of ``polyfly bench`` that decide the runs, in the order the native
#: calls take them: scenes as (path, text), models, table, ablations, trials, max_iter.
Spec = Tuple[List[Tuple[str, Optional[str]]], List[str], Optional[int], List[str], int, int]


def make_spec(
    scenes: Sequence[str],
    trials: int = 1,
    models: Sequence[str] = (),
    ablations: Sequence[str] = (),
    table: Optional[int] = None,
    max_iter: int = 1000,
) -> Spec:
    """The benchmark of these flags, with each scene file's text read once (an
    unreadable file is left to the Rust loader, which names it in its error)."""
    files: List[Tuple[str, Optional[str]]] = []
    for path in scenes:
        try:
            with open(path, encoding="utf-8") as f:
                files.append((path, f.read()))
        except OSError:
            files.append((path, None))
    return (files, list(models), table, list(ablations), trials, max_iter)


def run_count(spec: Spec) -> int:
    """The number of runs (checks the flags and the scenes first).

    :raises polyfly.SceneError: an invalid scene.
    :raises polyfly.OptionError: a value out of range or contradicting flags.
    """
    return _native.bench_run_count(*spec)


def plan_one(spec: Spec, index: int) -> Tuple[str, Any, Any]:
    """Plans run ``index`` of the benchmark: ``("ok", record, progress_line)``, or
    ``("error", exception class name, message)`` for an error that stops the
    benchmark (handed back as values, so that no exception class has to be pickled)."""
    try:
        record, progress = _native.bench_run(*spec, index)
        return ("ok", record, progress)
    except _native.PolyflyError as e:
        return ("error", type(e).__name__, str(e))


def report(spec: Spec, records: Sequence[str], markdown: bool = False) -> dict:
    """The table, its summaries, the failed-run lines and the exit code of the
    records of a finished benchmark (as ``polyfly bench`` prints them)."""
    return _native.bench_report(*spec, list(records), markdown=markdown)


def json_line(record: str) -> Optional[str]:
    """The ``polyfly bench --json`` line of a run record (None for a planner error)."""
    return _native.bench_json_line(record)


def _count(text: str) -> int:
    """A non-negative integer flag value (0 is left to the Rust checks, which name
    the flag as the CLI does)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"{text!r} is negative")
    return value


def _positive(text: str) -> int:
    """A positive integer flag value."""
    value = _count(text)
    if value == 0:
        raise argparse.ArgumentTypeError("must be at least 1")
    return value


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m polyfly.sweep",
        description="Plan every scene × model × variant × trial of `polyfly bench` as "
        "Ray tasks; print its --json lines, then its table.",
    )
    p.add_argument("scenes", nargs="+", metavar="SCENE", help="scene files")
    p.add_argument("--trials", type=_count, default=1, metavar="T",
                   help="trials per scene and model (trial 0 unperturbed, trial k seed k)")
    p.add_argument("--model", action="append", default=[], metavar="M",
                   choices=["polyfly", "single", "agnostic"],
                   help="robot model (repeatable; default polyfly)")
    p.add_argument("--ablation", action="append", default=[], metavar="KEY=V1,V2,...",
                   help="vary one setting over the values (repeatable), as polyfly bench")
    p.add_argument("--table", type=int, choices=[1, 2, 3], metavar="N",
                   help="a table of the paper (1: models polyfly, single, agnostic)")
    p.add_argument("--max-iter", type=_count, default=1000, metavar="K",
                   help="iteration limit of each run")
    p.add_argument("--address", metavar="ADDR",
                   help="Ray cluster to join (auto, or HOST:PORT); default: a local Ray")
    p.add_argument("--num-cpus", type=_positive, metavar="N",
                   help="CPUs of the local Ray instance (default: all)")
    p.add_argument("--summary", metavar="FILE", help="also write the table to FILE")
    p.add_argument("--markdown", action="store_true", help="the table as Markdown")
    return p


def _start_ray(address: Optional[str], num_cpus: Optional[int]) -> Any:
    """Connects to the cluster at ``address``, or starts a local Ray instance."""
    import logging

    # No usage report from Ray's processes to its makers (Ray sends one by default);
    # RAY_USAGE_STATS_ENABLED=1 in the environment turns it back on.
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    import ray

    if address:
        ray.init(address=address, logging_level=logging.WARNING, log_to_driver=True)
    else:
        # Ray runs its workers at nice 15 by default; the plans then lose the CPU to
        # every other process of the machine, which the CLI does not. A local sweep
        # runs them at the CLI's priority (0) unless RAY_worker_niceness says otherwise.
        os.environ.setdefault("RAY_worker_niceness", "0")
        ray.init(
            num_cpus=num_cpus,
            include_dashboard=False,
            logging_level=logging.WARNING,
            log_to_driver=True,
        )
    return ray


def sweep(
    spec: Spec,
    address: Optional[str] = None,
    num_cpus: Optional[int] = None,
    out=None,
    err=None,
) -> Tuple[List[str], dict]:
    """Runs every run of ``spec`` as a Ray task. Writes each run's JSON line to ``out``
    (stdout) in the CLI's order as the runs end, and the progress lines to ``err``
    (stderr). Returns the records (for :func:`report`) and the report, with
    ``timing``: the seconds to start Ray, to run the tasks and to stop Ray.

    :raises polyfly.SceneError: an invalid scene, or one without an initial guess.
    :raises polyfly.OptionError: a value out of range or contradicting flags.
    """
    import polyfly

    out = out or sys.stdout
    err = err or sys.stderr
    total = run_count(spec)
    started = time.perf_counter()
    ray = _start_ray(address, num_cpus)
    ray_ready = time.perf_counter()
    try:
        task = ray.remote(num_cpus=1)(plan_one)
        spec_ref = ray.put(spec)
        pending = [task.remote(spec_ref, i) for i in range(total)]
        records: List[str] = []
        for done, ref in enumerate(pending):
            kind, first, second = ray.get(ref)
            if kind == "error":
                for later in pending[done + 1:]:
                    ray.cancel(later)
                raise getattr(polyfly, first, polyfly.PolyflyError)(second)
            records.append(first)
            line = json_line(first)
            if line is not None:
                print(line, file=out, flush=True)
            print(f"[{done + 1}/{total}] {second}", file=err, flush=True)
        runs_done = time.perf_counter()
    finally:
        ray.shutdown()
    result = report(spec, records)
    result["timing"] = {
        "ray_start_s": ray_ready - started,
        "runs_s": runs_done - ray_ready,
        "ray_stop_s": time.perf_counter() - runs_done,
    }
    return records, result


def main(argv: Optional[Sequence[str]] = None) -> int:
    """The command line; returns the exit code."""
    import polyfly

    args = _parser().parse_args(argv)
    spec = make_spec(
        args.scenes,
        trials=args.trials,
        models=args.model,
        ablations=args.ablation,
        table=args.table,
        max_iter=args.max_iter,
    )
    start = time.perf_counter()
    try:
        records, result = sweep(spec, address=args.address, num_cpus=args.num_cpus)
    except polyfly.UsageError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except (polyfly.SceneError, polyfly.OptionError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 4
    except polyfly.PolyflyError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    wall = time.perf_counter() - start
    table = "\n".join(result["report"])
    print(table, file=sys.stderr)
    for line in result["failed"]:
        print(line, file=sys.stderr)
    timing = result["timing"]
    runs = max(len(records), 1)
    print(
        f"sweep: {len(records)} runs in {wall:.2f} s wall time ({wall / runs:.3f} s per run); "
        f"Ray start {timing['ray_start_s']:.2f} s, runs {timing['runs_s']:.2f} s "
        f"({timing['runs_s'] / runs:.3f} s per run), Ray stop {timing['ray_stop_s']:.2f} s",
        file=sys.stderr,
    )
    if args.summary:
        with open(args.summary, "w", encoding="utf-8") as f:
            f.write(table + "\n")
    return int(result["exit_code"])


if __name__ == "__main__":
    sys.exit(main())
