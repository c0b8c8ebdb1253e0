#!/usr/bin/python3
"""Exit 0 when two run folders hold the same results bit for bit, else print what differs, exit 1.

Compares, as bytes, every dataset of run.h5 (frames, discharge record, in-situ /eulerian record,
grains) and of fill.h5 when the first folder has one, and the attribute `time` of each group.
/config is not compared: a resumed run adds its resume provenance there.
usage: same_run_output.py DIR_A DIR_B
"""
import os
import sys

import h5py


def contents(path):
    """{name: bytes} of every dataset and every group's time attribute, /config left out."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if name == "config" or name.startswith("config/"):
                return
            if isinstance(obj, h5py.Dataset):
                out[name] = (obj.dtype.str, obj.shape, obj[()].tobytes())
            elif "time" in obj.attrs:
                out[name + "@time"] = obj.attrs["time"].tobytes()
        f.visititems(visit)
    return out


def differences(a_path, b_path):
    a, b = contents(a_path), contents(b_path)
    diff = [f"only in {a_path}: {n}" for n in sorted(a.keys() - b.keys())]
    diff += [f"only in {b_path}: {n}" for n in sorted(b.keys() - a.keys())]
    diff += [f"differs: {n}" for n in sorted(a.keys() & b.keys()) if a[n] != b[n]]
    return diff


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    a_dir, b_dir = sys.argv[1:]
    diff = []
    for name in ("run.h5", "fill.h5"):
        a, b = os.path.join(a_dir, name), os.path.join(b_dir, name)
        if name == "fill.h5" and not os.path.exists(a):
            continue
        if not os.path.exists(b):
            diff.append(f"missing: {b}")
            continue
        diff += differences(a, b)
    for line in diff[:20]:
        print(line)
    if len(diff) > 20:
        print(f"... and {len(diff) - 20} more")
    return 1 if diff else 0


if __name__ == "__main__":
    sys.exit(main())
