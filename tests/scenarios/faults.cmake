# Fault scenarios (issue 14, scenarios/faults/, docs/reliability.md): each timed fault class on the office
# tour, fast variants (40 s each) in the default suite.
foreach(name laser_dead laser_silent laser_spurious camera_faults imu_bias wheel_slip odometry_jump people_office
             people_campus)
  simloc_add_scenario_test(faults_${name}_fast faults/${name}_fast.yaml)
endforeach()
# Kidnapping with the kidnap recovery (Must show 2): fast variants (seed 1) by default; the 10-seed sweeps
# (>= 8 of 10 must recover within 60 s) and the one-hour campus soak (memory flat, no NaN) carry the long label.
simloc_add_scenario_test(faults_kidnap_office_fast faults/kidnap_office_fast.yaml)
simloc_add_scenario_test(faults_kidnap_campus_fast faults/kidnap_campus_fast.yaml)
simloc_add_sweep_test(kidnap_office LONG)
simloc_add_sweep_test(kidnap_campus LONG)
simloc_add_scenario_test(soak_campus faults/soak_campus.yaml LONG)
set_tests_properties(scenario.soak_campus PROPERTIES TIMEOUT 14400)
