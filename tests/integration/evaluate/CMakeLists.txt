# the evaluation's worlds and scripts/evaluate
# the thesis thresholds against every world lit like the thesis: renderer + world + thesis segmenter
picket_add_test(NAME test_world_colours SOURCES test_world_colours.cpp
  LIBS picket_sensors picket_perception LABELS integration)
# the scenario families: seeds, clear scripted paths, what each family promises
picket_add_test(NAME test_family_worlds SOURCES test_family_worlds.cpp LIBS picket_world LABELS integration)
