# Runs the paper's Sec. V example (data/examples/spherical5.yaml) and checks its summary.json
# against the result the paper reports, measured on the 1 ms grid: end-effector errors at
# t = 0, 1, 2 s <= 1 mm, every torque limit met (|tau|/limit <= 1), link-origin distances >= 0.1 m,
# zero joint velocities and accelerations at both ends.
# Usage: cmake -DMOTID=<motid> -DCONFIG=<yaml> -DOUT=<dir> -P optimize_example_check.cmake
execute_process(COMMAND "${MOTID}" optimize "${CONFIG}" --out "${OUT}" RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE progress)
if(NOT rc EQUAL 0)
  string(LENGTH "${progress}" n)
  math(EXPR start "${n} - 2000")
  if(start LESS 0)
    set(start 0)
  endif()
  string(SUBSTRING "${progress}" ${start} -1 tail)
  message(FATAL_ERROR "motid optimize exited with ${rc}:\n${tail}")
endif()
file(READ "${OUT}/summary.json" summary)

function(check key op bound)
  string(JSON value GET "${summary}" ${key})
  if(NOT value ${op} ${bound})
    message(FATAL_ERROR "${key} = ${value}, expected ${op} ${bound}")
  endif()
  message(STATUS "${key} = ${value}")
endfunction()

string(JSON num_targets LENGTH "${summary}" target_errors_m)
if(NOT num_targets EQUAL 3)
  message(FATAL_ERROR "expected 3 target errors, got ${num_targets}")
endif()
foreach(i 0 1 2)
  check("target_errors_m;${i}" LESS_EQUAL 0.001)
endforeach()
check(max_abs_tau_over_limit LESS_EQUAL 1.0)
check(min_link_distance_m GREATER_EQUAL 0.1)
check(boundary_max_abs_qd LESS 1e-9)
check(boundary_max_abs_qdd LESS 1e-9)
check(iterations GREATER 0)
string(JSON samples GET "${summary}" grid samples)
if(NOT samples EQUAL 2001)
  message(FATAL_ERROR "expected the 1 ms grid (2001 samples), got ${samples}")
endif()
