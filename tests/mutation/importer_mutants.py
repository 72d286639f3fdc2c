#!/usr/bin/env python3
"""Hostile input to the importers (docs/robustness.md, "Mutants"): deterministic mutants of valid files of
every input format go through `pvtc encode` and `pvtc import --list`, and no run may end by a signal, run
past a time limit, grow past a memory bound, exit other than 0, 4 or 64, or leave anything behind.

The valid files are the project's own: io/pvtc_io_samples (written by libnetcdf, libhdf5, OpenVDB and GDCM
themselves) and fuzz/pvtc_fuzz_seeds (NRRD, NIfTI, containers). Each mutant is one of: bit flips (1 to 8
bits), a truncation, or a 16-byte splice (16 bytes of the file copied over another place, or 16 random
bytes), chosen by a generator seeded with the format, the seed file and the mutant's number, so a run is
the same everywhere and a finding replays with --only.

  importer_mutants.py --pvtc build/cli/pvtc --samples build/io/pvtc_io_samples \\
      --seeds build/fuzz/pvtc_fuzz_seeds [--mutants 240] [--jobs 2] [--time-limit 20] [--report out.json]

Exits 0 when every run kept the rules, 1 when one did not (each such mutant is kept under WORK/findings/
with the command that replays it), 64 on bad usage.
"""

import argparse
import json
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

# The input formats, each with its valid seeds (relative to the folder the writers fill) and the options
# `pvtc encode` needs for them. A series (a folder) has one of its files mutated.
FORMATS = {
    "dicom": {"seeds": ["frames.dcm", "heart/im0.dcm", "heart"], "list": True},
    "vdb": {"seeds": ["smoke/smoke_1.vdb", "smoke"], "list": True},
    "hdf5": {"seeds": ["fields.h5", "ocean4.nc"], "list": True},
    "netcdf": {"seeds": ["ocean.nc"], "list": True},
    "nrrd": {"seeds": ["seeds/nrrd/attached-gzip.nrrd", "detached/steps.nhdr", "seeds/nrrd/float.nrrd",
                       "seeds/nrrd/four-d.nrrd"], "list": False},
    "nifti": {"seeds": ["seeds/nifti/u8.nii", "seeds/nifti/u8.nii.gz", "seeds/nifti/i16-4d-be.nii",
                        ], "list": False},
    "container": {"seeds": ["seeds/container/pvtc-lzo.pvtc", "seeds/container/epvtc-lzo.pvtc",
                            "seeds/container/raw.pvtc"], "list": False},
}
ALLOWED_EXITS = {0, 4, 64}  # success, bad file, bad usage (cli/exit_status.h)
ADDRESS_SPACE_CAP = 8 << 30  # a guard for the machine, far above any bound below


def mutate(data: bytes, rng: random.Random) -> tuple[bytes, str]:
    b = bytearray(data)
    kind = rng.choice(["flip", "flip", "truncate", "splice", "splice"])
    if kind == "flip" or len(b) < 40:
        n = rng.randint(1, 8)
        where = sorted(rng.randrange(len(b)) for _ in range(n))
        for pos in where:
            b[pos] ^= 1 << rng.randrange(8)
        return bytes(b), f"flip {n} bit(s) at {where}"
    if kind == "truncate":
        keep = rng.randrange(len(b))
        return bytes(b[:keep]), f"truncate to {keep} of {len(b)} bytes"
    dst = rng.randrange(len(b) - 16)
    if rng.random() < 0.5:
        src = rng.randrange(len(b) - 16)
        b[dst:dst + 16] = data[src:src + 16]
        return bytes(b), f"splice 16 bytes from {src} to {dst}"
    b[dst:dst + 16] = bytes(rng.randrange(256) for _ in range(16))
    return bytes(b), f"16 random bytes at {dst}"


def run(cmd: list[str], cwd: Path, limit: float) -> dict:
    """Runs cmd in its own process group with TMPDIR inside cwd; returns exit, signal, seconds, peak RSS
    (the process and any child it waited for), and whether the time limit killed it."""
    tmp = cwd / "tmp"
    tmp.mkdir()
    env = dict(os.environ, TMPDIR=str(tmp), DISPLAY="", WAYLAND_DISPLAY="")

    def cap():
        # The soft limit only: pvtc's isolated parsers set their own below it (util/isolated.h).
        resource.setrlimit(resource.RLIMIT_AS, (ADDRESS_SPACE_CAP, resource.RLIM_INFINITY))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))

    start = time.monotonic()
    proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            preexec_fn=cap, start_new_session=True)
    killed = threading.Event()

    def kill():
        killed.set()
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass

    timer = threading.Timer(limit, kill)
    timer.start()
    err = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    timer.cancel()
    proc.returncode = 0  # reaped by wait4 above
    proc.stderr.close()
    seconds = time.monotonic() - start
    out = {"seconds": round(seconds, 3), "rss_kb": usage.ru_maxrss, "hang": killed.is_set(),
           "stderr": err.decode(errors="replace")[-400:]}
    if os.WIFSIGNALED(status):
        out["signal"] = signal.Signals(os.WTERMSIG(status)).name
    else:
        out["exit"] = os.WEXITSTATUS(status)
    # Nothing left behind: the temporary folder empty, the output there only after success.
    leftovers = [str(p.relative_to(cwd)) for p in tmp.rglob("*")]
    shutil.rmtree(tmp)
    produced = [p.name for p in cwd.iterdir() if p.name not in ("input", "tmp")]
    if out.get("exit") != 0:
        leftovers += produced
    out["leftovers"] = leftovers
    return out


def commands(pvtc: str, fmt: str, input_name: str) -> dict[str, list[str]]:
    cmds = {"encode": [pvtc, "encode", input_name, "-f", "pvtc", "--quality", "fast", "-o", "out.pvtc"]}
    if FORMATS[fmt]["list"]:
        cmds["list"] = [pvtc, "import", "--list", input_name]
    return cmds


def stage_input(seed_path: Path, target: Path, rng: random.Random | None) -> tuple[str, str]:
    """Copies the seed (a file with its companions, or a series folder) into target/input, with one file
    replaced by a mutant drawn from `rng` (none: the valid seed); returns the input's name for the command
    line and what was mutated."""
    dest = target / "input"
    if seed_path.is_dir():
        shutil.copytree(seed_path, dest)
        if rng is None:
            return "input", "valid"
        files = sorted(p for p in dest.iterdir() if p.is_file())
        victim = files[rng.randrange(len(files))]
        mutant, how = mutate(victim.read_bytes(), rng)
        victim.write_bytes(mutant)
        return "input", f"{victim.name}: {how}"
    dest.mkdir()
    for companion in seed_path.parent.iterdir():  # detached NRRD data, the .img of a NIfTI pair
        if companion.is_file() and companion.stem == seed_path.stem:
            shutil.copy(companion, dest / companion.name)
    if rng is None:
        return f"input/{seed_path.name}", "valid"
    mutant, how = mutate(seed_path.read_bytes(), rng)
    (dest / seed_path.name).write_bytes(mutant)
    return f"input/{seed_path.name}", how


EXTENSIONS = {"dicom": ".dcm", "vdb": ".vdb", "hdf5": ".h5", "netcdf": ".nc"}


def replay_findings(args) -> int:
    """The inputs the fuzz targets found inside the libraries (docs/fuzzing.md): each through encode (refused
    with exit 4) and import --list (exit 0 or 4), within the time limit and the memory bound, leaving
    nothing."""
    pvtc = str(Path(args.pvtc).resolve())
    work = Path(tempfile.mkdtemp(prefix="pvtc-findings."))
    failures = []
    rows = []
    for f in sorted(Path(args.findings).iterdir()):
        fmt = f.name.split("-")[0]
        if fmt not in EXTENSIONS:
            continue
        for name, cmd in (("encode", [pvtc, "encode", "in" + EXTENSIONS[fmt], "-o", "out.pvtc"]),
                          ("list", [pvtc, "import", "--list", "in" + EXTENSIONS[fmt]])):
            cwd = work / f"{f.name}-{name}"
            cwd.mkdir()
            shutil.copy(f, cwd / ("in" + EXTENSIONS[fmt]))
            r = run(cmd, cwd, args.time_limit)
            mib = r["rss_kb"] // 1024
            rows.append(f"{f.name} {name}: exit {r.get('exit', r.get('signal'))}, {r['seconds']} s, {mib} MiB")
            problems = []
            # A listing reads the metadata only, which may be whole (vdb-crash's grids are): 0 or 4.
            if r["hang"] or r.get("exit") not in ((4,) if name == "encode" else (0, 4)):
                problems.append("ran past the limit" if r["hang"] else f"ended {r.get('exit', r.get('signal'))}")
            if mib > args.findings_memory_mib:
                problems.append(f"peak {mib} MiB")
            leftovers = [x for x in r["leftovers"] if x != "in" + EXTENSIONS[fmt]]
            if leftovers:
                problems.append(f"left {leftovers}")
            if problems:
                failures.append(f"{f.name} {name}: {'; '.join(problems)}: {r['stderr'].strip()}")
    print("\n".join(rows))
    for line in failures:
        print("FINDING " + line)
    shutil.rmtree(work)
    return 1 if failures or not rows else 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pvtc", required=True)
    ap.add_argument("--samples", required=True, help="io/pvtc_io_samples")
    ap.add_argument("--seeds", required=True, help="fuzz/pvtc_fuzz_seeds")
    ap.add_argument("--mutants", type=int, default=240,
                    help="mutants per format, shared among its seed files (default 240)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--time-limit", type=float, default=20.0, help="seconds one run may take (default 20)")
    ap.add_argument("--memory-factor", type=float, default=20.0,
                    help="peak RSS bound as a multiple of the valid seed's run (default 20)")
    ap.add_argument("--formats", default=",".join(FORMATS), help="comma-separated subset")
    ap.add_argument("--only", help="FORMAT:SEED:N, replay one mutant")
    ap.add_argument("--work", help="working folder (default: a new temporary one, removed on success)")
    ap.add_argument("--report", help="write the counts and findings as JSON")
    ap.add_argument("--findings", help="instead: replay every file of this folder (fuzz/library-findings/, named "
                                       "FORMAT-...), each of which pvtc encode must refuse with exit 4")
    ap.add_argument("--findings-memory-mib", type=int, default=512,
                    help="with --findings: the peak RSS a refusal may take (default 512)")
    args = ap.parse_args()
    if args.findings:
        return replay_findings(args)
    formats = args.formats.split(",")
    args.pvtc, args.samples, args.seeds = (str(Path(p).resolve()) for p in (args.pvtc, args.samples, args.seeds))
    if any(f not in FORMATS for f in formats) or args.mutants < 1 or args.jobs < 1:
        ap.error(f"--formats takes {', '.join(FORMATS)}; --mutants and --jobs at least 1")

    work = Path(args.work or tempfile.mkdtemp(prefix="pvtc-mutants."))
    work.mkdir(parents=True, exist_ok=True)
    files = work / "files"
    files.mkdir(exist_ok=True)
    subprocess.run([args.samples, str(files)], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([args.seeds, str(files / "seeds")], check=True, stdout=subprocess.DEVNULL)
    # A detached NRRD header (the seeds' own name a data file they do not carry): 8x8x8 x 3 steps of uint16.
    (files / "detached").mkdir(exist_ok=True)
    (files / "detached" / "steps.nhdr").write_text(
        "NRRD0004\ntype: uint16\ndimension: 4\nsizes: 8 8 8 3\nencoding: raw\nendian: little\n"
        "spacings: 1 1 2 NaN\ndata file: steps.raw\n")
    (files / "detached" / "steps.raw").write_bytes(bytes((i * 37) & 0xFF for i in range(8 * 8 * 8 * 3 * 2)))

    jobs = []  # (format, seed, index)
    for fmt in formats:
        seeds = FORMATS[fmt]["seeds"]
        for k, seed in enumerate(seeds):
            share = args.mutants // len(seeds) + (k < args.mutants % len(seeds))
            jobs += [(fmt, seed, i) for i in range(-1, share)]  # -1: the valid seed itself
    if args.only:
        fmt, seed, index = args.only.rsplit(":", 2)
        jobs = [(fmt, seed, -1), (fmt, seed, int(index))]

    runs_dir = work / "runs"
    shutil.rmtree(runs_dir, ignore_errors=True)
    runs_dir.mkdir()

    def one(job):
        fmt, seed, index = job
        seed_path = files / seed
        target = runs_dir / f"{fmt}-{seed.replace('/', '_')}-{index}"
        results = {}
        for name in commands(args.pvtc, fmt, "x"):
            cwd = target / name
            cwd.mkdir(parents=True)
            # Seeded afresh for each command: both see the same mutant.
            rng = random.Random(f"{fmt}:{seed}:{index}") if index >= 0 else None
            input_name, how = stage_input(seed_path, cwd, rng)
            results[name] = run(commands(args.pvtc, fmt, input_name)[name], cwd, args.time_limit)
            results[name]["mutation"] = how
        return job, results

    with ThreadPoolExecutor(args.jobs) as pool:
        done = list(pool.map(one, jobs))

    baseline = {}
    for (fmt, seed, index), results in done:
        if index < 0:
            for name, r in results.items():
                if r.get("exit") != 0 and not (name == "list" and r.get("exit") == 64):
                    print(f"importer_mutants: the valid seed {seed} failed {name}: {r}", file=sys.stderr)
                    return 1
                baseline[(fmt, seed, name)] = r["rss_kb"]

    counts = {}
    findings = []
    examples = {}
    for (fmt, seed, index), results in done:
        if index < 0:
            continue
        c = counts.setdefault(fmt, {"mutants": 0, "runs": 0, "exit 0": 0, "exit 4": 0, "exit 64": 0,
                                    "signals": 0, "hangs": 0, "over memory": 0, "other exits": 0,
                                    "leftovers": 0, "max seconds": 0.0, "max RSS ratio": 0.0,
                                    "library stopped": 0, "memory refused": 0})
        c["mutants"] += 1
        for name, r in results.items():
            c["runs"] += 1
            ratio = r["rss_kb"] / max(1, baseline[(fmt, seed, name)])
            c["max RSS ratio"] = round(max(c["max RSS ratio"], ratio), 2)
            c["max seconds"] = round(max(c["max seconds"], r["seconds"]), 2)
            problems = []
            if r["hang"]:
                c["hangs"] += 1
                problems.append(f"ran past {args.time_limit} s")
            elif "signal" in r:
                c["signals"] += 1
                problems.append(f"killed by {r['signal']}")
            elif r["exit"] in ALLOWED_EXITS:
                c[f"exit {r['exit']}"] += 1
                # The isolated parser at work (io/isolated_read.h): a library that stopped, or asked for more
                # memory than the input can need; the first of each is kept as an example.
                for key, text in (("library stopped", "stopped on this file"), ("memory refused", "needed more memory")):
                    if text in r["stderr"]:
                        c[key] += 1
                        examples.setdefault(f"{fmt} {key}", {"seed": seed, "mutant": index, "command": name,
                                                             "mutation": r["mutation"], "exit": r["exit"],
                                                             "stderr": r["stderr"].strip()})
            else:
                c["other exits"] += 1
                problems.append(f"exit {r['exit']}")
            if ratio > args.memory_factor:
                c["over memory"] += 1
                problems.append(f"peak RSS {r['rss_kb']} KB, {ratio:.1f}x the valid file's run")
            if r["leftovers"]:
                c["leftovers"] += 1
                problems.append(f"left {r['leftovers']}")
            if problems:
                keep = work / "findings" / f"{fmt}-{seed.replace('/', '_')}-{index}-{name}"
                shutil.rmtree(keep, ignore_errors=True)
                shutil.copytree(runs_dir / f"{fmt}-{seed.replace('/', '_')}-{index}" / name / "input", keep)
                findings.append({"format": fmt, "seed": seed, "mutant": index, "command": name,
                                 "mutation": r["mutation"], "problems": problems, "stderr": r["stderr"],
                                 "kept": str(keep), "replay": f"--only {fmt}:{seed}:{index}"})

    head = ["format", "mutants", "runs", "exit 0", "exit 4", "exit 64", "signals", "hangs", "other exits",
            "over memory", "leftovers", "library stopped", "memory refused", "max seconds", "max RSS ratio"]
    print(" | ".join(head))
    for fmt, c in counts.items():
        print(" | ".join([fmt] + [str(c[h]) for h in head[1:]]))
    for key, e in examples.items():
        print(f"example, {key}: {e['seed']} mutant {e['mutant']} ({e['mutation']}), {e['command']}: exit {e['exit']}: "
              f"{e['stderr']}")
    for f in findings:
        print(f"FINDING {f['format']} {f['seed']} mutant {f['mutant']} ({f['mutation']}), {f['command']}: "
              f"{'; '.join(f['problems'])}; kept in {f['kept']}; replay with {f['replay']}\n  stderr: "
              f"{f['stderr'].strip()}")
    if args.report:
        Path(args.report).write_text(json.dumps({"counts": counts, "findings": findings, "examples": examples,
                                                 "time_limit_s": args.time_limit,
                                                 "memory_factor": args.memory_factor}, indent=1) + "\n")
    if not findings and not args.work:
        shutil.rmtree(work)
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
