# the recorder: the MCAP writer read back by our reader (unit), and recordings of real runs read by the
# monitor's replay and by an MCAP reader we did not write (integration)
picket_add_test(NAME test_mcap SOURCES test_mcap.cpp LIBS picket_mcap picket_test_support)
