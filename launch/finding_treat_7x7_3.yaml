# launch/run's defaults for FindingTreat 7x7, 3 scouts, 3 treats; every key can be overridden on the command line.
config: ../models/finding_treat_7x7_3/config.yaml  # the world, link and model (relative to this file)
mode: belief       # norm | noised | crc | checksum | random | coded | belief (gs-eval's modes)
episodes: 10
p: 0.1             # the channel proxy's bit-flip probability at start (gsctl noise changes it)
dds: cyclonedds    # fastdds | cyclonedds | mixed (vendors alternate across processes)
domain: 0
