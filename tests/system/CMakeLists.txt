# System tests, labelled `integration`: the real processes over real DDS on
# localhost, started by launch/run, each run on its own domain id.
set(gs_launch ${PROJECT_SOURCE_DIR}/launch/run)
# Judges a run by its exit status and by what it must print (see expect_run.py).
set(gs_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.py)
set(gs_same "same episodes as gs-eval in one process: yes")
set(gs_bin ${PROJECT_BINARY_DIR}/bin)
set(gs_programs gs-env-server gs-guide gs-channel-proxy gs-scout gs-eval gsctl)

# The same episodes over DDS as in one process (gs-eval), for each vendor and mixed:
# the paper's method at p = 0.2, and the belief-tracking scouts at p = 0.4, where they
# sync over several frames and exchange their locks before acting.
foreach(run SameEpisodesAsOneProcess:finding_treat:crc:0.2:71 BeliefScoutsGiveTheSameEpisodes:spread:belief:0.4:80)
  string(REPLACE ":" ";" parts ${run})
  list(GET parts 0 name)
  list(GET parts 1 scenario)
  list(GET parts 2 mode)
  list(GET parts 3 p)
  list(GET parts 4 first_domain)
  foreach(dds cyclonedds fastdds mixed)
    add_test(NAME System.${name}.${dds}
             COMMAND ${gs_expect} ${gs_same} -- ${gs_launch} --scenario ${scenario} --mode ${mode} --episodes 30 --p ${p} --dds ${dds}
                     --domain ${first_domain} --bin-dir ${gs_bin} --run-dir ${CMAKE_CURRENT_BINARY_DIR}/run_${mode}_${dds}
                     --timeout 90 --compare --fresh)
    set_tests_properties(System.${name}.${dds} PROPERTIES LABELS integration TIMEOUT 120)
    math(EXPR first_domain "${first_domain} + 1")
  endforeach()
endforeach()

# The other channel models through the proxy: the same episodes as gs-eval, belief
# over bursts and the paper's method over erasures (marks on the wire), mixed vendors.
foreach(run bursts:belief:0.3:85 erasures:crc:0.4:86 fading:coded:0.2:87)
  string(REPLACE ":" ";" parts ${run})
  list(GET parts 0 channel)
  list(GET parts 1 mode)
  list(GET parts 2 p)
  list(GET parts 3 domain)
  add_test(NAME System.ChannelModelsGiveTheSameEpisodes.${channel}
           COMMAND ${gs_expect} ${gs_same} -- ${gs_launch} --config ${CMAKE_CURRENT_SOURCE_DIR}/configs/${channel}.yaml --mode ${mode}
                   --episodes 30 --p ${p} --dds mixed --domain ${domain} --bin-dir ${gs_bin}
                   --run-dir ${CMAKE_CURRENT_BINARY_DIR}/run_${channel} --timeout 90 --compare --fresh)
  set_tests_properties(System.ChannelModelsGiveTheSameEpisodes.${channel} PROPERTIES LABELS integration TIMEOUT 120)
endforeach()

# A short evaluation of the shipped Spread model through launch/run, noise-free.
add_test(NAME System.ShortSpreadEvaluation
         COMMAND ${gs_expect} "missed actions +0$" ${gs_same} -- ${gs_launch} --scenario spread --mode norm --episodes 20 --dds cyclonedds --domain 74
                 --bin-dir ${gs_bin} --run-dir ${CMAKE_CURRENT_BINARY_DIR}/run_spread --timeout 90 --compare --fresh)
set_tests_properties(System.ShortSpreadEvaluation PROPERTIES LABELS integration TIMEOUT 120)

# gsctl noise mid-run: p 0 -> 0.3 -> 0 shows in the bit error rate and CRC failures.
add_test(NAME System.NoiseChangesAtRuntime
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/noise_at_runtime_test.py ${gs_bin} 75 cyclonedds)
set_tests_properties(System.NoiseChangesAtRuntime PROPERTIES LABELS integration TIMEOUT 120)
# ... on Fast DDS, and on mixed vendors with gsctl on Fast DDS (issue 15, item 6).
add_test(NAME System.NoiseChangesAtRuntime.fastdds
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/noise_at_runtime_test.py ${gs_bin} 115 fastdds)
add_test(NAME System.NoiseChangesAtRuntime.mixed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/noise_at_runtime_test.py ${gs_bin} 116 mixed fastdds)
set_tests_properties(System.NoiseChangesAtRuntime.fastdds System.NoiseChangesAtRuntime.mixed
                     PROPERTIES LABELS integration TIMEOUT 150)

# A process killed mid-run: launch/run stops the rest, shows its log, exits non-zero.
add_test(NAME System.ProcessDeathStopsTheRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/process_death_test.py ${gs_bin} 76)
set_tests_properties(System.ProcessDeathStopsTheRun PROPERTIES LABELS integration TIMEOUT 60)

# The libFuzzer targets (frame decoder, vote/recover, config loader, coded frame, MCAP reader,
# gs-view's Foxglove session), 20 s each,
# under ASan and UBSan: no crash, no sanitizer report.
add_test(NAME Fuzz.EveryTargetRunsClean COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz 20)
# Alone: its clang build and fuzzers take both cores, and the DDS tests beside it are timed.
set_tests_properties(Fuzz.EveryTargetRunsClean PROPERTIES LABELS fuzz TIMEOUT 600 RUN_SERIAL TRUE)

# A rogue participant floods every topic with malformed samples during a run.
add_executable(rogue_publisher rogue_publisher.cpp)
target_link_libraries(rogue_publisher PRIVATE gs_transport gs_cli gs_warnings)
add_test(NAME System.RogueInputIsDroppedAndCounted
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rogue_input_test.py ${gs_bin} 77)
set_tests_properties(System.RogueInputIsDroppedAndCounted PROPERTIES LABELS integration TIMEOUT 180)
add_test(NAME System.RogueInputIsDroppedAndCounted.belief
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rogue_input_test.py ${gs_bin} 84 belief)
set_tests_properties(System.RogueInputIsDroppedAndCounted.belief PROPERTIES LABELS integration TIMEOUT 180)

# The env server killed mid-run; a new launch/run on the same run folder resumes
# from its journal, neither redoing nor losing an episode.
add_test(NAME System.EnvServerRestartResumesFromItsJournal
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/env_server_restart_test.py ${gs_bin} 78)
set_tests_properties(System.EnvServerRestartResumesFromItsJournal PROPERTIES LABELS integration TIMEOUT 240)

# Three network namespaces as three hosts, for each vendor and mixed; skipped (exit 77)
# where namespaces are not allowed. Each uses its own subnet (10.77.<domain>.0/24).
foreach(dds_domain cyclonedds:79 fastdds:64 mixed:63)
  string(REPLACE ":" ";" parts ${dds_domain})
  list(GET parts 0 dds)
  list(GET parts 1 domain)
  add_test(NAME System.SeveralHostsGiveTheSameEpisodes.${dds}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/several_hosts_test.py ${gs_bin} ${domain} ${dds})
  set_tests_properties(System.SeveralHostsGiveTheSameEpisodes.${dds} PROPERTIES LABELS integration TIMEOUT 200
                       SKIP_RETURN_CODE 77)
endforeach()

# Load: 8 scouts on FindingTreat 10x10 (random actions) hold lockstep, no action missed.
add_test(NAME System.EightScoutsHoldLockstep
         COMMAND ${gs_expect} "missed actions +0$" ${gs_same} -- ${gs_launch} --config ${PROJECT_SOURCE_DIR}/configs/finding_treat_10x10_8.yaml --mode random
                 --episodes 10 --p 0.1 --dds cyclonedds --domain 70 --bin-dir ${gs_bin}
                 --run-dir ${CMAKE_CURRENT_BINARY_DIR}/run_load --timeout 120 --compare --fresh)
set_tests_properties(System.EightScoutsHoldLockstep PROPERTIES LABELS integration TIMEOUT 180)

# A scout, the channel proxy and the guide killed and restarted mid-run: the run goes on.
add_test(NAME System.KilledProcessesComeBackAndTheRunGoesOn
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_test.py ${gs_bin} 69)
set_tests_properties(System.KilledProcessesComeBackAndTheRunGoesOn PROPERTIES LABELS integration TIMEOUT 240)
add_test(NAME System.KilledProcessesComeBackAndTheRunGoesOn.belief
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_test.py ${gs_bin} 83 belief 12000)
set_tests_properties(System.KilledProcessesComeBackAndTheRunGoesOn.belief PROPERTIES LABELS integration TIMEOUT 240)

# DDS Security, each vendor: unauthenticated and foreign-CA participants get nothing in,
# payloads are encrypted on the wire; without --secure both fail, as they should.
foreach(dds_domain cyclonedds:68 fastdds:66)
  string(REPLACE ":" ";" parts ${dds_domain})
  list(GET parts 0 dds)
  list(GET parts 1 domain)
  add_test(NAME System.SecureModeKeepsIntrudersOutAndEncrypts.${dds}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/secure_test.py ${gs_bin} ${domain} ${dds})
  # One at a time: each sniffs all of loopback for its marker, which the other's plain
  # (unsecured) run sends in clear text.
  set_tests_properties(System.SecureModeKeepsIntrudersOutAndEncrypts.${dds} PROPERTIES LABELS integration
                       TIMEOUT 300 SKIP_RETURN_CODE 77 RESOURCE_LOCK loopback_sniff)
endforeach()

# --on-missing abort: a killed scout ends the episode in progress, marked aborted.
add_test(NAME System.AbortPolicyEndsTheEpisodeOfAMissingScout
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/abort_policy_test.py ${gs_bin} 67)
set_tests_properties(System.AbortPolicyEndsTheEpisodeOfAMissingScout PROPERTIES LABELS integration TIMEOUT 200)

# A forged SHUTDOWN (no --secure) is refused by every process (not the env server's
# writer) and the run ends as gs-eval's; a clean early exit (SIGTERM) is still a death
# for launch/run, which exits non-zero instead of waiting for ever (issue 15, item 7).
foreach(run cyclonedds:56 fastdds:57)
  string(REPLACE ":" ";" parts ${run})
  list(GET parts 0 dds)
  list(GET parts 1 domain)
  add_test(NAME System.ForgedShutdownIsRefused.${dds}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/forged_shutdown_test.py ${gs_bin} ${domain} ${dds})
  set_tests_properties(System.ForgedShutdownIsRefused.${dds} PROPERTIES LABELS integration TIMEOUT 120)
endforeach()

# The tools' documented behaviours through their command lines: gsctl frame's exit
# codes, gs-eval --plot / --channel / --no-escape (and the loop escape), launch/run's
# exit 130 on SIGINT (issue 15, item 6).
add_test(NAME System.ToolsDoWhatTheirDocsSay COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools_test.py ${gs_bin} 58)
set_tests_properties(System.ToolsDoWhatTheirDocsSay PROPERTIES LABELS integration TIMEOUT 180)

# Bigger worlds over DDS, the same episodes as gs-eval: 3 scouts exchanging locks in
# belief mode at p = 0.4 (mixed vendors), the coded link on Spread 5x5/3, and 8
# belief scouts on 10x10 (issue 10).
foreach(run finding_treat_7x7_3:belief:0.4:mixed:20:52 spread_5x5_3:coded:0.3:fastdds:20:53
            finding_treat_10x10_8:belief:0.3:cyclonedds:5:54)
  string(REPLACE ":" ";" parts ${run})
  list(GET parts 0 world)
  list(GET parts 1 mode)
  list(GET parts 2 p)
  list(GET parts 3 dds)
  list(GET parts 4 episodes)
  list(GET parts 5 domain)
  add_test(NAME System.BigWorldsGiveTheSameEpisodes.${world}
           COMMAND ${gs_expect} "missed actions +0$" ${gs_same} -- ${gs_launch} --scenario ${world} --mode ${mode}
                   --episodes ${episodes} --p ${p} --dds ${dds} --domain ${domain} --bin-dir ${gs_bin}
                   --run-dir ${CMAKE_CURRENT_BINARY_DIR}/run_${world} --timeout 150 --compare --fresh)
  set_tests_properties(System.BigWorldsGiveTheSameEpisodes.${world} PROPERTIES LABELS integration TIMEOUT 200)
endforeach()

# The paper's other modes over DDS, the same episodes as gs-eval: the checksum model,
# no handling at all (noised) and the coded link frame by frame (issue 15, item 6).
foreach(run checksum:0.2:mixed:88 noised:0.1:fastdds:89 coded:0.3:cyclonedds:90)
  string(REPLACE ":" ";" parts ${run})
  list(GET parts 0 mode)
  list(GET parts 1 p)
  list(GET parts 2 dds)
  list(GET parts 3 domain)
  add_test(NAME System.EveryModeGivesTheSameEpisodes.${mode}
           COMMAND ${gs_expect} ${gs_same} -- ${gs_launch} --scenario finding_treat --mode ${mode} --episodes 30
                   --p ${p} --dds ${dds} --domain ${domain} --bin-dir ${gs_bin}
                   --run-dir ${CMAKE_CURRENT_BINARY_DIR}/run_mode_${mode} --timeout 90 --compare --fresh)
  set_tests_properties(System.EveryModeGivesTheSameEpisodes.${mode} PROPERTIES LABELS integration TIMEOUT 120)
endforeach()

# gs-train through its command line: SIGINT leaves a checkpoint (exit 130), --resume
# finishes the run with the uninterrupted run's weights (issue 15, item 6).
add_test(NAME System.TrainingInterruptedAndResumedIsTheSameRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train_resume_test.py ${gs_bin})
set_tests_properties(System.TrainingInterruptedAndResumedIsTheSameRun PROPERTIES LABELS integration TIMEOUT 300)

# The fault tests on Fast DDS and mixed vendors too, not Cyclone DDS only (issue 15, item 6).
foreach(run abort_policy_test:AbortPolicyEndsTheEpisodeOfAMissingScout:fastdds:59:
            env_server_restart_test:EnvServerRestartResumesFromItsJournal:mixed:60:
            restart_test:KilledProcessesComeBackAndTheRunGoesOn.belief:mixed:62:belief,12000)
  string(REPLACE ":" ";" parts ${run})
  list(GET parts 0 script)
  list(GET parts 1 name)
  list(GET parts 2 dds)
  list(GET parts 3 domain)
  list(GET parts 4 extra)
  string(REPLACE "," ";" extra "${extra}")
  add_test(NAME System.${name}.${dds} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script}.py ${gs_bin} ${domain} ${extra})
  set_tests_properties(System.${name}.${dds} PROPERTIES LABELS integration TIMEOUT 300 ENVIRONMENT GS_TEST_VENDOR=${dds})
endforeach()

# gs-sweep --quick through its command line: trained, ranked, the top 3 evaluated, the
# files written; a rerun trains nothing (issue 15, item 6).
add_test(NAME System.SweepTrainsRanksAndResumes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.py ${gs_bin})
set_tests_properties(System.SweepTrainsRanksAndResumes PROPERTIES LABELS integration TIMEOUT 600)

# What a newcomer types (issue 14): GS_DDS and GS_DOMAIN for launch/run, the layout in
# results.json, gsctl stats with the README's flags alone, a bad config in one line.
add_test(NAME System.ConventionsANewcomerExpects COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/conventions_test.py ${gs_bin} 110)
set_tests_properties(System.ConventionsANewcomerExpects PROPERTIES LABELS integration TIMEOUT 240)

# docs/PROCESSES.md is every program's --help, as the programs say it now.
add_test(NAME System.ProcessesDocIsCurrent COMMAND ${PROJECT_SOURCE_DIR}/scripts/processes-doc ${gs_bin} --check)
set_tests_properties(System.ProcessesDocIsCurrent PROPERTIES LABELS unit TIMEOUT 60)

# The README's Python snippets run as written; every plot is shown in a doc.
add_test(NAME System.ReadmeSnippetsRun COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.py ${PROJECT_BINARY_DIR})
set_tests_properties(System.ReadmeSnippetsRun PROPERTIES LABELS unit TIMEOUT 120)

# gs-sweep --backend slurm on a one-node Slurm started inside the test (munged,
# slurmctld, slurmd in a temporary folder): the --quick grid as an array job ranks as
# the local backend does; a failing grid point and a refused job are named (issue 14,
# item 4). Skipped (77, with the reason) where Slurm cannot start.
add_test(NAME System.SlurmSweepRanksAsLocal COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.py ${gs_bin})
set_tests_properties(System.SlurmSweepRanksAsLocal PROPERTIES LABELS integration TIMEOUT 600 SKIP_RETURN_CODE 77)

# launch/run --record (300 episodes, crc): @mcap/core (npm, tests/web) reads one channel per
# topic with the run's message counts; gs-replay feeds the noisy frames to fresh scouts on
# domain 151, which give the recorded actions; a cut and a corrupt file are refused (exit 2).
# Skipped (77), saying why, without node or the npm package.
add_test(NAME System.RecordingReadByMcapCoreAndReplayed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/record_replay_test.py ${gs_bin} 150)
set_tests_properties(System.RecordingReadByMcapCoreAndReplayed PROPERTIES LABELS integration TIMEOUT 120
                     SKIP_RETURN_CODE 77)

# Training over DDS (issue 16): each scout learns in its own process, and with no
# fault the networks equal gs-train's bit for bit, on each vendor and mixed.
set(gs_train_domain 160)
foreach(dds cyclonedds fastdds mixed)
  add_test(NAME System.TrainingGivesGsTrainsNetworks.${dds}
           COMMAND ${gs_expect} "same networks as gs-train in one process, bit for bit: yes" "missed actions +0$" --
                   ${gs_launch} --train --out ${CMAKE_CURRENT_BINARY_DIR}/train_${dds}/model
                   --config ${CMAKE_CURRENT_SOURCE_DIR}/configs/train_over_dds.yaml --episodes 2000 --dds ${dds}
                   --domain ${gs_train_domain} --bin-dir ${gs_bin} --run-dir ${CMAKE_CURRENT_BINARY_DIR}/train_${dds}/run
                   --timeout 150 --compare)
  # Alone: two learning scouts take both cores, and a timed test beside them would starve.
  set_tests_properties(System.TrainingGivesGsTrainsNetworks.${dds} PROPERTIES LABELS integration TIMEOUT 200 RUN_SERIAL TRUE)
  math(EXPR gs_train_domain "${gs_train_domain} + 1")
endforeach()
# A scout killed mid-training comes back on its checkpoint; the model ends within 10% of Norm.
add_test(NAME System.TrainingSurvivesAScoutsDeath COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train_restart_test.py ${gs_bin} 163)
set_tests_properties(System.TrainingSurvivesAScoutsDeath PROPERTIES LABELS integration TIMEOUT 300 RUN_SERIAL TRUE)

# The live view (issue 12): launch/run --view; the Foxglove client (npm) and headless
# Chromium on the page; the noise from the browser; gsctl stats agrees. It writes the
# README's screenshot (docs/view.png is that file, copied). Skipped (77) without node,
# the npm packages or Chromium.
add_test(NAME System.LiveViewInTheBrowser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_test.py ${gs_bin} 170 ${CMAKE_CURRENT_BINARY_DIR}/view.png)
set_tests_properties(System.LiveViewInTheBrowser PROPERTIES LABELS integration TIMEOUT 200 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# launch/run --pin and processes.<name>.cpus: the 2-CPU layout, CPU lists and their
# errors, and a pinned run whose every thread is where the layout says (on two CPUs
# of the machine, by taskset; skips where fewer are allowed).
add_test(NAME System.PinnedProcessesRunWhereTheLayoutSays
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/placement_test.py ${gs_bin} 117)
set_tests_properties(System.PinnedProcessesRunWhereTheLayoutSays PROPERTIES LABELS integration TIMEOUT 240
                     SKIP_RETURN_CODE 77)
