"""The Python binding's overhead on a drop (issue 17): dropgrid.run(model) from Python against the
same work timed inside C++ (native_run_seconds: the structure built, the drop simulated, the rows
kept, the summary made, the GIL released), in one process, alternating, medians.

    PYTHONPATH=build/python python3 benchmarks/bench_python.py [--model examples/m37/m37.yaml] [--rounds 7] [--repeats 20]

Target: under 5 % on the M37 run.
"""

import argparse
import os
import statistics
import time

import dropgrid

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default=os.path.join(HERE, "..", "examples", "m37", "m37.yaml"))
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--repeats", type=int, default=20, help="runs per round and side")
    args = parser.parse_args()
    model = dropgrid.read_model(args.model)
    dropgrid.run(model)  # warm up: first-use costs of the libraries
    python_times, native_times = [], []
    for _ in range(args.rounds):
        runs = []
        for _ in range(args.repeats):
            start = time.perf_counter()
            dropgrid.run(model)
            runs.append(time.perf_counter() - start)
        python_times.append(statistics.median(runs))
        native_times.append(model._native.native_run_seconds(args.repeats))
    py, native = statistics.median(python_times), statistics.median(native_times)
    ratios = [p / n for p, n in zip(python_times, native_times)]
    print(f"model {args.model}: {args.rounds} rounds of {args.repeats} runs each side")
    print(f"dropgrid.run from Python: {py * 1e3:.3f} ms (median of the rounds' medians)")
    print(f"the same work in C++:     {native * 1e3:.3f} ms")
    print(f"overhead: {100 * (py / native - 1):+.1f} % (per round: {', '.join(f'{100 * (r - 1):+.1f}' for r in ratios)})")


if __name__ == "__main__":
    main()
