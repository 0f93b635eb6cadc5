"""``python -m locogear.study``: ``locogear study`` with every run (case x replica) a Dask task.

    python -m locogear.study --scheduler tcp://HOST:8786 --cases 8 --out study-out

takes the flags of ``locogear study`` (same names, defaults and checks) plus ``--scheduler``: the
address of a running Dask scheduler (``dask scheduler``; workers started with ``dask worker
tcp://HOST:8786 --nthreads 1``, each with this package installed). Without ``--scheduler`` it
starts a ``LocalCluster`` of ``--jobs`` single-threaded worker processes (default: the cores).

Every run of a case and replica is one task (``run_case(plan, i, r)``, with the seeds of replica
``r`` as ``locogear study`` derives them); the plan goes to the workers pickled as its TOML
settings and the results come back bit for bit, so the outputs (indicators.csv, ranking.csv, the
figures and report.md of replica 0; with more than one replica detection.csv and the ROC and
spread figures; written here by the library's own writers) are those of ``locogear study`` with
the same flags. The flags become settings in the library function the CLI uses too
(``StudyFlags``). ``--preset paper`` (two studies) is refused: run the two studies it stands for,
as the message says.

A run lost with its worker is rerun by the scheduler on another worker; a run whose task raised
is retried ``--retries`` times. After the study the scheduler's transition log tells which runs
ran more than once: they are printed and written to ``OUT/dask-attempts.csv`` (case, replica,
task key, attempts, times lost with a worker, the worker that ran it last).

Exit codes as the CLI: 2 for bad input (the message names the field), 1 for other failures.
"""

from __future__ import annotations

import argparse
import csv
import os
import sys
import time
from typing import Dict, List, Optional, Sequence, Tuple

import locogear

EXIT_BAD_INPUT = 2


# Replicas of every case of `locogear study --preset paper` (PAPER_REPLICAS in src/cli/study.rs).
PAPER_REPLICAS = 12


def parser() -> argparse.ArgumentParser:
    """The flags of ``locogear study`` (src/cli/study.rs) plus ``--scheduler`` and ``--retries``.
    A flag left out is None: the library's default (``StudyFlags``, the CLI's defaults)."""
    p = argparse.ArgumentParser(
        prog="python -m locogear.study",
        description="Crack-propagation study with every run (case x replica) a Dask task "
                    "(see `locogear study`; defaults as there).",
    )
    p.add_argument("--scenario", metavar="depth|width",
                   help="crack growth: depth (0 to --max-crack %% of the limit) or width "
                        "(default depth)")
    p.add_argument("--cases", metavar="N", type=int,
                   help="cases including the healthy case 0 (2 to 100; default 5)")
    p.add_argument("--max-crack", metavar="PCT", type=float,
                   help="depth scenario: largest depth in %% of the limit (default 80)")
    p.add_argument("--width-depth", metavar="PCT", type=float,
                   help="width scenario: the fixed depth in %% of the limit (default 50)")
    p.add_argument("--duration", metavar="S", type=float,
                   help="simulated time of every case [s], including the skipped transient "
                        "(default 3)")
    p.add_argument("--speed", metavar="KMH", type=float, help="constant speed [km/h] (default 100)")
    p.add_argument("--transient", metavar="S", type=float,
                   help="initial transient skipped before the analysis [s] (default 0.25)")
    # Flags of `locogear study` the Dask runner does not carry out (yet): accepted so that the
    # two command lines stay one, and refused with a clear error in `run`.
    p.add_argument("--system", metavar="FILE.ssp",
                   help="not available here: co-simulated studies of an SSP system run with "
                        "`locogear study --system`")
    p.add_argument("--keep-responses", action="store_true", default=None,
                   help="not available here: keeping each case's responses.csv runs with "
                        "`locogear study --keep-responses`")
    p.add_argument("--jobs", metavar="N", type=int,
                   help="workers of the LocalCluster (default: the cores); with --scheduler "
                        "only reported")
    p.add_argument("--solver", metavar="standalone|cosim",
                   help="model that runs the cases (default standalone)")
    p.add_argument("--seed", metavar="N", type=int,
                   help="seed of the class 6 irregularity shared by every case")
    p.add_argument("--replicas", metavar="R", type=int,
                   help="replicas per case, differing only in their irregularity and "
                        "sensor-noise seeds (default 8)")
    p.add_argument("--pfa", metavar="P", type=float,
                   help="false-alarm probability of the detection threshold (default 0.01)")
    p.add_argument("--chain", metavar="realistic|off", choices=["realistic", "off"],
                   help="measurement chain: realistic (accelerometer, DAQ, tachometer at their "
                        "documented defaults) or off (default realistic)")
    p.add_argument("--noise-density", metavar="X", type=float,
                   help="accelerometer noise density [(m/s^2)/sqrt(Hz)]; with --chain realistic")
    p.add_argument("--snr", metavar="DB", type=float,
                   help="accelerometer signal-to-noise ratio in its band [dB] instead of the "
                        "density")
    p.add_argument("--tacho-pulses", metavar="N", type=int,
                   help="tachometer pulses per motor-shaft revolution")
    p.add_argument("--speed-profile", metavar="constant|ramp|sine",
                   help="target speed profile (default constant)")
    p.add_argument("--speed-change", metavar="PCT", type=float,
                   help="speed change of the profile [%% of --speed] (default 2)")
    p.add_argument("--speed-period", metavar="S", type=float,
                   help="period of the sine profile [s] (default 8)")
    p.add_argument("--preset", metavar="paper", choices=["paper"],
                   help="not here: `locogear study --preset paper` runs two studies; the "
                        "message says the two commands it stands for")
    p.add_argument("--out", metavar="DIR", default="study-out", help="output folder")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", default=None,
                   help="address of a running Dask scheduler (default: start a LocalCluster)")
    p.add_argument("--retries", metavar="N", type=int, default=2,
                   help="reruns of a run whose task raised (a run lost with its worker is "
                        "rerun anyway, up to the scheduler's allowed-failures)")
    return p


# The settings flags: the keywords of `locogear.plan_study` (argparse's names).
FLAGS = ("scenario", "cases", "max_crack", "width_depth", "duration", "speed", "transient",
         "jobs", "solver", "seed", "replicas", "pfa", "chain", "noise_density", "snr",
         "tacho_pulses", "speed_profile", "speed_change", "speed_period")


def _preset_message(out: str) -> str:
    base = os.path.join(out, "")
    return ("--preset paper runs two studies; python -m locogear.study runs one: run "
            f"`--scenario depth --cases 9 --max-crack 80 --replicas {PAPER_REPLICAS} "
            f"--out {base}depth` and `--scenario width --cases 11 --width-depth 50 "
            f"--replicas {PAPER_REPLICAS} --out {base}width` (with your other flags)")


def _run_case(plan: "locogear.StudyPlan", index: int, replica: int) -> "locogear.CaseResult":
    """The task of one run (module level, so that workers import it by name)."""
    return locogear.run_case(plan, index, replica)


def _attempts(dask_scheduler, keys: Sequence[str]) -> Dict[str, Dict[str, int]]:
    """On the scheduler: per task key, how often it went to a worker (transitions into
    ``processing``), how often it was lost with one (``suspicious``), and the worker that holds
    its result."""
    wanted = set(keys)
    counts = {k: {"attempts": 0, "lost_with_worker": 0, "worker": ""} for k in keys}
    for entry in dask_scheduler.transition_log:
        key, finish = entry[0], entry[2]
        if key in wanted and finish == "processing":
            counts[key]["attempts"] += 1
    for k in keys:
        ts = dask_scheduler.tasks.get(k)
        if ts is not None:
            counts[k]["lost_with_worker"] = int(ts.suspicious)
            counts[k]["worker"] = " ".join(sorted(str(ws.name) for ws in ts.who_has or ()))
    return counts


def _worker_threads(client) -> int:
    info = client.scheduler_info()
    return sum(w.get("nthreads", 1) for w in info.get("workers", {}).values()) or 1


def run(args: argparse.Namespace, out=sys.stdout) -> int:
    """Runs the study of ``args``; returns the exit code."""
    try:
        from dask.distributed import Client, LocalCluster
        from dask.base import tokenize
    except ImportError:
        print("error: python -m locogear.study needs dask[distributed] "
              "(pip install 'dask[distributed]')", file=sys.stderr)
        return 1
    if args.preset is not None:
        print(f"error: {_preset_message(args.out)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for given, flag in ((args.system, "--system"), (args.keep_responses, "--keep-responses")):
        if given is not None:
            print(f"error: {flag} is not available in the Dask runner; run `locogear study "
                  f"{flag} ...` instead", file=sys.stderr)
            return EXIT_BAD_INPUT
    try:
        plan = locogear.plan_study(**{k: getattr(args, k) for k in FLAGS})
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT

    cluster = None
    if args.scheduler is None:
        workers = args.jobs or os.cpu_count() or 1
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, host="127.0.0.1")
        address = cluster.scheduler_address
    else:
        address = args.scheduler
    try:
        with Client(address) as client:
            start = time.perf_counter()
            token = tokenize(plan.config_toml)
            # Replica by replica, as `locogear study` orders its runs.
            runs = [(i, r) for r in range(plan.replicas) for i in range(len(plan))]
            keys = [f"locogear-case-{i}-r{r}-{token}" for i, r in runs]
            futures = [client.submit(_run_case, plan, i, r, key=k, retries=args.retries,
                                     pure=False)
                       for (i, r), k in zip(runs, keys)]
            try:
                results: List[locogear.CaseResult] = client.gather(futures)
            except ValueError as e:
                print(f"error: {e}", file=sys.stderr)
                return EXIT_BAD_INPUT
            wall_s = time.perf_counter() - start
            attempts = client.run_on_scheduler(_attempts, keys=keys)
            jobs = args.jobs if args.jobs is not None else _worker_threads(client)
    finally:
        if cluster is not None:
            cluster.close()

    study = locogear.collect_study(plan, results, wall_s, jobs=jobs)
    study.write(args.out)
    _write_attempts(os.path.join(args.out, "dask-attempts.csv"), runs, keys, attempts)
    out.write(study.summary(args.out))
    retried = [(i, r, attempts[k]) for (i, r), k in zip(runs, keys)
               if attempts[k]["attempts"] > 1]
    if retried:
        out.write("retried cases: " + ", ".join(
            f"{i} (replica {r}, {a['attempts']} attempts, lost with a worker "
            f"{a['lost_with_worker']} times)"
            for i, r, a in retried) + "\n")
    else:
        out.write("retried cases: none\n")
    out.write(f"runs on the Dask scheduler {address}; attempts in {args.out}/dask-attempts.csv\n")
    return 0


def _write_attempts(path: str, runs: Sequence[Tuple[int, int]], keys: Sequence[str],
                    attempts: Dict[str, Dict[str, int]]) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", "replica", "task", "attempts", "lost_with_worker", "worker"])
        for (i, r), k in zip(runs, keys):
            a = attempts[k]
            w.writerow([i, r, k, a["attempts"], a["lost_with_worker"], a["worker"]])


def main(argv: Optional[Sequence[str]] = None) -> int:
    args = parser().parse_args(argv)
    try:
        return run(args)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())
