# End-to-end sweep tests (helpers: the shell scripts beside this file). The default suite runs the small
# resume and shard tests; the 2 x 10 must-show sweep has the labels `long;sweep_full`, the real Slurm cluster test
# `long;slurm` (skipped with a message when Slurm cannot start), so both stay out of the default suite.
set(SIMLOC_SWEEP_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/sweep)
add_test(NAME sweep.resume_small
         COMMAND bash ${SIMLOC_SWEEP_TESTS}/sweep_resume_test.sh $<TARGET_FILE:simloc>
                 ${SIMLOC_SOURCE_DIR}/tests/data/sweeps/resume_small.yaml 2)
set_tests_properties(sweep.resume_small PROPERTIES LABELS "sweep" TIMEOUT 1800)
add_test(NAME sweep.shards_small
         COMMAND bash ${SIMLOC_SWEEP_TESTS}/sweep_shard_test.sh $<TARGET_FILE:simloc>
                 ${SIMLOC_SOURCE_DIR}/tests/data/sweeps/resume_small.yaml)
set_tests_properties(sweep.shards_small PROPERTIES LABELS "sweep" TIMEOUT 1800)
add_test(NAME sweep.resume_2x10
         COMMAND bash ${SIMLOC_SWEEP_TESTS}/sweep_resume_test.sh $<TARGET_FILE:simloc>
                 ${SIMLOC_SOURCE_DIR}/scenarios/sweeps/office_tracking_particles.yaml 6)
set_tests_properties(sweep.resume_2x10 PROPERTIES LABELS "long;sweep_full" TIMEOUT 3600)
add_test(NAME sweep.slurm
         COMMAND bash ${SIMLOC_SWEEP_TESTS}/slurm_test.sh $<TARGET_FILE:simloc>
                 ${SIMLOC_SOURCE_DIR}/tests/data/sweeps/resume_small.yaml ${SIMLOC_SOURCE_DIR})
set_tests_properties(sweep.slurm PROPERTIES LABELS "long;slurm" TIMEOUT 3600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_test(NAME sweep.force
         COMMAND bash ${SIMLOC_SWEEP_TESTS}/sweep_force_test.sh $<TARGET_FILE:simloc>)
set_tests_properties(sweep.force PROPERTIES LABELS "sweep" TIMEOUT 900)
