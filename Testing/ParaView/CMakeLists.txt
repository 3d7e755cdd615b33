# The ParaView plugin, loaded headlessly by pvpython and pvbatch (label "plugin").
find_program(CROSSVOL_PVPYTHON pvpython REQUIRED)
find_program(CROSSVOL_PVBATCH pvbatch REQUIRED)
foreach (interpreter IN ITEMS pvpython pvbatch)
  string(TOUPPER "${interpreter}" upper)
  add_test(NAME "ParaView.${interpreter}"
    COMMAND "${CROSSVOL_${upper}}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin.py"
            "$<TARGET_FILE:CrossVol>" "${CROSSVOL_TEST_MESH_DIR}" "${PROJECT_SOURCE_DIR}/Examples/Data")
  set_tests_properties("ParaView.${interpreter}" PROPERTIES LABELS "plugin"
    FAIL_REGULAR_EXPRESSION "ERROR:;Traceback")
endforeach ()
