# launch/run's defaults for FindingTreat; every key can be overridden on the command line.
config: ../models/finding_treat/config.yaml  # the world, link and model (relative to this file)
mode: crc          # norm | noised | crc | checksum | random (gs-eval's modes)
episodes: 10
p: 0.1             # the channel proxy's bit-flip probability at start (gsctl noise changes it)
dds: cyclonedds    # fastdds | cyclonedds | mixed (vendors alternate across processes)
domain: 0
# Per process (names: env_server, guide, channel_proxy, scout1, scout2, ...): a vendor overriding
# `dds`, or a map with `dds`, `netns` (run it in that network namespace: another "host") and
# `cpus` (the CPUs it may run on, as taskset writes them: 1, 0-3, 0,2; over --pin's layout):
# processes:
#   guide: fastdds
#   scout1: {dds: cyclonedds, netns: host3, cpus: 1}
