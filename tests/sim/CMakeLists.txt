# Simulator tests (host only: ODE, urdfdom, OpenCV).
stride_add_test(urdf_loader_test SOURCES urdf_loader_test.cpp LIBS stride_simulation HOST_ONLY
                TIMEOUT 120)
stride_add_test(simulation_test SOURCES simulation_test.cpp LIBS stride_simulation HOST_ONLY
                TIMEOUT 300)
# The servo model (DC line, rotor, gear play) and the battery.
stride_add_test(servo_test SOURCES servo_test.cpp LIBS stride_simulation HOST_ONLY TIMEOUT 120)
stride_add_test(track_test SOURCES track_test.cpp LIBS stride_track HOST_ONLY)
stride_add_test(randomize_test SOURCES randomize_test.cpp LIBS stride_randomize HOST_ONLY)
stride_add_test(gyro_model_test SOURCES gyro_model_test.cpp LIBS stride_simulation HOST_ONLY)
stride_add_test(render_test SOURCES render_test.cpp LIBS stride_render HOST_ONLY)
# Lens distortion in the renderer: pinhole frames pinned, the lens's floor found by undistortion.
stride_add_test(lens_render_test SOURCES lens_render_test.cpp LIBS stride_render stride_host
                HOST_ONLY)
if(TARGET stride-sim AND NOT STRIDE_CORE_ONLY)
  stride_add_test(stride_sim_cli_test SOURCES stride_sim_cli_test.cpp HOST_ONLY TIMEOUT 300)
  add_dependencies(stride_sim_cli_test stride-sim)
  target_compile_definitions(stride_sim_cli_test PRIVATE
    STRIDE_SIM_BIN="$<TARGET_FILE:stride-sim>")
endif()
stride_add_test(marker_render_test SOURCES marker_render_test.cpp LIBS stride_render stride_host stride_vision
                HOST_ONLY)
# The simulated marathon: the referee, whole runs in-process and through stride-sim.
stride_add_test(referee_test SOURCES referee_test.cpp LIBS stride_track HOST_ONLY)
stride_add_test(marathon_test SOURCES marathon_test.cpp LIBS stride_sim_marathon HOST_ONLY TIMEOUT 600)
stride_add_test(lens_marathon_test SOURCES lens_marathon_test.cpp LIBS stride_sim_marathon HOST_ONLY
                TIMEOUT 600)
if(TARGET stride-sim AND NOT STRIDE_CORE_ONLY)
  stride_add_test(gap_crossing_test SOURCES gap_crossing_test.cpp HOST_ONLY TIMEOUT 120)
  add_dependencies(gap_crossing_test stride-sim)
  target_compile_definitions(gap_crossing_test PRIVATE STRIDE_SIM_BIN="$<TARGET_FILE:stride-sim>")
endif()
# Other teams' URDFs (tests/data/robots) standing, and a refused one, through stride-sim.
if(TARGET stride-sim AND NOT STRIDE_CORE_ONLY)
  stride_add_test(foreign_robots_test SOURCES foreign_robots_test.cpp HOST_ONLY TIMEOUT 300)
  add_dependencies(foreign_robots_test stride-sim)
  target_compile_definitions(foreign_robots_test PRIVATE STRIDE_SIM_BIN="$<TARGET_FILE:stride-sim>")
endif()
# kid20, a 20-DoF robot through its joint map: stands, walks forward, refuses the HIT-2's library.
if(TARGET stride-sim AND NOT STRIDE_CORE_ONLY)
  stride_add_test(kid20_walk_test SOURCES kid20_walk_test.cpp HOST_ONLY TIMEOUT 120)
  add_dependencies(kid20_walk_test stride-sim)
  target_compile_definitions(kid20_walk_test PRIVATE STRIDE_SIM_BIN="$<TARGET_FILE:stride-sim>")
endif()
# The converged world: a short walk at the default solver settings and at a finer one.
if(TARGET stride-sim AND NOT STRIDE_CORE_ONLY)
  stride_add_test(sim_convergence SOURCES convergence_test.cpp LIBS stride_simulation HOST_ONLY
                  TIMEOUT 120)
  add_dependencies(sim_convergence stride-sim)
  target_compile_definitions(sim_convergence PRIVATE STRIDE_SIM_BIN="$<TARGET_FILE:stride-sim>")
endif()
# The second engine: a walk and a turn agree in ODE and MuJoCo (stride-sim compare).
if(TARGET stride-sim AND NOT STRIDE_CORE_ONLY)
  stride_add_test(sim_engines SOURCES engines_test.cpp HOST_ONLY TIMEOUT 300)
  add_dependencies(sim_engines stride-sim)
  target_compile_definitions(sim_engines PRIVATE STRIDE_SIM_BIN="$<TARGET_FILE:stride-sim>")
endif()
# Colours calibrated on the spot: rendered courses of other colours, and a short walk on one.
stride_add_test(auto_colors_test SOURCES auto_colors_test.cpp LIBS stride_sim_marathon HOST_ONLY
                TIMEOUT 300)
