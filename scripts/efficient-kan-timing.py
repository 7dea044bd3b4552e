"""efficient-kan's KAN forward and forward+backward time, as one JSON line,
the peer of `cargo run --release -p kan-layer --example timing` (same
widths, batch, loss: the mean square of the output; medians over repeats).

usage: python scripts/efficient-kan-timing.py DIR_WITH_EFFKAN_PY THREADS [--widths 369,64,64,9] [--batch 768] [--repeats 15]

DIR_WITH_EFFKAN_PY holds efficient-kan's src/efficient_kan/kan.py saved as
effkan.py (github.com/Blealtan/efficient-kan); needs torch (a scratch
virtualenv, never CI's). docs/BENCHMARKS.md quotes it beside ours.
"""
import argparse
import json
import sys
import time

import torch

parser = argparse.ArgumentParser()
parser.add_argument("peers")
parser.add_argument("threads", type=int)
parser.add_argument("--widths", default="369,64,64,9")
parser.add_argument("--batch", type=int, default=768)
parser.add_argument("--repeats", type=int, default=15)
args = parser.parse_args()
sys.path.insert(0, args.peers)
from effkan import KAN  # noqa: E402

torch.set_num_threads(args.threads)
torch.manual_seed(0)
widths = [int(w) for w in args.widths.split(",")]
kan = KAN(widths)
x = torch.rand(args.batch, widths[0]) * 2 - 1


def median_ms(f):
    for _ in range(3):
        f()
    times = []
    for _ in range(args.repeats):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    times.sort()
    return times[len(times) // 2] * 1e3


def forward():
    with torch.no_grad():
        kan(x)


def fwd_bwd():
    kan.zero_grad()
    (kan(x) ** 2).mean().backward()


print(json.dumps({"net": "efficient-kan", "torch": torch.__version__, "threads": args.threads,
                  "widths": widths, "batch": args.batch,
                  "forward_ms": round(median_ms(forward), 3), "fwd_bwd_ms": round(median_ms(fwd_bwd), 3)}))
