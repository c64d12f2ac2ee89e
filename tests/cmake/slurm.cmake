# Sharded runs as README.md's CI examples make them (tests/tools/sharded_runs.sh): the examples in
# step with each other, SIGTERM and `batch --resume` without a scheduler, and on a one-node Slurm
# that the suite starts and stops itself (tools/local-slurm.sh, which installs Debian's Slurm and
# munge packages where they are missing): README's Slurm example as written, a task that fails,
# and a task stopped by the scheduler and requeued.
set(SHARDED_RUNS ${CMAKE_CURRENT_SOURCE_DIR}/tools/sharded_runs.sh)
set(SHARDED_OUT ${CMAKE_CURRENT_BINARY_DIR}/sharded)
add_test(NAME batch.readme_examples_in_step
         COMMAND bash ${SHARDED_RUNS} in_step ${VKPHONG_EXE} ${CMAKE_SOURCE_DIR} ${SHARDED_OUT}/in_step)
add_test(NAME batch.resume_after_sigterm
         COMMAND bash ${SHARDED_RUNS} resume ${VKPHONG_EXE} ${CMAKE_SOURCE_DIR} ${SHARDED_OUT}/resume)
set_tests_properties(batch.readme_examples_in_step batch.resume_after_sigterm PROPERTIES
                     PASS_REGULAR_EXPRESSION "PASS: " TIMEOUT 120)

# The sanitizer build leaves the scheduler out: its runs are the Release build's, and the code
# they reach is batch.resume_after_sigterm's.
if(NOT VKPHONG_SANITIZE)
  set(SLURM_STATE ${SHARDED_OUT}/slurm-cluster.env)
  # A second try where the first start fails (its reason and the daemons' logs stay in the output):
  # one slurmd exit right after its start was seen once in many runs and not explained.
  add_test(NAME slurm.cluster_start
           COMMAND sh -c "bash \"$0\" start \"$1\" || { echo 'local-slurm: trying once more'; bash \"$0\" start \"$1\"; }"
                   ${CMAKE_SOURCE_DIR}/tools/local-slurm.sh ${SLURM_STATE})
  add_test(NAME slurm.cluster_stop COMMAND bash ${CMAKE_SOURCE_DIR}/tools/local-slurm.sh stop ${SLURM_STATE})
  set_tests_properties(slurm.cluster_start PROPERTIES FIXTURES_SETUP slurm TIMEOUT 600)
  set_tests_properties(slurm.cluster_stop PROPERTIES FIXTURES_CLEANUP slurm TIMEOUT 60)
  foreach(case readme_example failing_task preempt_requeue)
    set(mode ${case})
    string(REPLACE "readme_example" "slurm_example" mode ${mode})
    string(REPLACE "failing_task" "slurm_failing" mode ${mode})
    string(REPLACE "preempt_requeue" "slurm_preempt" mode ${mode})
    add_test(NAME slurm.${case}
             COMMAND bash ${SHARDED_RUNS} ${mode} ${VKPHONG_EXE} ${CMAKE_SOURCE_DIR} ${SHARDED_OUT}/${case} ${SLURM_STATE})
    set_tests_properties(slurm.${case} PROPERTIES FIXTURES_REQUIRED slurm RESOURCE_LOCK slurm_cluster
                         PASS_REGULAR_EXPRESSION "PASS: " TIMEOUT 300)
  endforeach()
  set_tests_properties(slurm.cluster_start slurm.cluster_stop slurm.readme_example slurm.failing_task
                       slurm.preempt_requeue PROPERTIES LABELS slurm)
endif()
