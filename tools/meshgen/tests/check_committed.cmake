# Regenerates the M1 unit, M1 machine, M2 device, M4 device and rig files into TMP and fails unless they are byte-identical to the
# committed ones in REPO (and no generated file is missing or extra there).
file(REMOVE_RECURSE ${TMP})
# Why the blade file: it is the committed source of M2's blades (tools/meshgen/m2_blades.yaml).
execute_process(COMMAND ${GEN} --m2-blades ${REPO}/tools/meshgen/m2_blades.yaml --out ${TMP}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tilth_meshgen failed (${rc})")
endif()
set(n 0)
foreach(dir meshes/m1_tossing models/m1_tossing meshes/m1_machine models/m1_machine
    meshes/m2_rotor models/m2_rotor
    meshes/m4_side_throw models/m4_side_throw meshes/rigs models/rigs)
  file(GLOB generated RELATIVE ${TMP}/${dir} ${TMP}/${dir}/*)
  file(GLOB committed RELATIVE ${REPO}/${dir} ${REPO}/${dir}/*.stl ${REPO}/${dir}/*.urdf)
  list(SORT generated)
  list(SORT committed)
  if(NOT generated STREQUAL committed)
    message(FATAL_ERROR "${dir}: generated [${generated}] but committed [${committed}]")
  endif()
  foreach(f ${generated})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${TMP}/${dir}/${f}
                    ${REPO}/${dir}/${f} RESULT_VARIABLE diff)
    if(NOT diff EQUAL 0)
      message(FATAL_ERROR "${dir}/${f} differs from a fresh generation: rerun "
                          "'tilth_meshgen --out .' in the repository root")
    endif()
    math(EXPR n "${n} + 1")
  endforeach()
endforeach()
message(STATUS "${n} committed files match the generator")
