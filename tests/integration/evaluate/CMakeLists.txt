# the evaluation's worlds and scripts/evaluate
# the thesis thresholds against every world lit like the thesis: renderer + world + thesis segmenter
picket_add_test(NAME test_world_colours SOURCES test_world_colours.cpp
  LIBS picket_sensors picket_perception LABELS integration)
# the scenario families: seeds, clear scripted paths, what each family promises
picket_add_test(NAME test_family_worlds SOURCES test_family_worlds.cpp LIBS picket_world LABELS integration)
# scripts/evaluate --quick on one family: RESULTS.md, plots and records from the runs' real metrics
if(TARGET picket-sim AND TARGET picket-robot AND TARGET picket-monitor)
  add_test(NAME evaluate_quick_thesis
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_evaluate.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} thesis)
  set_tests_properties(evaluate_quick_thesis PROPERTIES LABELS integration RUN_SERIAL TRUE TIMEOUT 900
    ENVIRONMENT "CYCLONEDDS_URI=file://${PICKET_DDS_CONFIG}")
endif()
# the committed family files are what scenarios/families/generate.py writes
add_test(NAME families_generated_files_current
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scenarios/families/generate.py --check)
set_tests_properties(families_generated_files_current PROPERTIES LABELS integration)
