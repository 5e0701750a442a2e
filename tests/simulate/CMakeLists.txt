# The deterministic simulator's schedules (gs-simulate): every node of a run in one
# process, faults injected, invariants after every event. Labelled unit: no DDS.
set(gs_sim $<TARGET_FILE:gs-simulate>)
set(gs_models ${PROJECT_SOURCE_DIR}/models)

# 10,000 schedules of the report's FindingTreat over crc, belief, coded and random, every
# fault kind, p 0, 0.1, 0.3; the first 200 run again must give the same traces.
add_test(NAME Simulate.TenThousandSchedulesHoldEveryInvariant
         COMMAND ${gs_sim} --config ${gs_models}/finding_treat/config.yaml --schedules 10000 --repeat 200)
# The other worlds and the abort policy, fewer schedules each.
add_test(NAME Simulate.SpreadSchedulesHold
         COMMAND ${gs_sim} --config ${gs_models}/spread/config.yaml --schedules 1000 --first-seed 100000)
add_test(NAME Simulate.ThreeScoutSchedulesHold
         COMMAND ${gs_sim} --config ${gs_models}/finding_treat_7x7_3/config.yaml --schedules 600 --first-seed 200000)
add_test(NAME Simulate.AbortPolicySchedulesHold
         COMMAND ${gs_sim} --config ${gs_models}/finding_treat/config.yaml --schedules 1000 --on-missing abort
                 --episodes 5 --first-seed 300000)

# The checks can fail: a journal that loses its last record at a crash must be caught.
add_test(NAME Simulate.ALostEpisodeIsCaught
         COMMAND ${gs_sim} --config ${gs_models}/finding_treat/config.yaml --faults journal-loss --schedules 20
                 --episodes 4)
set_tests_properties(Simulate.ALostEpisodeIsCaught PROPERTIES LABELS unit TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "the store lost episodes")

# Each bug the simulator found, by the seed that found it (they failed before the fix).
function(gs_simulate_regression name)
  add_test(NAME Simulate.Regression.${name} COMMAND ${gs_sim} --config ${gs_models}/finding_treat/config.yaml ${ARGN})
endfunction()
# A restarted env server replays the episode it lost from step 0: the guide refused
# those states, and the scouts played the episode blind (acting on erasures).
gs_simulate_regression(RestartedEnvServerReplaysItsEpisode --mode crc --fault crash --p 0.1 --seed 333)
gs_simulate_regression(RestartedEnvServerReplaysItsEpisodeInBelief --mode belief --fault crash --p 0.3 --seed 594)
# An aborted episode's successor came while the guide still held the aborted
# episode's state: it was checked against the last frame sent and refused.
gs_simulate_regression(AbortedEpisodesSuccessorIsTaken --mode crc --fault spikes --p 0 --episodes 5 --on-missing abort
                       --seed 11584)

set_tests_properties(Simulate.TenThousandSchedulesHoldEveryInvariant Simulate.SpreadSchedulesHold
                     Simulate.ThreeScoutSchedulesHold Simulate.AbortPolicySchedulesHold
                     Simulate.Regression.RestartedEnvServerReplaysItsEpisode
                     Simulate.Regression.RestartedEnvServerReplaysItsEpisodeInBelief
                     Simulate.Regression.AbortedEpisodesSuccessorIsTaken
                     PROPERTIES LABELS unit TIMEOUT 300)
