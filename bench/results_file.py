"""The Python benchmarks' common tail: their rows as bench/results/<name>.json, with
the machine they ran on and when, written atomically. The load average is this guest's
only: other tenants of the host (which move the DDS figures most) do not show in it."""
import datetime
import json
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def write_results(name, suite, rows):
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "unknown")
    machine = {"cpu": cpu, "hardware_threads": os.cpu_count(), "load_average_1_5_15": list(os.getloadavg())}
    measured_at = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    result = {"suite": suite, "measured_at": measured_at, "machine": machine, "rows": rows}
    path = os.path.join(ROOT, "bench", "results", f"{name}.json")
    with open(path + ".tmp", "w") as f:
        json.dump(result, f, indent=2)
    os.replace(path + ".tmp", path)
    print("wrote", path)
