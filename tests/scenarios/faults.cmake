# Fault scenarios (issue 14, scenarios/faults/, docs/reliability.md): each timed fault class on the office
# tour, fast variants (40 s each) in the default suite.
foreach(name laser_dead laser_silent laser_spurious camera_faults imu_bias wheel_slip odometry_jump people_office
             people_campus)
  simloc_add_scenario_test(faults_${name}_fast faults/${name}_fast.yaml)
endforeach()
