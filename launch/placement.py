"""Which CPUs each process of a run may use: launch/run --pin, processes.<name>.cpus.

The lockstep loop is a chain, env server -> guide -> proxy -> each scout -> env server,
in which every hop wakes the next process. Left to the kernel on 2 CPUs, a wake-up
mostly stays on the waker's CPU and the chain runs nearly serially. The layout here
(measured on the 2-CPU machine, 2 scouts, norm mode, rounds interleaved with the
kernel's placement: Cyclone DDS 10,500 -> 11,500 steps/s, Fast DDS 7,400 -> 8,000,
mixed 7,700 -> 9,500; docs/ARCHITECTURE.md) keeps the guide and the proxy on one CPU
(the frame's hop stays there) and the env server on the other; the scouts alternate,
the first on the env server's CPU, so it decides while the proxy still sends to the
second. When other tenants slow one CPU a pinned process cannot move off it (in the
busiest bench run the pinned loop was no faster), so pinning is asked for, not the
default. Other CPU counts have no measured layout: --pin says so and pins nothing, and
processes.<name>.cpus places any process by hand.
"""
import os


def allowed_cpus():
    """The CPUs launch/run itself may run on (a cgroup or taskset may give fewer than the machine's)."""
    return sorted(os.sched_getaffinity(0))


def parse_cpus(text, allowed):
    """A taskset-style list ("1", "0-3", "0,2"), as a set; ValueError naming what is wrong."""
    cpus = set()
    for part in str(text).split(","):
        bounds = part.strip().split("-")
        if not all(b.strip().isdigit() for b in bounds) or len(bounds) > 2:
            raise ValueError(f"'{text}' is not a CPU list (such as 1, 0-3 or 0,2)")
        low, high = int(bounds[0]), int(bounds[-1])
        if low > high:
            raise ValueError(f"'{text}': the range {part.strip()} runs backwards")
        cpus.update(range(low, high + 1))
    outside = sorted(cpus - set(allowed))
    if outside:
        raise ValueError(f"'{text}': CPU {outside[0]} is not one this run may use ({format_cpus(allowed)})")
    return cpus


def format_cpus(cpus):
    return ",".join(str(c) for c in sorted(cpus))


def measured_layout(names, allowed):
    """The 2-CPU layout for names (env_server, guide, channel_proxy, scout1...), or None for another count."""
    if len(allowed) != 2:
        return None
    shared, env_side = allowed
    layout = {"env_server": {env_side}, "guide": {shared}, "channel_proxy": {shared}}
    for name in names:
        if name.startswith("scout"):
            layout[name] = {env_side} if int(name[len("scout"):]) % 2 == 1 else {shared}
    return layout


def plan(names, explicit, pin, allowed):
    """Each process's CPUs (absent: the kernel places it), and a note to print (or None).

    explicit: {name: set} from the launch file, which wins over --pin's layout."""
    measured = measured_layout(names, allowed) if pin else None
    note = None
    if pin and measured is None:
        note = (f"--pin: no layout was measured for {len(allowed)} CPUs (only for 2); the kernel places the "
                "processes (processes.<name>.cpus in a launch file places them by hand)")
    return {**(measured or {}), **explicit}, note


def pinned_to(cpus):
    """A preexec_fn that confines the child, and every thread it starts, to cpus."""
    return lambda: os.sched_setaffinity(0, cpus)
