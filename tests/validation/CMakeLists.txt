# The analytic results each inputs/validation/ deck states in its header, checked on the
# run's summary.json (label physics). Bounds: exact results to 1e-6 relative (constant
# accelerations are integrated exactly in velocity by Moreau-Jean), positions to the
# scheme's O(dt) where it has one.
set(V ${CMAKE_SOURCE_DIR}/inputs/validation)
function(validation_check name)
  cmake_parse_arguments(T "" "" "CHECKS" ${ARGN})
  add_test(NAME validation_${name}
           COMMAND ${CMAKE_COMMAND} -DTALUS=$<TARGET_FILE:talus> -DDECK=${V}/${name}.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name} "-DCHECKS=${T_CHECKS}"
                   -P ${CMAKE_SOURCE_DIR}/tests/check_summary.cmake)
  set_tests_properties(validation_${name} PROPERTIES LABELS physics ENVIRONMENT "${TALUS_TEST_ENV}")
endfunction()

# v(0.5 s) = -g t = -4.905 m/s; y = 2 - g t^2/2 = 0.77375 m within g t dt / 2 = 2.45e-3 m;
# no sideways drift, no spin.
validation_check(free_fall CHECKS body.grain.velocity[1]:-4.905001:-4.904999 body.grain.velocity[0]:-1e-12:1e-12
                 body.grain.position[1]:0.7713:0.7762 body.grain.position[2]:0.5235987:0.5235988)
# Momentum: 3 disks at 1 m/s and 4 at -0.5 m/s move on together at (3 - 2) / 7 = 1/7 m/s.
validation_check(collision CHECKS body.left.velocity[0]:0.1428570:0.1428573 body.right.velocity[0]:0.1428570:0.1428573
                 body.left.velocity[1]:-1e-12:1e-12 body.right.velocity[2]:-1e-9:1e-9)
# a = g (sin 30 - 0.3 cos 30) = 2.356287 m/s^2 down the slope (cos 30, -sin 30): after 1 s
# v = (2.040605, -1.178144) m/s, no rotation.
validation_check(incline_slide CHECKS body.block.velocity[0]:2.040603:2.040607 body.block.velocity[1]:-1.178145:-1.178142
                 body.block.velocity[2]:-1e-9:1e-9)
# mu_w = 0.6 > tan 30: the block stays where it was put (drift < 1e-9 m over 1 s).
validation_check(incline_stick CHECKS body.block.position[0]:0.004999999:0.005000001
                 body.block.position[1]:0.008660253:0.008660255 body.block.velocity[0]:-1e-9:1e-9)
# Rolling without slip: a = (2/3) g sin 30 = 3.27 m/s^2, v(1 s) = (2.831903, -1.635) m/s and
# omega = -v / r = -327 rad/s.
validation_check(rolling_disk CHECKS body.disk.velocity[0]:2.831900:2.831906 body.disk.velocity[1]:-1.635002:-1.634998
                 body.disk.velocity[2]:-327.0004:-326.9996)
# Ten disks on a floor stay at rest: the bottom one at r, the top one at 19 r (to 1e-9 m).
# That the floor carries 10 m g is checked on the exported contact problem (tests/grains).
validation_check(stack CHECKS body.column.0.position[1]:0.009999999:0.010000001
                 body.column.9.position[1]:0.189999999:0.190000001 body.column.9.velocity[1]:-1e-12:1e-12)
# Twelve flat grains stacked in contact need no gate: after it goes at 0.2 s they stay put,
# settled onto each other (y_k = r + 2 r k: the top one at 0.024725 m) within 2 um.
validation_check(gate CHECKS body.pile.11.position[1]:0.024723:0.024727 body.pile.11.position[0]:0.003498:0.003502
                 body.pile.0.position[0]:0.003498:0.003502)
