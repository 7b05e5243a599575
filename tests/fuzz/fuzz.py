#!/usr/bin/python3
"""Mutation fuzzer of the project's inputs (tests/fuzz/README.md).

Every case mutates one seed input once (a deleted key, a wrong type, NaN or
Inf, an extreme value, a truncated file, a duplicated key), runs the programs
that read it in a folder of its own, and asserts for each run: exit status 0, 1
or 2; no signal; no hang (killed with its process group after the timeout, run
again with three times the timeout before it counts); a message on stderr or
stdout when the status is not 0.

Usage: fuzz [--short | --long] [--seed S] [--case ID ...] [--regressions FILE]
            [--scenes N] [--dicts N] [--args N] [--jobs N] [--timeout S]
            [--work DIR] [--keep] [--report FILE]
"""
import argparse
import collections
import json
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import inputs  # noqa: E402
import mutations as mu  # noqa: E402

OPENFOAM = {"caseToScene", "placeParticles", "resolvedDemFoam", "blockMesh"}
MODES = {"short": (220, 40, 40), "long": (10000, 1000, 1000)}


class Case:
    """One mutated input and the programs to run on it"""

    def __init__(self, ident, kind, seed, mutation, programs, relpath=None):
        self.ident, self.kind, self.seed = ident, kind, seed
        self.mutation, self.programs, self.relpath = mutation, programs, relpath

    def title(self):
        return "%s: %s" % (self.seed, mu.describe(self.mutation))


def make_case(seeds, seed, ident):
    """The case of an id ("scene:17", "dict:3", "args:5") under a seed: the same
    input, mutation and programs on every machine"""
    kind, _, index = ident.partition(":")
    rng = random.Random("%s/%s" % (seed, ident))
    if kind == "scene":
        name = rng.choice(inputs.SCENE_NAMES)
        text = seeds.scene_text(name)
        mutation = mu.random_json_mutation(rng, mu.parse_json(text), text)
        return Case(ident, kind, name, mutation, [rng.choice(seeds.scene_programs(name))])
    if kind == "dict":
        name = rng.choice(inputs.CASE_INPUTS)
        case, _, rel = name.partition(":")
        with open(os.path.join(inputs.REPO, inputs.CASES[case][0], rel)) as f:
            text = f.read()
        mutation = mu.random_foam_mutation(rng, text, inputs.FOAM_OPTIONAL_KEYS[rel])
        programs = [p for p in inputs.CASE_PROGRAMS[rel]
                    if p != "resolvedDemFoam" or inputs.has_solver(case)]
        return Case(ident, kind, name, mutation, programs, rel)
    if kind == "args":
        name = rng.choice(sorted(inputs.COLLOID_FORCES))
        mutation = mu.random_argv_mutation(rng, inputs.COLLOID_FORCES[name],
                                           inputs.COLLOID_OPTIONS)
        return Case(ident, kind, name, mutation, ["colloidForces"])
    raise ValueError("a case id is scene:N, dict:N or args:N, not '%s'" % ident)


def regression_case(entry):
    """A case of regressions.json: an exact input, mutation and program"""
    kind = entry["input"].partition(":")[0]
    seed = entry["input"].partition(":")[2]
    rel = seed.partition(":")[2] if kind == "dict" else None
    return Case(entry["name"], kind, seed, entry["mutation"], [entry["program"]], rel)


# ---- running --------------------------------------------------------------------------

def limit_child():
    """No core files; an address-space limit so that a run never takes the machine"""
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    limit = min(8 << 30, machine_memory()//2)
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def machine_memory():
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal:"):
                return int(line.split()[1])*1024
    return 8 << 30


class Run:
    """One program run of a case and what came of it"""

    def __init__(self, program, cmd, cwd):
        self.program, self.cmd, self.cwd = program, cmd, cwd
        self.rc, self.output, self.hang, self.seconds = None, "", False, 0.0

    def problem(self):
        """What is wrong with the run, or None"""
        if self.hang:
            return "hang"
        if self.rc < 0:
            try:
                return "signal %d (%s)" % (-self.rc, signal.Signals(-self.rc).name)
            except ValueError:
                return "signal %d" % -self.rc
        if self.rc not in (0, 1, 2):
            return "exit %d" % self.rc
        if self.rc != 0 and not has_message(self.program, self.output):
            return "silent exit %d" % self.rc
        return None

    def message(self):
        """What went wrong, in one line (for the failure's text and its grouping):
        OpenFOAM's FatalError, the exception's what(), the function a signal
        stopped in, or the last line"""
        text = self.output
        fatal = re.search(r"--> FOAM FATAL[^\n]*\n\s*(.+)", text)
        if fatal:
            return "FOAM FATAL: " + fatal.group(1).strip()
        what = re.search(r"what\(\):\s*(.+)", text)
        if what:
            return what.group(1).strip()
        frames = re.findall(r"^#\d+\s+(.+?) (?:at|in) ", text, re.M)
        handler = [i for i, f in enumerate(frames) if "sigHandler" in f or "abort" in f]
        for f in frames[handler[0] + 1 if handler else 0:]:
            if not f.startswith("?"):
                return "stopped in " + f
        lines = [l.strip() for l in text.splitlines() if l.strip()]
        return lines[-1] if lines else ""


def has_message(program, output):
    if program in OPENFOAM:
        return re.search(r"FATAL|[Ee]rror", output) is not None
    return output.strip() != ""


def execute(run, timeout, env):
    """Run with the timeout; on a timeout once more with three times it"""
    for limit in (timeout, 3*timeout):
        out_path = os.path.join(run.cwd, "log.%s" % run.program)
        start = time.time()
        with open(out_path, "wb") as out:
            p = subprocess.Popen(run.cmd, cwd=run.cwd, stdout=out, stderr=subprocess.STDOUT,
                                 stdin=subprocess.DEVNULL, env=dict(env, PWD=run.cwd),
                                 start_new_session=True,
                                 preexec_fn=limit_child)
            try:
                run.rc = p.wait(timeout=limit)
                run.hang = False
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
                run.hang = True
        run.seconds = time.time() - start
        with open(out_path, "rb") as f:
            f.seek(max(0, os.path.getsize(out_path) - 6000))
            run.output = f.read().decode("utf-8", "replace")
        if not run.hang:
            return run
    return run


def write_scene(text, mutation, path):
    """The mutated scene, its outputs kept in its folder and its run short"""
    root = mu.parse_json(text)
    inputs.set_output_directory(root)
    mutated = mu.apply_json(root, mu.dump_json(root), mutation)
    try:
        root = mu.parse_json(mutated)
    except ValueError:
        root = None
    if root is not None:
        inputs.cap_scene(root)
        mutated = mu.dump_json(root)
    with open(path, "w") as f:
        f.write(mutated)


def cap_case_scene(path):
    """caseToScene's scene, made short and kept inside the case as lbmDem reads it"""
    with open(path) as f:
        root = mu.parse_json(f.read())
    inputs.set_output_directory(root)
    inputs.cap_scene(root)
    with open(path, "w") as f:
        f.write(mu.dump_json(root))


def prepare_dict_case(seeds, case, folder):
    base, _, rel = case.seed.partition(":")
    shutil.copytree(seeds.case_template(base), folder)
    path = os.path.join(folder, rel)
    with open(path) as f:
        text = f.read()
    text = mu.apply_foam(text, case.mutation)
    if rel == "system/controlDict":
        text = inputs.cap_control(text)
    with open(path, "w") as f:
        f.write(text)


def run_case(seeds, case, folder, timeout, env):
    """The runs of a case, in its own folder"""
    os.makedirs(folder, exist_ok=True)
    runs = []
    if case.kind == "scene":
        write_scene(seeds.scene_text(case.seed), case.mutation,
                    os.path.join(folder, "scene.json"))
        program = case.programs[0]
        runs.append(execute(Run(program, [program, "scene.json"], folder), timeout, env))
    elif case.kind == "args":
        argv = inputs.cap_argv(mu.apply_argv(inputs.COLLOID_FORCES[case.seed], case.mutation))
        runs.append(execute(Run("colloidForces", ["colloidForces"] + argv, folder),
                            timeout, env))
    else:
        shutil.rmtree(folder)
        prepare_dict_case(seeds, case, folder)
        for program in case.programs:
            if program == "lbmDem":
                scene = os.path.join(folder, "scene.json")
                if not (runs and runs[-1].program == "caseToScene" and runs[-1].rc == 0
                        and os.path.exists(scene)):
                    continue
                cap_case_scene(scene)
                run = Run(program, [program, "scene.json"], folder)
            else:
                run = Run(program, [program, "-case", "."], folder)
            runs.append(execute(run, timeout*(3 if program in OPENFOAM else 1), env))
    return runs


# ---- reports --------------------------------------------------------------------------

def rerun_command(seed, case):
    return "tests/fuzz/fuzz --seed %s --case %s --keep" % (seed, case.ident)


def failure_text(seed, case, run, problem, folder, regression=False):
    lines = ["FAILED %s (%s) %s: %s" % (case.ident, run.program, case.title(), problem)]
    tail = run.output.strip().splitlines()[-4:]
    if run.message() and run.message() not in [l.strip() for l in tail]:
        tail = [run.message(), "..."] + tail
    lines += ["    | " + l for l in tail]
    if regression:
        lines.append("    rerun: tests/fuzz/fuzz --regressions tests/fuzz/regressions.json "
                     "--case %s --keep" % case.ident)
    else:
        lines.append("    rerun: " + rerun_command(seed, case))
    lines.append("    in %s: %s" % (folder, " ".join(run.cmd)))
    return "\n".join(lines)


def summary_table(runs):
    """Markdown: per program the runs and what came of them"""
    rows = collections.OrderedDict()
    for r in sorted(runs, key=lambda r: r.program):
        row = rows.setdefault(r.program, collections.Counter())
        row["runs"] += 1
        problem = r.problem()
        if r.hang:
            row["hangs"] += 1
        elif r.rc < 0:
            row["signals"] += 1
        elif r.rc in (0, 1, 2):
            row["exit %d" % r.rc] += 1
            if problem:
                row["silent"] += 1
        else:
            row["other exit"] += 1
    cols = ["runs", "exit 0", "exit 1", "exit 2", "other exit", "signals", "hangs", "silent"]
    total = collections.Counter()
    out = ["| program | " + " | ".join(cols) + " |", "| --- |" + " ---: |"*len(cols)]
    for program, row in rows.items():
        total.update(row)
        out.append("| %s | " % program + " | ".join(str(row[c]) for c in cols) + " |")
    out.append("| all | " + " | ".join(str(total[c]) for c in cols) + " |")
    return "\n".join(out)


def group_key(case, run, problem):
    """Failures that are one bug: program, outcome, mutation kind and key, message"""
    m = case.mutation
    path = re.sub(r"\.\d+(?=\.|$)", ".*", m.get("path", ""))
    value = m.get("value", "")
    value_class = "nonfinite" if value in mu.NON_FINITE else \
        "extreme" if value in mu.EXTREME else "type" if value else ""
    message = re.sub(r"[-+]?\d[\d.e+-]*", "#", re.sub(r"/\S+", "<path>", run.message()))[:100]
    return (run.program, problem.split(" (")[0], m["op"], case.seed.split(":")[-1], path,
            value_class, message)


# ---- main -----------------------------------------------------------------------------

def parse_arguments():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--short", action="store_true", help="the pass of ./Alltest (default)")
    mode.add_argument("--long", action="store_true",
                      help="10^4 scenes, 10^3 case dictionaries, 10^3 command lines")
    p.add_argument("--seed", default="1", help="the seed of every case (default 1)")
    p.add_argument("--case", action="append", default=[],
                   help="run only this case (scene:N, dict:N, args:N, or a regression's "
                        "name with --regressions)")
    p.add_argument("--regressions", metavar="FILE",
                   help="run the exact mutations of FILE and check their status and message")
    p.add_argument("--scenes", type=int, help="scene cases")
    p.add_argument("--dicts", type=int, help="case-dictionary cases")
    p.add_argument("--args", type=int, help="colloidForces command-line cases")
    p.add_argument("--jobs", type=int, default=1, help="cases run at once (default 1)")
    p.add_argument("--timeout", type=float, default=5.0,
                   help="seconds per run, three times for the OpenFOAM tools (default 5)")
    p.add_argument("--work", help="where the run's own work folder is made (default: the "
                                  "temp folder)")
    p.add_argument("--keep", action="store_true", help="keep the work folder")
    p.add_argument("--report", metavar="FILE", help="write the summary and failures as JSON")
    return p.parse_args()


def environment():
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = "1"
    env.pop("FOAM_ABORT", None)
    return env


def check_regression(entry, run):
    """What is wrong with a regression case's run, or None"""
    problem = run.problem()
    if problem:
        return problem
    if run.rc not in entry["exit"]:
        return "exit %d, expected %s" % (run.rc, " or ".join(map(str, entry["exit"])))
    if not any(m.lower() in run.output.lower() for m in entry["message"]):
        return "the message names none of %s" % ", ".join(entry["message"])
    return None


def main():
    args = parse_arguments()
    if args.work:
        os.makedirs(args.work, exist_ok=True)
    work = tempfile.mkdtemp(prefix="fuzz-", dir=args.work)
    seeds = inputs.Seeds(work)
    env = environment()
    regressions = {}
    if args.regressions:
        with open(args.regressions) as f:
            regressions = {e["name"]: e for e in json.load(f)["cases"]}
        names = args.case or list(regressions)
        cases = [regression_case(regressions[n]) for n in names]
    elif args.case:
        cases = [make_case(seeds, args.seed, c) for c in args.case]
    else:
        counts = MODES["long" if args.long else "short"]
        counts = [c if n is None else n for c, n in zip(counts, (args.scenes, args.dicts,
                                                                 args.args))]
        cases = [make_case(seeds, args.seed, "%s:%d" % (kind, i))
                 for kind, n in zip(("scene", "dict", "args"), counts) for i in range(n)]

    start = time.time()
    failures, groups, all_runs = [], collections.OrderedDict(), []

    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(True))

    def one(case):
        if stop:
            return case, None, None
        folder = os.path.join(work, "cases", case.ident.replace(":", "-"))
        try:
            return case, folder, run_case(seeds, case, folder, args.timeout, env)
        except Exception as e:  # the fuzzer's own error: reported, the others go on
            return case, folder, e

    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        done = 0
        for case, folder, runs in pool.map(one, cases):
            if folder is None:
                continue
            done += 1
            if isinstance(runs, Exception):
                text = "FAILED %s %s: the fuzzer's error %r" % (case.ident, case.title(), runs)
                failures.append(text)
                print(text, flush=True)
                continue
            all_runs.extend(runs)
            failed = False
            for run in runs:
                problem = check_regression(regressions[case.ident], run) if regressions \
                    else run.problem()
                if problem:
                    failed = True
                    text = failure_text(args.seed, case, run, problem, folder,
                                        bool(regressions))
                    failures.append(text)
                    groups.setdefault(group_key(case, run, problem), []).append(text)
                    print(text, flush=True)
                elif regressions:
                    print("passed %s (%s, exit %d)" % (case.ident, run.program, run.rc),
                          flush=True)
            if not (args.keep or failed):
                shutil.rmtree(folder, ignore_errors=True)
            if done % 500 == 0:
                print("%d of %d cases, %d failures, %.0f s" % (done, len(cases),
                                                             len(failures), time.time() - start),
                      flush=True)

    seconds = time.time() - start
    print("\n%s (seed %s, %d cases%s, %.0f s)\n" % (
        "regressions" if regressions else "fuzz", args.seed, done,
        " of %d: stopped by SIGTERM" % len(cases) if stop else "", seconds))
    print(summary_table(all_runs))
    if groups:
        print("\n%d distinct failures (one example each):" % len(groups))
        for texts in groups.values():
            print("%s\n    (%d like it)" % (texts[0], len(texts)))
    if args.report:
        with open(args.report, "w") as f:
            json.dump({"seed": args.seed, "cases": done, "seconds": seconds,
                       "table": summary_table(all_runs),
                       "distinct": [t[0] for t in groups.values()],
                       "failures": failures}, f, indent=1)
    if failures or args.keep:
        print("\nwork folder: %s" % work)
    else:
        shutil.rmtree(work, ignore_errors=True)
    print("%d failures" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
