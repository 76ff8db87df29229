picket_add_test(NAME test_wire SOURCES wire_test.cpp LIBS picket_wire picket_test_support)
