"""The Python benchmarks' common tail: their rows as bench/results/<name>.json, with
the machine they ran on, written atomically."""
import json
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def write_results(name, suite, rows):
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "unknown")
    result = {"suite": suite, "machine": {"cpu": cpu, "hardware_threads": os.cpu_count()}, "rows": rows}
    path = os.path.join(ROOT, "bench", "results", f"{name}.json")
    with open(path + ".tmp", "w") as f:
        json.dump(result, f, indent=2)
    os.replace(path + ".tmp", path)
    print("wrote", path)
