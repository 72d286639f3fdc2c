#!/usr/bin/env python3
"""Encodes an animation in parts on a dask.distributed cluster and merges them (docs/importers.md,
"Encoding in parts"): each part is a task that reads the input itself and writes its part file, so the
workers share only the file system; the merge is byte-identical to one `pvtc encode`.

    python3 examples/dask_encode.py INPUT OUTPUT.pvtc [--parts N] [--format F] [--lzo L] [--scheduler ADDR]

Without --scheduler it starts a LocalCluster of two worker processes on this machine; with it, it uses
that cluster (dask-scheduler / dask-worker, or dask-jobqueue on Slurm). The workers need the pvtc module on
their PYTHONPATH and the input and output folder at the same paths.
"""
import argparse
import os
import tempfile

from dask.distributed import Client, LocalCluster


def encode_part(input_path, part_path, k, n, fmt, lzo):
    import pvtc  # imported in the worker process

    pvtc.encode(input_path, part_path, format=fmt, lzo=lzo, part=(k, n))
    return part_path


def encode_in_parts(client, input_path, output, parts, fmt="pvtc", lzo="fast"):
    """Runs the parts as tasks on `client`, then merges them into `output`; returns the merged container."""
    import pvtc

    folder = tempfile.mkdtemp(prefix="pvtc-parts-", dir=os.path.dirname(os.path.abspath(output)))
    futures = [
        client.submit(encode_part, input_path, os.path.join(folder, f"part-{k}-of-{parts}.part"), k, parts, fmt,
                      lzo, pure=False)
        for k in range(1, parts + 1)
    ]
    files = client.gather(futures)
    try:
        return pvtc.merge(files, output)
    finally:
        for f in files:
            os.remove(f)
        os.rmdir(folder)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("input")
    ap.add_argument("output")
    ap.add_argument("--parts", type=int, default=4)
    ap.add_argument("--format", default="pvtc")
    ap.add_argument("--lzo", default="fast")
    ap.add_argument("--scheduler", help="address of a running dask scheduler (default: a LocalCluster)")
    args = ap.parse_args()
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    with client:
        c = encode_in_parts(client, args.input, args.output, args.parts, args.format, args.lzo)
        print(f"{args.output}: {args.parts} parts merged, {c.steps} steps")


if __name__ == "__main__":
    main()
