"""The Python side of the call-overhead measurement (tools/bench-python): timeit of the calls that
benchmarks/jacobians_benchmark times in C++ (BM_InverseDynamics, BM_TorqueJacobianFull), on the
same models (benchmarks/benchmark_common.h: Arg 0 the humanoid, N a serial chain of seed 1).

    overhead.py CPP_BENCHMARK.json   (Google Benchmark's JSON output of the same run)

Prints, per call, the C++ CPU time, the Python times (out= as a keyword, out positional, a new
result array), the overhead (slowest Python form - C++) and the ratio Python / C++.
"""
import json
import sys
import time
import timeit

import numpy as np

import motid

MODELS = {0: ("humanoid", motid.humanoid), 25: ("serial25", lambda: motid.serial_chain(25, seed=1))}


def python_times(arg):
    model = MODELS[arg][1]()
    data = model.create_data()
    rng = np.random.default_rng(1)
    q, qd, qdd = (rng.uniform(-1, 1, model.nv) for _ in range(3))
    tau = np.empty(model.nv)
    J = np.empty((model.nv, 3 * model.nv), order="F")
    calls = {
        "BM_InverseDynamics": (lambda: motid.inverse_dynamics(model, data, q, qd, qdd, out=tau),
                               lambda: motid.inverse_dynamics(model, data, q, qd, qdd, tau),
                               lambda: motid.inverse_dynamics(model, data, q, qd, qdd)),
        "BM_TorqueJacobianFull": (lambda: motid.torque_jacobian(model, data, q, qd, qdd, out=J),
                              lambda: motid.torque_jacobian(model, data, q, qd, qdd, False, J),
                              lambda: motid.torque_jacobian(model, data, q, qd, qdd)),
    }
    result = {}
    for name, variants in calls.items():
        best = []
        for f in variants:
            number = 20000
            # CPU time on both sides (Google Benchmark's cpu_time): the machine may be shared.
            times = timeit.repeat(f, number=number, repeat=5, timer=time.process_time)
            best.append(min(times) / number * 1e9)
        result[name] = best
    return result


def main():
    with open(sys.argv[1]) as f:
        cpp = {b["name"]: b for b in json.load(f)["benchmarks"] if b.get("run_type") != "aggregate"}
    print("CPU time per call [ns]; Python: out=J keyword, out positional, new result array;")
    print("overhead = worst Python - C++, ratio = worst Python / C++")
    print(f"{'call':<16} {'model':<9} {'C++':>7} {'out=':>7} {'pos':>7} {'new':>7} "
          f"{'overhead':>9} {'ratio':>6}")
    worst = 0.0
    for arg, (label, _) in MODELS.items():
        for name, times in python_times(arg).items():
            b = cpp[f"{name}/{arg}"]
            scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b["time_unit"]]
            c = b["cpu_time"] * scale
            overhead = max(times) - c
            worst = max(worst, overhead)
            print(f"{name[3:].replace('Full', ''):<16} {label:<9} {c:7.0f} " + " ".join(f"{t:7.0f}" for t in times) +
                  f" {overhead:9.0f} {max(times) / c:6.2f}")
    print(f"largest per-call overhead: {worst / 1000:.2f} us (bar: 1.5 us)")
    return 0 if worst <= 1500 else 1


if __name__ == "__main__":
    sys.exit(main())
