# The scenes check, shortened (issue 21): every committed scene (scenes/*.yaml,
# scenes/bench/*.yaml) runs its first 300 base steps through tools/check_scenes.sh, so a
# scene that no longer loads or blows up early fails CI. A bed the scene prepares and saves
# is prepared with its settling cut short, into the check's folder (tools/check_scenes.sh
# --short says how). The full check, every scene to its end, is `tools/check_scenes.sh` by
# hand (hours).
file(GLOB tilth_scenes CONFIGURE_DEPENDS ${TILTH_SOURCE_DIR}/scenes/*.yaml
  ${TILTH_SOURCE_DIR}/scenes/bench/*.yaml)
foreach(scene ${tilth_scenes})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME scene_check.${name}
    COMMAND bash ${TILTH_SOURCE_DIR}/tools/check_scenes.sh --tilth $<TARGET_FILE:tilth>
      --short 300 --out ${CMAKE_BINARY_DIR}/scene_check ${scene})
  set_tests_properties(scene_check.${name} PROPERTIES TIMEOUT 600 LABELS scenes)
  # COST (tests/app/CMakeLists.txt): the three whose short check prepares a large bed.
  if(name MATCHES "^(m1_machine|m1_bin)$")
    set_tests_properties(scene_check.${name} PROPERTIES COST 35)
  elseif(name STREQUAL "m2_bonded_soil")
    set_tests_properties(scene_check.${name} PROPERTIES COST 20)
  endif()
endforeach()
